#pragma once
// A Dynamixel Protocol 2.0 bus on a serial port: SerialPort (termios, raw 8N1) and
// DynamixelBus, which runs one sync write of goal positions and one sync read of present
// positions per control cycle, with timeouts sized from the baud rate, the bytes, the servos'
// return delay and the link, and retries of what did not answer.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "freefloat/station/dynamixel_protocol.hpp"

namespace freefloat::dynamixel {

/// MX-28 (Protocol 2.0 firmware) control table addresses used here (the e-Manual's MX-28(2.0) page).
inline constexpr std::uint16_t kModelNumberAddress = 0;
inline constexpr std::uint16_t kReturnDelayTimeAddress = 9;  // 2 µs per unit, default 250
inline constexpr std::uint16_t kTorqueEnableAddress = 64;
inline constexpr std::uint16_t kHardwareErrorStatusAddress = 70;
inline constexpr std::uint16_t kGoalPositionAddress = 116;  // int32, 4096 per revolution
inline constexpr std::uint16_t kPresentPositionAddress = 132;
inline constexpr std::uint16_t kMx28ModelNumber = 30;

/// A port that cannot be opened or configured, a baud rate termios has no name for.
class SerialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A serial port in raw mode: 8 data bits, no parity, 1 stop bit, no flow control, no echo,
/// no line editing. On a USB adapter (FTDI, as the U2D2 and USB2Dynamixel), the driver's
/// latency timer holds received bytes for up to 16 ms by default: set it to 1 ms
/// (/sys/bus/usb-serial/devices/ttyUSB0/latency_timer) or every transaction waits that long.
class SerialPort {
 public:
  /// Opens `path` (a tty or pty slave) at `baud` bits per second: 9600, 19200, 38400, 57600,
  /// 115200, 230400, 460800, 500000, 576000, 921600, 1000000, 2000000, 3000000 or 4000000.
  /// Throws SerialError.
  SerialPort(const std::string& path, int baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Writes all of `bytes`, waiting for the port as needed. Throws SerialError.
  void write(std::span<const std::uint8_t> bytes);
  /// Waits up to `timeout_s` for input; returns what arrived (0 bytes on a timeout).
  std::size_t read(std::span<std::uint8_t> buffer, double timeout_s);
  /// Drops bytes received but not read (late replies of a previous transaction).
  void discardInput();

  [[nodiscard]] int baud() const { return baud_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  int baud_;
  int fd_ = -1;
};

struct DynamixelBusOptions {
  int baud = 57600;
  /// The servos' Return Delay Time (register 9 × 2 µs; 250 = 500 µs by default). Set it low
  /// (e.g. 0) on the servos for a fast loop; the timeout allows it once per reply.
  double return_delay_s = 500e-6;
  /// Attempts after the first for what did not answer (a timeout or a bad CRC).
  int retries = 2;
  /// Allowance for the OS, the USB adapter's latency timer and the servo's own processing.
  double timeout_margin_s = 0.01;
  /// A transparent radio serial link (XBee-class) in the way: its one-way latency (the
  /// timeout allows it twice) and its throughput in bytes/s (0: the baud rate alone).
  double link_latency_s = 0.0;
  double link_bytes_per_s = 0.0;
};

/// What the bus knows of one servo.
struct ServoHealth {
  std::uint8_t error = 0;  // the last status packet's error byte
  bool hardware_alert = false;
  bool answered = false;  // in the last transaction addressed to it
  std::uint64_t timeouts = 0;
  std::uint64_t status_errors = 0;  // status packets with a non-zero error byte
};

struct DynamixelBusCounters {
  std::uint64_t transactions = 0;
  std::uint64_t retries = 0;
  std::uint64_t timeouts = 0;  // transactions that ended with a servo still silent
  std::uint64_t crc_errors = 0;
  std::uint64_t garbage_bytes = 0;
  std::uint64_t status_errors = 0;
  std::uint64_t alerts = 0;  // status packets with the hardware-error alert bit
};

/// What a sync read (or a cycle) got.
struct BusReadResult {
  int answered = 0;
  int missing = 0;              // servos silent after every retry: their positions are not updated
  int attempts = 0;             // 1 + retries used
  bool hardware_alert = false;  // some servo answered with the alert bit
  [[nodiscard]] bool ok() const { return missing == 0; }
};

class DynamixelBus {
 public:
  /// Opens `path`; `ids` are the servos cycle() addresses, in order. Throws SerialError or
  /// std::invalid_argument (an id past 252, a repeated id).
  DynamixelBus(const std::string& path, std::vector<std::uint8_t> ids,
               const DynamixelBusOptions& options = {});

  /// One control cycle: sync write of `goals` (ticks, one per id) to Goal Position, then sync
  /// read of Present Position into `positions`.
  BusReadResult cycle(std::span<const std::int32_t> goals, std::span<std::int32_t> positions);
  /// The two halves of cycle().
  void writeGoalPositions(std::span<const std::int32_t> goals);
  BusReadResult readPresentPositions(std::span<std::int32_t> positions);

  /// Single-servo instructions, retried like the cycle; nothing (or false) if it stays silent.
  std::optional<std::uint16_t> ping(std::uint8_t id);
  std::optional<std::vector<std::uint8_t>> read(std::uint8_t id, std::uint16_t address, std::uint16_t length);
  /// True when the servo acknowledged with a status packet whose error number is 0 (the alert
  /// bit may be set: see health()).
  bool write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data);
  bool setTorque(std::uint8_t id, bool on);
  /// Register 70's bits (HardwareError), or nothing if the servo stays silent.
  std::optional<std::uint8_t> hardwareErrorStatus(std::uint8_t id);
  /// Reboot: clears a hardware error (and turns the torque off).
  bool reboot(std::uint8_t id);

  /// The time a transaction may take before it is given up: its bytes on the wire both ways
  /// at the baud rate (10 bits a byte) or the link's throughput, each reply's return delay,
  /// twice the link's latency, and the margin.
  [[nodiscard]] double timeoutFor(std::size_t bytes_out, std::size_t bytes_in, int replies) const;

  [[nodiscard]] const ServoHealth& health(std::uint8_t id) const { return health_[id]; }
  [[nodiscard]] const DynamixelBusCounters& counters() const;
  [[nodiscard]] const std::vector<std::uint8_t>& ids() const { return ids_; }
  [[nodiscard]] const DynamixelBusOptions& options() const { return options_; }

 private:
  // Sends `request` (rebuilt by `build` for the ids still pending) and collects one status
  // packet per pending id; `take` gets each. Returns the result over `targets`.
  template <class Build, class Take>
  BusReadResult transact(std::span<const std::uint8_t> targets, std::size_t reply_params, Build build,
                         Take take);
  void noteStatus(const Packet& packet);

  SerialPort port_;
  std::vector<std::uint8_t> ids_;
  DynamixelBusOptions options_;
  std::array<ServoHealth, 256> health_{};
  mutable DynamixelBusCounters counters_;
  PacketParser parser_;
  Packet packet_;
  std::vector<std::uint8_t> request_;
  std::vector<std::uint8_t> pending_;
  std::array<std::uint8_t, 512> chunk_{};
};

}  // namespace freefloat::dynamixel
