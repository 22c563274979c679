#pragma once
// The station's safety layer: a watchdog per device (silent, stale, communication errors over
// a budget, a reported fault), the values it reads (not finite, out of range) and the soft
// limits (positions, speeds, efforts, the interface wrench). Each check names the first fault
// it finds; the station then safe-stops in the same tick (station.hpp).
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/controller.hpp"
#include "freefloat/station/devices.hpp"

namespace freefloat::station {

enum class FaultKind {
  kSensorSilent,     ///< no new data for longer than the watchdog's timeout
  kStaleSequence,    ///< data without a new sequence number for stale_ticks ticks
  kNotFinite,        ///< a NaN or infinity read or commanded
  kOutOfRange,       ///< a reading past the device's range
  kCommErrors,       ///< communication errors (CRC, malformed, timeouts) over the budget
  kDeviceStatus,     ///< a fault the device reports (status word, servo hardware error)
  kLimitCrossed,     ///< a soft limit: position, speed, effort, interface wrench
  kOperatorStop,     ///< the operator's stop (the console's e-stop, SIGINT, SIGTERM)
  kLoggerFailed,     ///< the log writer could not write (a full disk)
  kControllerError,  ///< a controller threw
  kPlantError,       ///< the simulated plant diverged or crossed a limit of its own (sim backend)
};

/// snake_case, as the log and summary.json write it ("sensor_silent").
[[nodiscard]] const char* toString(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kOperatorStop;
  std::string device;   ///< the device, signal or input it concerns ("" for the operator)
  std::string message;  ///< one line, what and by how much
  long tick = 0;        ///< the tick it was found in (and safe-stopped in)
  double t = 0.0;       ///< s, that tick's time
};

/// One device's watchdog.
struct WatchdogConfig {
  /// s without new data before the device is silent; infinity: never.
  double timeout = std::numeric_limits<double>::infinity();
  /// Ticks in a row that deliver data with the last sequence number again (ticks without
  /// delivery are the timeout's); 0: not checked.
  int stale_ticks = 0;
  /// Communication errors allowed within `error_window` seconds (a CRC storm is more).
  std::uint64_t error_budget = std::numeric_limits<std::uint64_t>::max();
  double error_window = 1.0;
  /// Each reading's magnitude limit, per channel (empty: not checked).
  std::vector<double> range;
};

class Watchdog {
 public:
  Watchdog(std::string device, WatchdogConfig config, double period);
  /// Judges a device's health after its read at tick n; the first fault found, or none.
  /// `values`: what it read (checked finite and within range).
  [[nodiscard]] std::optional<Fault> check(const DeviceHealth& health, std::span<const double> values,
                                           long tick, double t);
  /// Forgets the history (the operator's reset).
  void reset();
  [[nodiscard]] const std::string& device() const { return device_; }

 private:
  std::string device_;
  WatchdogConfig config_;
  double period_;
  int repeated_ = 0;
  bool have_sequence_ = false;
  std::uint64_t last_sequence_ = 0;
  std::vector<std::uint64_t> errors_;  // errors() at each of the last window's ticks, a ring
  std::size_t next_ = 0;
  bool filled_ = false;
};

/// A soft limit on one signal: [min, max].
struct SoftLimit {
  std::string signal;  ///< encoder joint or input name
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

struct SoftLimits {
  std::vector<SoftLimit> positions;  ///< per encoder joint (rad or m)
  std::vector<SoftLimit> speeds;     ///< per encoder joint, |rate| ≤ max (rad/s or m/s), by difference
  std::vector<SoftLimit> efforts;    ///< per input, the controllers' command before saturation
  /// |reading| per channel of the interface wrench, ATI order [Fx Fy Fz Tx Ty Tz] (N, N m);
  /// empty: not checked. Fz carries the SR's weight on a planar testbed.
  std::vector<double> wrench;
};

/// The soft limits bound to a loop's encoders and inputs (names resolved once).
class LimitGuard {
 public:
  /// Throws std::invalid_argument naming a joint or input the loop does not have.
  LimitGuard(const SoftLimits& limits, const ControlContext& context);
  /// The first limit crossed at tick n, or none. Speeds compare with the previous tick's
  /// positions (none at the first tick, or the first after reset()).
  [[nodiscard]] std::optional<Fault> check(std::span<const double> positions,
                                           std::span<const double> commands, const Vector6& wrench, long tick,
                                           double t);
  void reset() { have_previous_ = false; }

 private:
  struct Bound {
    int index;
    double min, max;
    std::string name;
  };
  std::vector<Bound> positions_, speeds_, efforts_;
  std::vector<double> wrench_;
  double period_;
  std::vector<std::string> channel_names_{"fx", "fy", "fz", "tx", "ty", "tz"};
  std::vector<double> previous_;
  bool have_previous_ = false;
};

}  // namespace freefloat::station
