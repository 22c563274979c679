#include "freefloat/sim/limit_monitor.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace freefloat {

namespace {

// Six digits: what a message needs to find the value in the log.
std::string formatNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

std::string quantity(double value, const std::string& unit) {
  return formatNumber(value) + (unit.empty() ? "" : " " + unit);
}

// The property the run loop publishes an input under (Simulation's /u block).
std::string inputSignal(const std::string& input) {
  return input.starts_with("V:") ? "/u/voltage/" + input.substr(2) : "/u/thrust/" + input;
}

// The /ft/wrench component a sensor joint carries, when its axis is one of the frame's.
std::string sensorSignal(const Joint& j) {
  if (j.aligned_axis < 0) return "the load on sensor joint " + j.name;
  const char* axis = j.aligned_axis == 0 ? "x" : j.aligned_axis == 1 ? "y" : "z";
  return std::string("/ft/wrench/") + (j.type == JointType::Prismatic ? "f" : "t") + axis;
}

}  // namespace

std::string_view toString(LimitEvent::Kind kind) {
  switch (kind) {
    case LimitEvent::Kind::JointLimit:
      return "joint_limit";
    case LimitEvent::Kind::SensorOverload:
      return "sensor_overload";
    case LimitEvent::Kind::DriveSaturation:
      return "drive_saturation";
  }
  return "";
}

std::string LimitEvent::message() const {
  const std::string at = "at t = " + formatNumber(time) + " s: ";
  if (kind == Kind::DriveSaturation)
    return at + signal + " was held at its " + limit_name + " " + quantity(limit, unit) + " for " +
           formatNumber(time - since) + " s (since t = " + formatNumber(since) +
           " s; simulation.saturation_time; commanded " + quantity(value, unit) + ")";
  return at + signal + " = " + quantity(value, unit) + " is past its " + limit_name + " " +
         quantity(limit, unit);
}

std::string LimitEvent::summary() const {
  return message() + "; worst " + quantity(worst, unit) + ", " + formatNumber(seconds) + " s past it in all";
}

LimitMonitor::LimitMonitor(const Plant& plant, const RunSpec& spec)
    : period_(spec.simulation.control_period), saturation_time_(spec.simulation.saturation_time) {
  const Model& m = plant.model();
  // Each limit watched on both sides: a lower and an upper bound of one signal.
  const auto both = [this](const Bound& side, double lower, double upper, const char* lower_name,
                           const char* upper_name) {
    for (const bool up : {false, true}) {
      const double limit = up ? upper : lower;
      if (!std::isfinite(limit)) continue;
      Bound b = side;
      b.limit = limit;
      b.upper = up;
      b.name = side.name.empty() ? (up ? upper_name : lower_name) : side.name;
      bounds_.push_back(std::move(b));
    }
  };
  for (const LimitStop& s : plant.limitStops()) {
    const bool prismatic = m.joint(*m.jointId(s.joint)).type == JointType::Prismatic;
    both({.kind = LimitEvent::Kind::JointLimit,
          .signal = "/q/" + s.joint,
          .unit = prismatic ? "m" : "rad",
          .index = s.idx_q},
         s.lower, s.upper, "lower limit (an end stop)", "upper limit (an end stop)");
  }
  for (const std::string& name : plant.description().sensor_joints) {
    const Joint& j = m.joint(*m.jointId(name));
    both({.kind = LimitEvent::Kind::SensorOverload,
          .signal = sensorSignal(j),
          .unit = j.type == JointType::Prismatic ? "N" : "N m",
          .name = "overload (sensor joint " + name + "'s effort)",
          .index = j.idx_q,
          .idx_v = j.idx_v,
          .stiffness = j.compliance->stiffness,
          .damping = j.compliance->damping,
          .rest = j.compliance->rest},
         -j.limits.effort, j.limits.effort, "", "");
  }
  for (std::size_t k = 0; k < spec.inputs.size(); ++k) {
    const InputSpec& in = spec.inputs[k];
    both({.kind = LimitEvent::Kind::DriveSaturation,
          .signal = inputSignal(in.name),
          .unit = in.name.starts_with("V:") ? "V" : "N",
          .index = static_cast<int>(k)},
         in.min, in.max, "minimum", "maximum");
  }
}

int LimitMonitor::check(double t, ConstVectorRef q, ConstVectorRef v, ConstVectorRef commanded) {
  int crossed = 0;
  for (Bound& b : bounds_) {
    double value = 0.0;
    switch (b.kind) {
      case LimitEvent::Kind::JointLimit:
        value = q[b.index];
        break;
      case LimitEvent::Kind::SensorOverload:  // III.25-27: the spring-damper's load
        value = b.stiffness * (q[b.index] - b.rest) + b.damping * v[b.idx_v];
        break;
      case LimitEvent::Kind::DriveSaturation:
        value = commanded[b.index];
        break;
    }
    // A joint or the sensor is past its bound. An input is past it, or at it unless the bound
    // is zero: controllers clamp their own outputs to the bounds (so at is saturated), but a
    // one-sided input resting at its zero (a thruster off) is idle, not saturated.
    const bool at = b.kind == LimitEvent::Kind::DriveSaturation && b.limit != 0.0 && value == b.limit;
    const bool past = at || (b.upper ? value > b.limit : value < b.limit);
    if (!past) {
      b.since = -1.0;
      continue;
    }
    if (b.since < 0.0) b.since = t;
    // Saturation is an event once it has lasted; the others at once. Ticks are counted, so
    // compare within half a period.
    const double held = t - b.since;
    if (b.kind == LimitEvent::Kind::DriveSaturation && b.event < 0 && held < saturation_time_ - 0.5 * period_)
      continue;
    if (b.event < 0) {
      b.event = static_cast<int>(events_.size());
      events_.push_back({.kind = b.kind,
                         .signal = b.signal,
                         .unit = b.unit,
                         .limit_name = b.name,
                         .limit = b.limit,
                         .time = t,
                         .since = b.since,
                         .value = value,
                         .worst = value,
                         .seconds = b.kind == LimitEvent::Kind::DriveSaturation ? held : 0.0});
      ++crossed;
    }
    LimitEvent& e = events_[static_cast<std::size_t>(b.event)];
    if (b.upper ? value > e.worst : value < e.worst) e.worst = value;
    if (b.kind != LimitEvent::Kind::DriveSaturation || t > e.time) e.seconds += period_;
  }
  return crossed;
}

}  // namespace freefloat
