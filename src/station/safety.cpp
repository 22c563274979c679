#include "freefloat/station/safety.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace freefloat::station {

const char* toString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kSensorSilent:
      return "sensor_silent";
    case FaultKind::kStaleSequence:
      return "stale_sequence";
    case FaultKind::kNotFinite:
      return "not_finite";
    case FaultKind::kOutOfRange:
      return "out_of_range";
    case FaultKind::kCommErrors:
      return "comm_errors";
    case FaultKind::kDeviceStatus:
      return "device_status";
    case FaultKind::kLimitCrossed:
      return "limit_crossed";
    case FaultKind::kOperatorStop:
      return "operator_stop";
    case FaultKind::kLoggerFailed:
      return "logger_failed";
    case FaultKind::kControllerError:
      return "controller_error";
    case FaultKind::kPlantError:
      return "plant_error";
  }
  return "?";
}

namespace {

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

}  // namespace

Watchdog::Watchdog(std::string device, WatchdogConfig config, double period)
    : device_(std::move(device)), config_(std::move(config)), period_(period) {
  const double ticks = std::ceil(config_.error_window / period_ - 1e-9);
  errors_.assign(static_cast<std::size_t>(std::clamp(ticks, 1.0, 1e7)), 0);
}

void Watchdog::reset() {
  repeated_ = 0;
  have_sequence_ = false;
  next_ = 0;
  filled_ = false;
}

std::optional<Fault> Watchdog::check(const DeviceHealth& health, std::span<const double> values, long tick,
                                     double t) {
  const auto fault = [&](FaultKind kind, const std::string& message) {
    return Fault{.kind = kind, .device = device_, .message = device_ + ": " + message, .tick = tick, .t = t};
  };
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k]))
      return fault(FaultKind::kNotFinite, "channel " + std::to_string(k) + " reads " + number(values[k]));
    if (k < config_.range.size() && std::abs(values[k]) > config_.range[k])
      return fault(FaultKind::kOutOfRange, "channel " + std::to_string(k) + " reads " + number(values[k]) +
                                               ", past its range ±" + number(config_.range[k]));
  }
  if (health.status != 0)
    return fault(
        FaultKind::kDeviceStatus, "reports status 0x" + [&] {
          char hex[16];
          std::snprintf(hex, sizeof hex, "%x", health.status);
          return std::string(hex);
        }());
  if (health.age > config_.timeout)
    return fault(FaultKind::kSensorSilent, "no new data for " + number(health.age * 1e3) + " ms (timeout " +
                                               number(config_.timeout * 1e3) + " ms)");
  // A stream that delivers records with the sequence it had: the device is alive, its data is
  // not. A tick without delivery is the timeout's to judge, not counted here.
  if (config_.stale_ticks > 0 && health.fresh) {
    repeated_ = have_sequence_ && health.sequence == last_sequence_ ? repeated_ + 1 : 0;
    have_sequence_ = true;
    last_sequence_ = health.sequence;
    if (repeated_ >= config_.stale_ticks)
      return fault(FaultKind::kStaleSequence, "sequence " + std::to_string(health.sequence) +
                                                  " repeated for " + std::to_string(repeated_) + " ticks");
  }
  // Errors within the window: the count now against the one a window ago (a ring of counts).
  const std::uint64_t before = filled_ ? errors_[next_] : (next_ == 0 ? health.errors : errors_[0]);
  errors_[next_] = health.errors;
  if (++next_ == errors_.size()) {
    next_ = 0;
    filled_ = true;
  }
  if (health.errors - before > config_.error_budget)
    return fault(FaultKind::kCommErrors, std::to_string(health.errors - before) +
                                             " communication errors within " + number(config_.error_window) +
                                             " s (budget " + std::to_string(config_.error_budget) + ")");
  return std::nullopt;
}

LimitGuard::LimitGuard(const SoftLimits& limits, const ControlContext& context)
    : wrench_(limits.wrench), period_(context.period), previous_(context.encoders.size(), 0.0) {
  for (const SoftLimit& l : limits.positions)
    positions_.push_back({context.encoder(l.signal), l.min, l.max, l.signal});
  for (const SoftLimit& l : limits.speeds)
    speeds_.push_back({context.encoder(l.signal), l.min, l.max, l.signal});
  if (wrench_.size() > 6) throw std::invalid_argument("limits: a wrench limit of more than 6 channels");
  for (const SoftLimit& l : limits.efforts)
    efforts_.push_back({context.input(l.signal), l.min, l.max, l.signal});
}

std::optional<Fault> LimitGuard::check(std::span<const double> positions, std::span<const double> commands,
                                       const Vector6& wrench, long tick, double t) {
  // Allocates only for a fault: the names are the bounds' own strings.
  const auto crossed = [&](const char* what, const std::string& signal, double value, double min,
                           double max) -> std::optional<Fault> {
    if (value >= min && value <= max) return std::nullopt;
    return Fault{.kind = FaultKind::kLimitCrossed,
                 .device = signal,
                 .message = std::string(what) + " " + signal + " = " + number(value) + ", outside [" +
                            number(min) + ", " + number(max) + "]",
                 .tick = tick,
                 .t = t};
  };
  for (const Bound& b : positions_)
    if (auto f = crossed("position", b.name, positions[b.index], b.min, b.max)) return f;
  if (have_previous_)
    for (const Bound& b : speeds_) {
      const double rate = (positions[b.index] - previous_[b.index]) / period_;
      if (auto f = crossed("speed", b.name, rate, -b.max, b.max)) return f;
    }
  std::copy(positions.begin(), positions.end(), previous_.begin());
  have_previous_ = true;
  for (const Bound& b : efforts_)
    if (auto f = crossed("effort", b.name, commands[b.index], b.min, b.max)) return f;
  for (std::size_t k = 0; k < wrench_.size(); ++k)
    if (auto f = crossed("interface wrench", channel_names_[k], wrench[static_cast<int>(k)], -wrench_[k],
                         wrench_[k]))
      return f;
  return std::nullopt;
}

}  // namespace freefloat::station
