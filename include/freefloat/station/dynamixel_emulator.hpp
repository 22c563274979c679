#pragma once
// A Dynamixel bus on a pseudo terminal for tests and hardware-in-the-loop without hardware:
// servos with MX-28 (2.0) control tables answer Protocol 2.0 on the pty's master side, each
// moving its present position toward its goal with a first-order lag. Faults on demand
// (corrupt CRCs, silence, hardware errors, garbage) and a radio-link model (latency,
// throughput, loss) between the driver and the bus. The driver opens devicePath().
#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "freefloat/station/dynamixel_protocol.hpp"

namespace freefloat::dynamixel {

struct EmulatedServo {
  std::uint8_t id = 1;
  std::int32_t position = 2048;  // ticks at start, 4096 per revolution
  /// The first-order lag of present toward goal position (the MX-28's own loops, EST).
  double time_constant_s = 0.05;
};

/// A transparent serial radio (XBee-class) between the station and the bus, both ways.
struct RadioLink {
  double latency_s = 0.0;         // one way
  double bytes_per_s = 0.0;       // throughput; 0 = unlimited
  double loss_probability = 0.0;  // per packet, each way
  std::uint32_t seed = 1;
};

struct DynamixelEmulatorCounters {
  std::uint64_t instructions = 0;  // packets received and handled
  std::uint64_t replies = 0;       // status packets sent
  std::uint64_t corrupted = 0;     // replies sent with a wrong CRC
  std::uint64_t muted = 0;         // replies not sent (silence)
  std::uint64_t lost = 0;          // packets the radio lost, either way
  std::uint64_t garbage_bytes = 0;
  std::uint64_t reboots = 0;
  std::uint64_t bad_packets = 0;  // received with a bad CRC or layout
};

class DynamixelEmulator {
 public:
  /// Opens the pty (raw) and starts the bus thread. Throws std::runtime_error.
  explicit DynamixelEmulator(const std::vector<EmulatedServo>& servos, const RadioLink& link = {});
  ~DynamixelEmulator();
  DynamixelEmulator(const DynamixelEmulator&) = delete;
  DynamixelEmulator& operator=(const DynamixelEmulator&) = delete;

  /// The pty's slave, for SerialPort / DynamixelBus.
  [[nodiscard]] const std::string& devicePath() const { return path_; }

  // Faults, from the next reply on.
  /// The next `count` status packets go out with a wrong CRC.
  void corruptReplies(int count);
  /// The next `count` status packets are not sent (the instruction still takes effect).
  void muteReplies(int count);
  /// Sets `bits` in the servo's Hardware Error Status (70) and turns its torque off; every
  /// status packet it sends has the alert bit until a reboot.
  void raiseHardwareError(std::uint8_t id, std::uint8_t bits);
  /// `bytes` of noise on the line before the next status packet.
  void garbageBeforeNextReply(std::size_t bytes);
  void setLink(const RadioLink& link);

  /// From now on servo `id`'s present position is `ticks`, set from outside each control tick
  /// (a simulated joint, in hardware-in-the-loop runs), not its lag model's.
  void drive(std::uint8_t id, std::int32_t ticks);

  // The servos as the bus sees them.
  /// Present position now (the lag advanced to this instant).
  [[nodiscard]] std::int32_t presentPosition(std::uint8_t id);
  [[nodiscard]] std::int32_t goalPosition(std::uint8_t id) const;
  [[nodiscard]] bool torqueEnabled(std::uint8_t id) const;
  [[nodiscard]] DynamixelEmulatorCounters counters() const;

 private:
  struct Servo {
    EmulatedServo model;
    std::array<std::uint8_t, 256> table{};
    double position = 0.0;  // present, ticks, continuous
    double updated = 0.0;   // time of `position`
    bool driven = false;    // its position comes from drive(), not from the lag
  };
  struct Timed {
    double due = 0.0;
    std::vector<std::uint8_t> bytes;
  };

  void run();
  double now() const;
  Servo* find(std::uint8_t id);
  const Servo* find(std::uint8_t id) const;
  void advance(Servo& servo, double t);
  void handle(const Packet& packet, double t);
  void reply(Servo& servo, std::span<const std::uint8_t> params, std::uint8_t error, double& ready);
  void writeTable(Servo& servo, std::size_t address, std::span<const std::uint8_t> data, double t);
  double passLink(double& free_at, double t, std::size_t bytes) const;
  bool lose();
  void flushOutgoing(double t);

  std::string path_;
  int master_ = -1;
  int slave_ = -1;  // held open so the master never sees a hang-up between users
  std::chrono::steady_clock::time_point epoch_;
  std::atomic<bool> quit_{false};

  mutable std::mutex mutex_;  // everything below, between the bus thread and the test
  std::vector<Servo> servos_;
  RadioLink link_;
  std::mt19937 random_;
  DynamixelEmulatorCounters counters_;
  int corrupt_ = 0;
  int mute_ = 0;
  std::size_t garbage_ = 0;
  double uplink_free_ = 0.0;  // when the radio has passed what it was given, each way
  double downlink_free_ = 0.0;
  std::deque<Timed> incoming_;        // station -> bus, released when the link has passed it
  std::deque<Timed> outgoing_;        // bus -> station
  std::vector<std::uint8_t> unsent_;  // written to the pty when it has room
  PacketParser parser_;

  std::thread thread_;
};

}  // namespace freefloat::dynamixel
