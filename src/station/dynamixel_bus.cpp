#include "freefloat/station/dynamixel_bus.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

namespace freefloat::dynamixel {
namespace {

speed_t speedFor(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 2000000:
      return B2000000;
    case 3000000:
      return B3000000;
    case 4000000:
      return B4000000;
    default:
      throw SerialError("SerialPort: baud rate " + std::to_string(baud) +
                        " is not one termios names (9600 .. 4000000, see dynamixel_bus.hpp)");
  }
}

timespec toTimespec(double seconds) {
  const auto ns = static_cast<long long>(std::max(seconds, 0.0) * 1e9);
  return {static_cast<time_t>(ns / 1'000'000'000LL), static_cast<long>(ns % 1'000'000'000LL)};
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Bytes of a status packet around its parameters: header, id, LEN, 0x55, error, CRC.
constexpr std::size_t kStatusOverhead = 11;

}  // namespace

SerialPort::SerialPort(const std::string& path, int baud) : path_(path), baud_(baud) {
  const speed_t speed = speedFor(baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw SerialError("SerialPort: cannot open " + path + ": " + std::strerror(errno));
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    const std::string message = "SerialPort: " + path + " is not a terminal: " + std::strerror(errno);
    ::close(fd_);
    throw SerialError(message);
  }
  // Raw 8N1: no echo, no line editing, no CR/LF translation, no software or hardware flow
  // control (a 0x11 or 0x13 in a packet is data).
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string message = "SerialPort: cannot configure " + path + ": " + std::strerror(errno);
    ::close(fd_);
    throw SerialError(message);
  }
  ::tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() { ::close(fd_); }

void SerialPort::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR)
      throw SerialError("SerialPort: write to " + path_ + ": " + std::strerror(errno));
    pollfd p{fd_, POLLOUT, 0};
    const timespec wait = toTimespec(0.1);
    ::ppoll(&p, 1, &wait, nullptr);
  }
}

