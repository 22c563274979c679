#pragma once
// The `dynamixel` backend of position servos: Dynamixel servos (the SR's MX-28s) on one
// Protocol 2.0 bus (dynamixel_bus.hpp). One sync cycle takes from one to tens of ms (the baud
// rate, the servos' return delay, a radio link), so the bus has a thread of its own that cycles
// at `rate_hz`; the 1 kHz loop's read(), write() and hold() only exchange values with it and
// never wait for the serial line. For hardware-in-the-loop runs without hardware the device can
// own a DynamixelEmulator and open its pseudo terminal.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "freefloat/station/devices.hpp"
#include "freefloat/station/dynamixel_bus.hpp"
#include "freefloat/station/dynamixel_emulator.hpp"

namespace freefloat::station {

/// One joint's servo and how the joint angle maps to its position counts.
struct ServoJoint {
  std::uint8_t id = 1;
  /// 4096 for the MX-28 (0.088° a count, the e-Manual's Goal Position unit).
  double counts_per_revolution = 4096.0;
  /// The count at joint angle 0; 2048 is the middle of the MX-28's 0..4095 in position mode.
  std::int32_t zero = 2048;
  /// +1 when the angle grows with the count, -1 for a servo mounted the other way.
  int sign = 1;
};

/// sign · (counts − zero) · 2π / counts_per_revolution.
[[nodiscard]] double radiansFromCounts(std::int32_t counts, const ServoJoint& joint);
/// The nearest count to `radians` (finite), saturated to the int32 range.
[[nodiscard]] std::int32_t countsFromRadians(double radians, const ServoJoint& joint);
/// Register 70's bits in words ("overload", "overheating, overload"); a bare alert bit (0x80:
/// register 70 not read yet) is "hardware alert"; "" for 0.
[[nodiscard]] std::string hardwareErrorText(std::uint8_t bits);

struct DynamixelServosOptions {
  /// The serial device (/dev/ttyUSB0 on a U2D2); ignored when the device owns an emulator.
  std::string port;
  /// One per joint, in the order of joints().
  std::vector<ServoJoint> servos;
  /// The bus: baud (here, not elsewhere), return delay, retries, margin, radio link.
  dynamixel::DynamixelBusOptions bus;
  /// Cycles per second of the bus thread; a slower bus completes fewer, never a burst.
  double rate_hz = 100.0;
};

/// health() after each read(): `fresh` when a cycle completed since the last read, `age` since
/// the last complete cycle (every servo answered; infinity before the first), `sequence` the
/// complete cycles, `errors` the bus's CRC errors + timeouts (a cycle still silent after its
/// retries), `status` the first faulty servo's (in joint order) Hardware Error Status bits.
/// The watchdog names only the device; faultyJoint() and faultText() name the servo.
class DynamixelServos final : public PositionServos {
 public:
  /// Opens the bus (the emulator's pty with `emulator`). Throws std::invalid_argument (a
  /// servo list that does not match the joints, a bad calibration or rate) or SerialError.
  DynamixelServos(std::string name, std::vector<std::string> joints, DynamixelServosOptions options,
                  std::unique_ptr<dynamixel::DynamixelEmulator> emulator = {});
  ~DynamixelServos() override;

  /// Reads the present positions and each servo's Hardware Error Status, sets the goals to
  /// the present positions and turns the torque on (a servo with a hardware error refuses it
  /// and shows in status), then starts the bus thread: until the first write() the servos
  /// hold where they are. Throws std::runtime_error naming a servo that does not answer.
  void start() override;
  /// Stops the bus thread after the cycle in flight (at most retries + 1 timeouts). The
  /// torque stays on: the SR's arm would fall without it, so the servos keep their last goals
  /// until the operator switches them off.
  void stop() noexcept override;
  /// The latest published positions (rad) and health; without waiting: if the bus thread is
  /// publishing just then, the previous values stay (not fresh).
  void read(std::span<double> positions) override;
  /// Goals (rad) for the next cycle; a goal that is not finite keeps that servo's last goal.
  void write(std::span<const double> goals) override;
  /// On entering hold: goals = the positions of the last read(); while held they stay.
  void hold() override;

  /// The operator's reset: at its next cycle the bus thread reboots each servo with a hardware
  /// error (the only way out of its shutdown), sets its goal to where it is and turns its
  /// torque back on. Returns at once.
  void reboot();
  /// The operator's reset: reboot().
  void reset() override { reboot(); }
  [[nodiscard]] std::string statusText() const override { return faultText(); }

  /// As of the last read(): the first joint whose servo reports a hardware error, or -1.
  [[nodiscard]] int faultyJoint() const;
  /// As of the last read(): a joint's Hardware Error Status bits (0x80 alone: alert, not read yet).
  [[nodiscard]] std::uint8_t servoStatus(std::size_t joint) const { return seen_.status[joint]; }
  /// "joint elbow (id 3): overload" for the first faulty servo; the bus thread's error if
  /// it stopped on one; "" when healthy. Allocates: for the console and fault reports.
  [[nodiscard]] std::string faultText() const;
  [[nodiscard]] bool holding() const { return holding_; }
  [[nodiscard]] const std::vector<ServoJoint>& servos() const { return options_.servos; }
  /// The emulated bus (hardware-in-the-loop without hardware), or nullptr.
  [[nodiscard]] dynamixel::DynamixelEmulator* emulator() { return emulator_.get(); }

 private:
  // What the bus thread publishes and read() copies.
  struct Snapshot {
    std::vector<std::int32_t> counts;
    std::vector<std::uint8_t> status;
    std::uint64_t sequence = 0;
    std::uint64_t errors = 0;
    std::chrono::steady_clock::time_point complete{};  // of the last complete cycle
    bool failed = false;                               // the bus thread stopped on an exception
  };

  void run();
  void cycleOnce();
  void updateStatus();
  void rearm();
  void publish(bool complete);
  void offerGoals();
  [[nodiscard]] std::uint64_t busErrors() const;

  DynamixelServosOptions options_;
  std::unique_ptr<dynamixel::DynamixelEmulator> emulator_;  // before the bus: it must outlive it
  std::unique_ptr<dynamixel::DynamixelBus> bus_;
  std::chrono::steady_clock::duration period_{};

  // The bus thread's own.
  std::vector<std::int32_t> cycle_goals_, cycle_counts_;
  std::vector<std::uint8_t> cycle_status_;
  std::vector<bool> rearm_;  // rebooted, torque not back on yet
  std::string failure_;      // the exception that stopped the thread (read after join)

  // The loop's own.
  Snapshot seen_;
  std::vector<std::int32_t> offered_;  // goals not yet taken by the bus side
  bool offer_pending_ = false;
  bool holding_ = false;

  std::mutex goals_mutex_;  // goals_, between write()/hold() and the bus thread
  std::vector<std::int32_t> goals_;
  std::mutex snapshot_mutex_;  // published_
  Snapshot published_;
  std::mutex wake_mutex_;  // quit_, reboot_
  std::condition_variable wake_;
  bool quit_ = false;
  bool reboot_ = false;
  std::thread thread_;
};

}  // namespace freefloat::station
