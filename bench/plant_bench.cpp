// The plant layer's overhead: Plant::dynamics(x, u) (drives, friction, sensor springs,
// thrusters, then ABA) beside the engine's ABA alone on the same model and state
// (docs/benchmarks.md, "Plant"); and one control tick of the spatial testbed's controllers,
// to set beside the integration they sit in.
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "freefloat/control/joint_gravity_compensation.hpp"
#include "freefloat/control/spatial_force_feedback.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/configuration.hpp"

namespace ff = freefloat;

namespace {

std::string modelPath(const char* file) { return std::string(FREEFLOAT_SOURCE_DIR) + "/models/" + file; }

struct Case {
  ff::Plant plant;
  ff::VectorX x, u, tau;
};

Case makeCase(ff::PlantDescription d) {
  Case c{ff::Plant(std::move(d)), {}, {}, {}};
  const ff::Model& m = c.plant.model();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ff::VectorX q = ff::randomConfiguration(m, rng);
  for (int i = 1; i < m.nbodies(); ++i)  // sensor deflections of sensor size
    if (m.joint(i).compliance) q[m.joint(i).idx_q] *= 1e-4;
  c.x.resize(m.nq() + m.nv());
  c.x << q, ff::VectorX::NullaryExpr(m.nv(), [&] { return unit(rng); });
  c.u = ff::VectorX::NullaryExpr(c.plant.nu(), [&] { return 5.0 * unit(rng); });
  c.tau = ff::VectorX::NullaryExpr(m.nv(), [&] { return unit(rng); });
  return c;
}

void registerCase(const std::string& key, ff::PlantDescription d) {
  auto* c = new Case(makeCase(std::move(d)));  // lives as long as the program
  const ff::Model& m = c->plant.model();
  benchmark::RegisterBenchmark((key + "/aba").c_str(), [c, &m](benchmark::State& st) {
    ff::Data data(m);
    for (auto _ : st) {
      benchmark::DoNotOptimize(ff::aba(m, data, c->x.head(m.nq()), c->x.tail(m.nv()), c->tau).data());
      benchmark::ClobberMemory();
    }
  })->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((key + "/plant_dynamics").c_str(), [c](benchmark::State& st) {
    ff::VectorX xdot(c->x.size());
    for (auto _ : st) {
      c->plant.dynamics(c->x, c->u, xdot);
      benchmark::DoNotOptimize(xdot.data());
      benchmark::ClobberMemory();
    }
  })->Unit(benchmark::kNanosecond);
}

// One update() of a controller at a fixed measurement: the spatial FF laws and III.81.
void registerSpatialTicks(const ff::PlantDescription& d) {
  ff::ControlContext context;
  context.inputs = ff::Plant(d).inputNames();
  context.input_min.assign(context.inputs.size(), -48.0);
  context.input_max.assign(context.inputs.size(), 48.0);
  for (const ff::DriveSpec& drive : d.drives) context.encoders.push_back(drive.joint);
  ff::Measurement m;
  m.wrench << 0.1, -0.2, -184.0, 0.5, 1.2, 0.01;
  m.joint_positions = ff::VectorX::Constant(static_cast<Eigen::Index>(context.encoders.size()), 0.3);
  ff::SpatialForceFeedbackConfig config{
      .platform_joints = {"rp_joint1", "rp_joint2", "rp_joint3", "rp_joint4", "rp_joint5", "rp_joint6",
                          "rp_joint7"},
      .force = {.kp = 1},
      .torque = {.kp = 3},
      .posture_kp = 1,
      .posture_kd = 1,
      .com_kp = 1,
      .com_kd = 2,
      .sensor_deflection = true};
  const auto tick = [m](const char* name, ff::Controller* c) {
    benchmark::RegisterBenchmark(name, [c, m](benchmark::State& st) {
      std::vector<double> command(13);
      for (auto _ : st) {
        c->update(m, command);
        benchmark::DoNotOptimize(command.data());
        benchmark::ClobberMemory();
      }
    })->Unit(benchmark::kNanosecond);
  };
  tick("spatial19/ff_tj_tick",
       new ff::SpatialForceFeedback(context, d, config));  // live as long as the program
  config.law = ff::SpatialForceFeedbackConfig::Law::OperationalSpace;
  tick("spatial19/ff_os_tick", new ff::SpatialForceFeedback(context, d, config));
  tick("spatial19/joint_gravity_tick",
       new ff::JointGravityCompensation(
           context, d, {"sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4", "sr_joint5", "sr_joint6"}));
}

}  // namespace

int main(int argc, char** argv) {
  registerCase("planar11", ff::loadPlantFile(modelPath("planar_testbed.yaml")));
  registerCase("spatial19", ff::loadPlantFile(modelPath("spatial_testbed.yaml")));
  registerCase("planar_sr8", ff::loadPlantFile(modelPath("planar_space_robot.yaml")));
  registerSpatialTicks(ff::loadPlantFile(modelPath("spatial_testbed.yaml")));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
