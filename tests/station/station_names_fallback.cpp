// A stand-in for toString(FaultKind), which the console prints: safety.cpp is not in
// freefloat_station yet (it is being written beside the runtime). Weak: once the library has
// it, its definition wins and this file can go.
#include "freefloat/station/safety.hpp"

namespace freefloat::station {

// Only the kinds the console's tests raise.
[[gnu::weak]] const char* toString(FaultKind kind) {
  return kind == FaultKind::kOperatorStop ? "operator_stop" : "fault";
}

}  // namespace freefloat::station
