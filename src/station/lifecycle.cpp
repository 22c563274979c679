#include "freefloat/station/lifecycle.hpp"

namespace freefloat::station {

std::optional<StationState> next(StationState state, Transition transition) {
  using S = StationState;
  using T = Transition;
  switch (transition) {
    case T::kArm:
      if (state == S::kConfigured) return S::kArmed;
      break;
    case T::kDisarm:
      if (state == S::kArmed) return S::kConfigured;
      break;
    case T::kStart:
      if (state == S::kArmed) return S::kRunning;
      break;
    case T::kStop:
      if (state == S::kRunning || state == S::kManual) return S::kArmed;
      break;
    case T::kManual:
      if (state == S::kArmed) return S::kManual;
      break;
    case T::kFault:
      if (state == S::kArmed || state == S::kRunning || state == S::kManual) return S::kSafeStopped;
      break;
    case T::kReset:
      if (state == S::kSafeStopped) return S::kArmed;
      break;
    case T::kFinalize:
      if (state != S::kRunning && state != S::kManual && state != S::kFinalized) return S::kFinalized;
      break;
  }
  return std::nullopt;
}

const char* toString(StationState state) {
  switch (state) {
    case StationState::kConfigured:
      return "configured";
    case StationState::kArmed:
      return "armed";
    case StationState::kRunning:
      return "running";
    case StationState::kManual:
      return "manual";
    case StationState::kSafeStopped:
      return "safe_stopped";
    case StationState::kFinalized:
      return "finalized";
  }
  return "?";
}

const char* toString(Transition transition) {
  switch (transition) {
    case Transition::kArm:
      return "arm";
    case Transition::kDisarm:
      return "disarm";
    case Transition::kStart:
      return "start";
    case Transition::kStop:
      return "stop";
    case Transition::kManual:
      return "manual";
    case Transition::kFault:
      return "fault";
    case Transition::kReset:
      return "reset";
    case Transition::kFinalize:
      return "finalize";
  }
  return "?";
}

}  // namespace freefloat::station
