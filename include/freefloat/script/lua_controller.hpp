#pragma once
// A controller written in Lua (`controller: {lua: {file: FILE.lua, ...params}}`,
// docs/scripting.md), ticked exactly like the C++ ones: it sees the instruments' Measurement
// only, and the loop saturates and holds what it commands.
//
// The file is a chunk called with (params, context) that returns the controller, a table:
//   outputs = {"V:rp_x", ...}          the inputs it commands (names as in the scenario)
//   signals = {{"name", "unit"}, ...}  optional: published as /controller/NAME
//   update(m, u, s)                    each tick: m.t, m.wrench[1..6] (ATI order, frame e),
//                                      m.encoders[1..n]; sets u[k] for each output and s[k] for
//                                      each signal
//   reset()                            optional: back to the state at t = 0
#include <filesystem>
#include <memory>

#include "freefloat/control/controller_spec.hpp"
#include "freefloat/script/lua_state.hpp"
#include "freefloat/script/script_value.hpp"

namespace freefloat {

struct LuaControllerConfig {
  std::filesystem::path file;
  ScriptValue params;  ///< the file's other keys, as a table
  LuaOptions options;
};

class LuaController final : public Controller {
 public:
  /// Runs the file's chunk. Throws ScriptError ("FILE.lua:LINE: message") for a Lua error or a
  /// controller table that lacks what it must have, std::invalid_argument for an output that
  /// is not an input of `context`.
  LuaController(const LuaControllerConfig& config, const ControlContext& context);
  ~LuaController() override;

  [[nodiscard]] std::span<const int> outputs() const override { return outputs_; }
  [[nodiscard]] std::vector<ControllerSignal> signals() const override { return signals_; }
  [[nodiscard]] std::span<const double> signalValues() const override { return values_; }
  void reset() override;
  void update(const Measurement& m, std::span<double> command) override;

 private:
  LuaState lua_;
  std::string file_;
  std::vector<int> outputs_;
  std::vector<std::string> output_names_;
  std::vector<ControllerSignal> signals_;
  std::vector<double> values_;
  // Registry references: the controller table, update, and the tables reused every tick.
  int controller_ = -1, update_ = -1, m_ = -1, wrench_ = -1, encoders_ = -1, u_ = -1, s_ = -1;
};

ControllerSpec luaControllerSpec(LuaControllerConfig config);

}  // namespace freefloat
