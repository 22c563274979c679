#pragma once
// The station's lifecycle: configured → armed → running (or manual moves), safe-stopped on any
// fault, finalized at the end. Every change is an explicit transition of this table; one that the table does
// not have is refused, and the console says why.
#include <optional>

namespace freefloat::station {

enum class StationState {
  kConfigured,   ///< devices open, read and logged; nothing commanded, watchdogs off
  kArmed,        ///< watchdogs and limits on; actuators held safe (drives zero, brakes on)
  kRunning,      ///< the controllers command the actuators
  kManual,       ///< the operator moves platform axes (move, jog, home); controllers off
  kSafeStopped,  ///< after a fault: actuators safe until the operator resets
  kFinalized,    ///< the loop has ended; devices stopped
};

enum class Transition {
  kArm,       ///< configured → armed
  kDisarm,    ///< armed → configured
  kStart,     ///< armed → running (the controllers are reset first)
  kStop,      ///< running or manual → armed
  kManual,    ///< armed → manual (the operator's first move)
  kFault,     ///< armed, running or manual → safe-stopped (the operator's e-stop is one)
  kReset,     ///< safe-stopped → armed: the only way back, and only by the operator
  kFinalize,  ///< configured, armed or safe-stopped → finalized (running or manual stop first)
};

/// The state `transition` leads to from `state`, or none when the table does not allow it.
[[nodiscard]] std::optional<StationState> next(StationState state, Transition transition);

/// snake_case names, as the log, summary and console write them.
[[nodiscard]] const char* toString(StationState state);
[[nodiscard]] const char* toString(Transition transition);

}  // namespace freefloat::station
