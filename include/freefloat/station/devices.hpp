#pragma once
// The station's hardware interface: one abstract class per kind of device a testbed has. The
// station loop reads its sensors, ticks the controllers, checks the limits and writes its
// actuators through these classes only; a backend (the simulated plant, a Net F/T box, a test's
// scripted device) implements them. A new drive, bus or sensor is one class of its kind.
#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "freefloat/spatial/fwd.hpp"

namespace freefloat::station {

/// What a device says of itself after a read or write: what its watchdog judges (safety.hpp).
struct DeviceHealth {
  /// New data since the last read (a streaming sensor: a record arrived).
  bool fresh = true;
  /// Seconds since the device last delivered new data.
  double age = 0.0;
  /// The newest data's sequence number: a stream that repeats it is stale.
  std::uint64_t sequence = 0;
  /// Communication errors since start (CRC failures, malformed packets, timeouts, gaps).
  std::uint64_t errors = 0;
  /// A fault the device reports (the Net F/T's status word, a servo's hardware error
  /// status); 0 is healthy.
  std::uint32_t status = 0;
};

class Device {
 public:
  explicit Device(std::string name) : name_(std::move(name)) {}
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  virtual ~Device() = default;

  /// The name the station file gives it: faults and the log name it.
  [[nodiscard]] const std::string& name() const { return name_; }
  /// After the last read or write.
  [[nodiscard]] const DeviceHealth& health() const { return health_; }
  /// When the station arms: open streams, enable drives' power stages.
  virtual void start() {}
  /// When the station finalizes: stop streams, close ports. Never throws.
  virtual void stop() noexcept {}
  /// The operator's reset after a safe stop: clear what the device latched (a servo's
  /// hardware error needs a reboot).
  virtual void reset() {}
  /// What its status word means, for the fault message ("" when it has nothing to add).
  /// Allocates: called when a fault is named, not every tick.
  [[nodiscard]] virtual std::string statusText() const { return {}; }

 protected:
  DeviceHealth health_;

 private:
  std::string name_;
};

/// The six-axis force-torque sensor at the interface.
class ForceTorqueSensor : public Device {
 public:
  using Device::Device;
  /// The tick's reading, ATI order [Fx Fy Fz Tx Ty Tz] in the sensor frame (N, N m): the mean
  /// of the records since the last read when the sensor oversamples. Updates health().
  virtual void read(Vector6& wrench) = 0;
  /// Re-zeroes the sensor at its present load (the operator's tare); a no-op where the
  /// controller tares itself.
  virtual void tare() {}
};

/// Joint position encoders, in the order of joints().
class JointEncoders : public Device {
 public:
  JointEncoders(std::string name, std::vector<std::string> joints)
      : Device(std::move(name)), joints_(std::move(joints)) {}
  [[nodiscard]] const std::vector<std::string>& joints() const { return joints_; }
  /// One position per joint (rad or m).
  virtual void read(std::span<double> positions) = 0;

 private:
  std::vector<std::string> joints_;
};

/// Position-controlled servos with their own position loop inside (the SR's Dynamixels):
/// goal positions in, present positions out, in the order of joints(). They are their joints'
/// encoders; their goals come from the station (held, an operator's joint configuration, a
/// motion sequence), not from the controllers.
class PositionServos : public Device {
 public:
  PositionServos(std::string name, std::vector<std::string> joints)
      : Device(std::move(name)), joints_(std::move(joints)) {}
  [[nodiscard]] const std::vector<std::string>& joints() const { return joints_; }
  /// Present positions, rad.
  virtual void read(std::span<double> positions) = 0;
  /// Goal positions, rad.
  virtual void write(std::span<const double> goals) = 0;
  /// The safe state: torque on, each servo holding where it is.
  virtual void hold() = 0;

 private:
  std::vector<std::string> joints_;
};

/// What commands plant inputs (`V:<joint>`, `T<k>`), in the order of inputs().
class Actuator : public Device {
 public:
  Actuator(std::string name, std::vector<std::string> inputs)
      : Device(std::move(name)), inputs_(std::move(inputs)) {}
  [[nodiscard]] const std::vector<std::string>& inputs() const { return inputs_; }
  /// What its inputs get when no controller commands them (before write): 0 on hardware; a
  /// scenario's excitation in simulation.
  virtual void uncommanded(std::span<double> commands) { std::fill(commands.begin(), commands.end(), 0.0); }
  /// One command per input, within the loop's saturation.
  virtual void write(std::span<const double> commands) = 0;
  /// The safe state, in this tick: see the kinds below.
  virtual void safeStop() = 0;

 private:
  std::vector<std::string> inputs_;
};

/// Voltage-, current- or torque-commanded drives (the platform's motors, the SR's joints).
/// safeStop(): zero command, brake on.
class Drives : public Actuator {
 public:
  using Actuator::Actuator;
};

/// The SR's thrusters. safeStop(): every valve closed.
class Thrusters : public Actuator {
 public:
  using Actuator::Actuator;
};

}  // namespace freefloat::station
