#pragma once
// Something the run loop calls at fixed points of every control tick, beside its controllers:
// a scenario's Lua script (script layer), a recorder of signals in memory (the Python module).
// The loop keeps the timing; a hook sees the property tree, and may command inputs where a
// scenario's excitation would.
#include <optional>
#include <span>
#include <string>

#include "freefloat/sim/property_tree.hpp"

namespace freefloat {

class RunHook {
 public:
  RunHook() = default;
  RunHook(const RunHook&) = delete;
  RunHook& operator=(const RunHook&) = delete;
  virtual ~RunHook() = default;

  /// Once, before the first tick: the tree is complete.
  virtual void start(PropertyTree& /*tree*/) {}
  /// Every tick, after the state and the instruments of time t are published and before the
  /// controllers run: `inputs` (u order) hold the excitation's values of this tick; what a hook
  /// writes there replaces them, and the controllers then replace or add to it as they would
  /// the excitation. Reads of /u/ and /controller/ give the previous tick's values.
  virtual void beforeControl(double /*t*/, PropertyTree& /*tree*/, std::span<double> /*inputs*/) {}
  /// Every tick, once everything of time t is published (what the log then samples).
  virtual void afterTick(double /*t*/, const PropertyTree& /*tree*/) {}
  /// Set: the run ends after this tick (logged), complete, for this reason.
  [[nodiscard]] virtual std::optional<std::string> stopRequested() const { return {}; }
  /// Once, at the end: "completed", the reason of a requested stop, or the error that ended the
  /// run. A hook that throws here is not heard: the run's own outcome stands.
  virtual void stop(const std::string& /*reason*/) {}
};

}  // namespace freefloat