std::size_t SerialPort::read(std::span<std::uint8_t> buffer, double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  const timespec wait = toTimespec(timeout_s);
  if (::ppoll(&p, 1, &wait, nullptr) <= 0) return 0;
  const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void SerialPort::discardInput() { ::tcflush(fd_, TCIFLUSH); }

DynamixelBus::DynamixelBus(const std::string& path, std::vector<std::uint8_t> ids,
                           const DynamixelBusOptions& options)
    : port_(path, options.baud), ids_(std::move(ids)), options_(options) {
  std::array<bool, 256> seen{};
  for (const std::uint8_t id : ids_) {
    if (id > kMaxId) throw std::invalid_argument("DynamixelBus: id " + std::to_string(id) + " is past 252");
    if (seen[id]) throw std::invalid_argument("DynamixelBus: id " + std::to_string(id) + " listed twice");
    seen[id] = true;
  }
  if (options_.retries < 0) throw std::invalid_argument("DynamixelBus: retries must be >= 0");
  request_.reserve(kPacketOverhead + 2 * (5 + 5 * ids_.size()));
  pending_.reserve(ids_.size() + 1);
  packet_.params.reserve(256);
}

double DynamixelBus::timeoutFor(std::size_t bytes_out, std::size_t bytes_in, int replies) const {
  const auto bytes = static_cast<double>(bytes_out + bytes_in);
  double t = bytes * 10.0 / options_.baud + replies * options_.return_delay_s + options_.timeout_margin_s;
  if (options_.link_bytes_per_s > 0.0) t += bytes / options_.link_bytes_per_s;
  return t + 2.0 * options_.link_latency_s;
}

const DynamixelBusCounters& DynamixelBus::counters() const {
  counters_.crc_errors = parser_.counters().crc_errors;
  counters_.garbage_bytes = parser_.counters().garbage_bytes;
  return counters_;
}

void DynamixelBus::noteStatus(const Packet& packet) {
  ServoHealth& h = health_[packet.id];
  h.error = packet.error;
  h.hardware_alert = hasAlert(packet.error);
  h.answered = true;
  if (packet.error != 0) {
    ++h.status_errors;
    ++counters_.status_errors;
  }
  if (h.hardware_alert) ++counters_.alerts;
}

template <class Build, class Take>
BusReadResult DynamixelBus::transact(std::span<const std::uint8_t> targets, std::size_t reply_params,
                                     Build build, Take take) {
  BusReadResult result;
  ++counters_.transactions;
  pending_.assign(targets.begin(), targets.end());
  for (const std::uint8_t id : targets) health_[id].answered = false;
  for (int attempt = 0; attempt <= options_.retries && !pending_.empty(); ++attempt) {
    if (attempt > 0) ++counters_.retries;
    ++result.attempts;
    build(std::span<const std::uint8_t>(pending_), request_);
    // Late replies to an earlier attempt would otherwise be read as this one's.
    port_.discardInput();
    parser_.clear();
    const std::uint64_t crc_before = parser_.counters().crc_errors;
    port_.write(request_);
    const double timeout = timeoutFor(request_.size(), pending_.size() * (kStatusOverhead + reply_params),
                                      static_cast<int>(pending_.size()));
    const auto start = std::chrono::steady_clock::now();
    while (!pending_.empty()) {
      // Each corrupt reply is one servo's answer that will not come: retry without waiting.
      if (parser_.counters().crc_errors - crc_before >= pending_.size()) break;
      const double left = timeout - secondsSince(start);
      if (left <= 0.0) break;
      const std::size_t n = port_.read(chunk_, left);
      if (n == 0) continue;
      parser_.feed(std::span<const std::uint8_t>(chunk_.data(), n));
      while (parser_.next(packet_)) {
        if (!packet_.isStatus()) continue;
        const auto it = std::find(pending_.begin(), pending_.end(), packet_.id);
        if (it == pending_.end()) continue;  // not asked, or already answered
        noteStatus(packet_);
        take(packet_);
        pending_.erase(it);
      }
    }
  }
  result.missing = static_cast<int>(pending_.size());
  result.answered = static_cast<int>(targets.size()) - result.missing;
  if (result.missing > 0) ++counters_.timeouts;
  for (const std::uint8_t id : pending_) ++health_[id].timeouts;
  for (const std::uint8_t id : targets)
    if (health_[id].answered && health_[id].hardware_alert) result.hardware_alert = true;
  return result;
}

void DynamixelBus::writeGoalPositions(std::span<const std::int32_t> goals) {
  if (goals.size() != ids_.size())
    throw std::invalid_argument("DynamixelBus: " + std::to_string(goals.size()) + " goals for " +
                                std::to_string(ids_.size()) + " servos");
  buildSyncWrite32(kGoalPositionAddress, ids_, goals, request_);
  port_.write(request_);
}

BusReadResult DynamixelBus::readPresentPositions(std::span<std::int32_t> positions) {
  if (positions.size() != ids_.size())
    throw std::invalid_argument("DynamixelBus: " + std::to_string(positions.size()) + " positions for " +
                                std::to_string(ids_.size()) + " servos");
  return transact(
      ids_, 4,
      [](std::span<const std::uint8_t> pending, std::vector<std::uint8_t>& out) {
        buildSyncRead(kPresentPositionAddress, 4, pending, out);
      },
      [&](const Packet& p) {
        if (p.params.size() < 4) return;  // an error status without data
        const auto k = static_cast<std::size_t>(std::find(ids_.begin(), ids_.end(), p.id) - ids_.begin());
        positions[k] = static_cast<std::int32_t>(littleEndian(p.params, 0, 4));
      });
}

BusReadResult DynamixelBus::cycle(std::span<const std::int32_t> goals, std::span<std::int32_t> positions) {
  writeGoalPositions(goals);
  return readPresentPositions(positions);
}

std::optional<std::uint16_t> DynamixelBus::ping(std::uint8_t id) {
  std::optional<std::uint16_t> model;
  const std::array<std::uint8_t, 1> target{id};
  transact(
      target, 3,
      [](std::span<const std::uint8_t> pending, std::vector<std::uint8_t>& out) {
        buildPing(pending[0], out);
      },
      [&](const Packet& p) { model = static_cast<std::uint16_t>(littleEndian(p.params, 0, 2)); });
  return model;
}

std::optional<std::vector<std::uint8_t>> DynamixelBus::read(std::uint8_t id, std::uint16_t address,
                                                            std::uint16_t length) {
  std::optional<std::vector<std::uint8_t>> data;
  const std::array<std::uint8_t, 1> target{id};
  transact(
      target, length,
      [&](std::span<const std::uint8_t> pending, std::vector<std::uint8_t>& out) {
        buildRead(pending[0], address, length, out);
      },
      [&](const Packet& p) {
        if (statusError(p.error) == StatusError::kNone && p.params.size() == length) data = p.params;
      });
  return data;
}

bool DynamixelBus::write(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data) {
  bool ok = false;
  const std::array<std::uint8_t, 1> target{id};
  transact(
      target, 0,
      [&](std::span<const std::uint8_t> pending, std::vector<std::uint8_t>& out) {
        buildWrite(pending[0], address, data, out);
      },
      [&](const Packet& p) { ok = statusError(p.error) == StatusError::kNone; });
  return ok;
}

bool DynamixelBus::setTorque(std::uint8_t id, bool on) {
  const std::array<std::uint8_t, 1> value{static_cast<std::uint8_t>(on ? 1 : 0)};
  return write(id, kTorqueEnableAddress, value);
}

std::optional<std::uint8_t> DynamixelBus::hardwareErrorStatus(std::uint8_t id) {
  const auto bytes = read(id, kHardwareErrorStatusAddress, 1);
  if (!bytes) return std::nullopt;
  return (*bytes)[0];
}

bool DynamixelBus::reboot(std::uint8_t id) {
  bool ok = false;
  const std::array<std::uint8_t, 1> target{id};
  transact(
      target, 0,
      [](std::span<const std::uint8_t> pending, std::vector<std::uint8_t>& out) {
        buildReboot(pending[0], out);
      },
      [&](const Packet& p) { ok = statusError(p.error) == StatusError::kNone; });
  return ok;
}

}  // namespace freefloat::dynamixel
