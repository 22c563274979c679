// What a controller written in Lua costs per control tick (docs/benchmarks.md, "Lua"): the
// thesis's FF PID in C++ (control/force_feedback.cpp) and in Lua
// (scenarios/lua/force_feedback_pid.lua), and the binding alone: a Lua controller that reads
// the six wrench channels and writes three voltages. Each update() on the same measurement.
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>

#include "freefloat/control/force_feedback.hpp"
#include "freefloat/script/lua_controller.hpp"

namespace ff = freefloat;

namespace {

ff::ControlContext planarContext() {
  ff::ControlContext c;
  c.period = 1e-3;
  c.inputs = {"V:rp_x", "V:rp_y", "V:rp_psi"};
  c.input_min.assign(3, -48.0);
  c.input_max.assign(3, 48.0);
  c.encoders = {"rp_x", "rp_y", "rp_psi"};
  return c;
}

ff::Measurement measurement() {
  ff::Measurement m;
  m.wrench << 0.3, -0.2, -32.8, 0.9, -1.4, 0.004;
  m.joint_positions = ff::Vector3(0.001, -0.002, 0.3);
  return m;
}

// The gains of scenarios/planar_testbed_lua.yaml, as the C++ config and as the Lua params.
ff::ForceFeedbackConfig cppGains() {
  ff::ForceFeedbackConfig c;
  c.force = {.kp = 0.1, .ki = 1500};
  c.force_filter = 0.02;
  c.torque = {.kp = 4, .ki = 1200};
  return c;
}

ff::ScriptValue number(double x) { return {.kind = ff::ScriptValue::Kind::Number, .number = x}; }

ff::ScriptValue luaGains() {
  ff::ScriptValue force{.kind = ff::ScriptValue::Kind::Map};
  force.entries = {{"kp", number(0.1)}, {"ki", number(1500)}, {"input_filter", number(0.02)}};
  ff::ScriptValue torque{.kind = ff::ScriptValue::Kind::Map};
  torque.entries = {{"kp", number(4)}, {"ki", number(1200)}};
  ff::ScriptValue p{.kind = ff::ScriptValue::Kind::Map};
  p.entries = {{"force", force}, {"torque", torque}};
  return p;
}

template <class MakeController>
void tick(benchmark::State& st, MakeController make) {
  const ff::ControlContext context = planarContext();
  const auto controller = make(context);
  ff::Measurement m = measurement();
  double command[3] = {0, 0, 0};
  for (auto _ : st) {
    m.t += 1e-3;
    controller->update(m, command);
    benchmark::DoNotOptimize(command);
  }
}

void BM_ForceFeedbackCpp(benchmark::State& st) {
  tick(st, [](const ff::ControlContext& c) {
    return std::make_unique<ff::ForceFeedbackController>(c, cppGains());
  });
}

void BM_ForceFeedbackLua(benchmark::State& st) {
  tick(st, [](const ff::ControlContext& c) {
    ff::LuaControllerConfig config{
        .file = std::string(FREEFLOAT_SOURCE_DIR) + "/scenarios/lua/force_feedback_pid.lua",
        .params = luaGains()};
    return std::make_unique<ff::LuaController>(config, c);
  });
}

// The binding's own cost: six numbers in, three out, one line of arithmetic.
void BM_LuaWrenchToVoltages(benchmark::State& st) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "freefloat_bench_wrench.lua";
  std::ofstream(file) << "return {outputs = {'V:rp_x', 'V:rp_y', 'V:rp_psi'}, update = function(m, u, s)\n"
                         "  local w = m.wrench\n"
                         "  u[1], u[2], u[3] = 0.1 * (w[1] + w[4]), 0.1 * (w[2] + w[5]), 4 * (w[6] + w[3])\n"
                         "end}\n";
  tick(st, [&](const ff::ControlContext& c) {
    return std::make_unique<ff::LuaController>(ff::LuaControllerConfig{.file = file}, c);
  });
  std::filesystem::remove(file);
}

}  // namespace

BENCHMARK(BM_ForceFeedbackCpp);
BENCHMARK(BM_ForceFeedbackLua);
BENCHMARK(BM_LuaWrenchToVoltages);
BENCHMARK_MAIN();
