#pragma once
// A scenario's Lua script (`script: FILE.lua`, docs/scripting.md): hooks the run loop calls
// (on_start(), on_tick(t) at the control rate, on_stop(reason)), properties read and written by
// handle, inputs' excitations as functions of time, signals of its own that join the property
// tree and the log, and a stop with a reason. It is a RunHook (sim/run_hook.hpp).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "freefloat/control/controller.hpp"
#include "freefloat/script/lua_state.hpp"
#include "freefloat/sim/run_hook.hpp"

namespace freefloat {

struct ScriptSpec {
  std::filesystem::path file;
  LuaOptions options;
};

class ScenarioScript final : public RunHook {
 public:
  /// Loads the file and runs its top level, where it may resolve properties of `tree`, declare
  /// its own signals (added to `tree` as /script/NAME: call before the log is opened) and the
  /// excitations of `context`'s inputs. Throws ScriptError ("FILE.lua:LINE: message").
  ScenarioScript(const ScriptSpec& spec, PropertyTree& tree, const ControlContext& context);
  ~ScenarioScript() override;

  void start(PropertyTree& tree) override;
  void beforeControl(double t, PropertyTree& tree, std::span<double> inputs) override;
  [[nodiscard]] std::optional<std::string> stopRequested() const override;
  void stop(const std::string& reason) override;

  struct State;  // what the Lua API's functions see (scenario_script.cpp)

 private:
  std::unique_ptr<State> state_;
};

}  // namespace freefloat
