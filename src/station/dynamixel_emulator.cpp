#include "freefloat/station/dynamixel_emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "freefloat/station/dynamixel_bus.hpp"

namespace freefloat::dynamixel {
namespace {

void putLittleEndian(std::array<std::uint8_t, 256>& table, std::size_t address, std::uint32_t v,
                     std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) table[address + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::uint32_t tableValue(const std::array<std::uint8_t, 256>& table, std::size_t address, std::size_t size) {
  return littleEndian(table, address, size);
}

constexpr std::uint8_t kFirmwareVersion = 41;
constexpr std::size_t kOperatingModeAddress = 11;

}  // namespace

DynamixelEmulator::DynamixelEmulator(const std::vector<EmulatedServo>& servos, const RadioLink& link)
    : epoch_(std::chrono::steady_clock::now()), link_(link), random_(link.seed) {
  std::array<bool, 256> seen{};
  for (const EmulatedServo& s : servos) {
    if (s.id > kMaxId || seen[s.id])
      throw std::invalid_argument("DynamixelEmulator: id " + std::to_string(s.id) +
                                  " is past 252 or repeated");
    if (!(s.time_constant_s > 0.0))
      throw std::invalid_argument("DynamixelEmulator: time constant must be > 0");
    seen[s.id] = true;
    Servo servo;
    servo.model = s;
    auto& t = servo.table;
    putLittleEndian(t, kModelNumberAddress, kMx28ModelNumber, 2);
    t[6] = kFirmwareVersion;
    t[7] = s.id;
    t[8] = 1;  // 57600 bps
    t[kReturnDelayTimeAddress] = 250;
    t[kOperatingModeAddress] = 3;  // position control
    t[13] = 2;                     // protocol 2.0
    putLittleEndian(t, 48, 4095, 4);
    t[63] = 52;  // shutdown on overheating, electrical shock, overload
    t[68] = 2;   // status return level: answer everything
    putLittleEndian(t, kGoalPositionAddress, static_cast<std::uint32_t>(s.position), 4);
    putLittleEndian(t, kPresentPositionAddress, static_cast<std::uint32_t>(s.position), 4);
    servo.position = s.position;
    servos_.push_back(servo);
  }
  std::sort(servos_.begin(), servos_.end(),
            [](const Servo& a, const Servo& b) { return a.model.id < b.model.id; });
  std::array<char, 128> name{};
  if (::openpty(&master_, &slave_, name.data(), nullptr, nullptr) != 0)
    throw std::runtime_error(std::string("DynamixelEmulator: openpty: ") + std::strerror(errno));
  path_ = name.data();
  // Raw before any user opens it: a pty starts in canonical mode with echo, which would send
  // every instruction straight back.
  termios tio{};
  ::tcgetattr(slave_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave_, TCSANOW, &tio);
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  ::fcntl(master_, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave_, F_SETFD, FD_CLOEXEC);
  thread_ = std::thread([this] { run(); });
}

DynamixelEmulator::~DynamixelEmulator() {
  quit_ = true;
  thread_.join();
  ::close(master_);
  ::close(slave_);
}

double DynamixelEmulator::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void DynamixelEmulator::corruptReplies(int count) {
  const std::lock_guard lock(mutex_);
  corrupt_ = std::max(count, 0);
}

void DynamixelEmulator::muteReplies(int count) {
  const std::lock_guard lock(mutex_);
  mute_ = std::max(count, 0);
}

void DynamixelEmulator::raiseHardwareError(std::uint8_t id, std::uint8_t bits) {
  const std::lock_guard lock(mutex_);
  Servo* s = find(id);
  if (!s) throw std::invalid_argument("DynamixelEmulator: no servo " + std::to_string(id));
  advance(*s, now());
  s->table[kHardwareErrorStatusAddress] |= bits;
  s->table[kTorqueEnableAddress] = 0;  // the shutdown: only a reboot brings the torque back
}

void DynamixelEmulator::garbageBeforeNextReply(std::size_t bytes) {
  const std::lock_guard lock(mutex_);
  garbage_ = bytes;
}

void DynamixelEmulator::setLink(const RadioLink& link) {
  const std::lock_guard lock(mutex_);
  link_ = link;
  random_.seed(link.seed);
}

std::int32_t DynamixelEmulator::presentPosition(std::uint8_t id) {
  const std::lock_guard lock(mutex_);
  Servo* s = find(id);
  if (!s) throw std::invalid_argument("DynamixelEmulator: no servo " + std::to_string(id));
  advance(*s, now());
  return static_cast<std::int32_t>(tableValue(s->table, kPresentPositionAddress, 4));
}

void DynamixelEmulator::drive(std::uint8_t id, std::int32_t ticks) {
  const std::lock_guard lock(mutex_);
  Servo* s = find(id);
  if (!s) throw std::invalid_argument("DynamixelEmulator: no servo " + std::to_string(id));
  s->driven = true;
  s->position = ticks;
  putLittleEndian(s->table, kPresentPositionAddress, static_cast<std::uint32_t>(ticks), 4);
}

std::int32_t DynamixelEmulator::goalPosition(std::uint8_t id) const {
  const std::lock_guard lock(mutex_);
  const Servo* s = find(id);
  if (!s) throw std::invalid_argument("DynamixelEmulator: no servo " + std::to_string(id));
  return static_cast<std::int32_t>(tableValue(s->table, kGoalPositionAddress, 4));
}

bool DynamixelEmulator::torqueEnabled(std::uint8_t id) const {
  const std::lock_guard lock(mutex_);
  const Servo* s = find(id);
  if (!s) throw std::invalid_argument("DynamixelEmulator: no servo " + std::to_string(id));
  return s->table[kTorqueEnableAddress] != 0;
}

DynamixelEmulatorCounters DynamixelEmulator::counters() const {
  const std::lock_guard lock(mutex_);
  DynamixelEmulatorCounters c = counters_;
  c.bad_packets = parser_.counters().crc_errors + parser_.counters().bad_packets;
  return c;
}

DynamixelEmulator::Servo* DynamixelEmulator::find(std::uint8_t id) {
  for (Servo& s : servos_)
    if (s.model.id == id) return &s;
  return nullptr;
}

const DynamixelEmulator::Servo* DynamixelEmulator::find(std::uint8_t id) const {
  for (const Servo& s : servos_)
    if (s.model.id == id) return &s;
  return nullptr;
}

void DynamixelEmulator::advance(Servo& servo, double t) {
  const double dt = std::max(t - servo.updated, 0.0);
  servo.updated = t;
  if (servo.table[kTorqueEnableAddress] == 0 || servo.driven) return;  // limp, or moved from outside
  const auto goal =
      static_cast<double>(static_cast<std::int32_t>(tableValue(servo.table, kGoalPositionAddress, 4)));
  servo.position = goal + (servo.position - goal) * std::exp(-dt / servo.model.time_constant_s);
  putLittleEndian(servo.table, kPresentPositionAddress,
                  static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(servo.position))), 4);
}

double DynamixelEmulator::passLink(double& free_at, double t, std::size_t bytes) const {
  // The radio sends one thing at a time at its throughput, then it takes the latency to arrive.
  const double start = std::max(t, free_at);
  free_at = start + (link_.bytes_per_s > 0.0 ? static_cast<double>(bytes) / link_.bytes_per_s : 0.0);
  return free_at + link_.latency_s;
}

bool DynamixelEmulator::lose() {
  if (link_.loss_probability <= 0.0) return false;
  if (std::uniform_real_distribution<double>(0.0, 1.0)(random_) >= link_.loss_probability) return false;
  ++counters_.lost;
  return true;
}

void DynamixelEmulator::reply(Servo& servo, std::span<const std::uint8_t> params, std::uint8_t error,
                              double& ready) {
  // Each servo waits its Return Delay Time after the instruction (or the previous reply).
  ready += servo.table[kReturnDelayTimeAddress] * 2e-6;
  if (servo.table[kHardwareErrorStatusAddress] != 0) error |= kAlertBit;
  Timed out;
  if (garbage_ > 0) {
    // Noise without 0xFF, so it never forms a header by itself.
    for (std::size_t i = 0; i < garbage_; ++i)
      out.bytes.push_back(static_cast<std::uint8_t>(random_() % 0xFF));
    counters_.garbage_bytes += garbage_;
    garbage_ = 0;
  }
  std::vector<std::uint8_t> packet;
  buildStatus(servo.model.id, error, params, packet);
  if (corrupt_ > 0) {
    --corrupt_;
    packet.back() ^= 0x5A;
    ++counters_.corrupted;
  }
  if (mute_ > 0) {
    --mute_;
    ++counters_.muted;
    return;
  }
  if (lose()) return;
  out.bytes.insert(out.bytes.end(), packet.begin(), packet.end());
  out.due = passLink(downlink_free_, ready, out.bytes.size());
  outgoing_.push_back(std::move(out));
  ++counters_.replies;
}

void DynamixelEmulator::writeTable(Servo& servo, std::size_t address, std::span<const std::uint8_t> data,
                                   double t) {
  advance(servo, t);  // the lag so far ran toward the old goal
  const bool faulted = servo.table[kHardwareErrorStatusAddress] != 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::size_t a = address + i;
    if (a == kTorqueEnableAddress && faulted) continue;  // shut down until rebooted
    if (a == kHardwareErrorStatusAddress || a == kModelNumberAddress || a == kModelNumberAddress + 1)
      continue;
    servo.table[a] = data[i];
  }
}

void DynamixelEmulator::handle(const Packet& packet, double t) {
  if (packet.isStatus()) return;
  ++counters_.instructions;
  const std::uint8_t id = packet.id;
  const auto& p = packet.params;
  double ready = t;
  const auto address = static_cast<std::size_t>(littleEndian(p, 0, 2));
  switch (static_cast<Instruction>(packet.instruction)) {
    case Instruction::kPing: {
      for (Servo& s : servos_) {
        if (id != kBroadcastId && s.model.id != id) continue;
        const std::array<std::uint8_t, 3> info{s.table[0], s.table[1], s.table[6]};
        reply(s, info, 0, ready);
      }
      return;
    }
    case Instruction::kRead: {
      Servo* s = find(id);
      if (!s) return;
      const auto length = static_cast<std::size_t>(littleEndian(p, 2, 2));
      if (p.size() != 4 || address + length > s->table.size()) {
        reply(*s, {}, static_cast<std::uint8_t>(StatusError::kDataRange), ready);
        return;
      }
      advance(*s, t);
      reply(*s, std::span<const std::uint8_t>(s->table.data() + address, length), 0, ready);
      return;
    }
    case Instruction::kWrite: {
      const std::span<const std::uint8_t> data =
          p.size() > 2 ? std::span(p).subspan(2) : std::span<const std::uint8_t>{};
      for (Servo& s : servos_) {
        if (id != kBroadcastId && s.model.id != id) continue;
        if (p.size() < 3 || address + data.size() > s.table.size()) {
          if (id != kBroadcastId) reply(s, {}, static_cast<std::uint8_t>(StatusError::kDataLength), ready);
          continue;
        }
        writeTable(s, address, data, t);
        if (id != kBroadcastId) reply(s, {}, 0, ready);  // broadcast writes are not answered
      }
      return;
    }
    case Instruction::kSyncRead: {
      const auto length = static_cast<std::size_t>(littleEndian(p, 2, 2));
      if (id != kBroadcastId || p.size() < 5 || address + length > 256) return;
      // One status packet per listed servo, in the order of the list.
      for (std::size_t k = 4; k < p.size(); ++k) {
        Servo* s = find(p[k]);
        if (!s) continue;
        advance(*s, t);
        reply(*s, std::span<const std::uint8_t>(s->table.data() + address, length), 0, ready);
      }
      return;
    }
    case Instruction::kSyncWrite: {
      const auto length = static_cast<std::size_t>(littleEndian(p, 2, 2));
      if (id != kBroadcastId || p.size() < 4 || length == 0 || address + length > 256) return;
      for (std::size_t k = 4; k + 1 + length <= p.size(); k += 1 + length)
        if (Servo* s = find(p[k]))
          writeTable(*s, address, std::span<const std::uint8_t>(p.data() + k + 1, length), t);
      return;
    }
    case Instruction::kReboot: {
      Servo* s = find(id);
      if (!s) return;
      advance(*s, t);
      s->table[kHardwareErrorStatusAddress] = 0;
      s->table[kTorqueEnableAddress] = 0;
      ++counters_.reboots;
      reply(*s, {}, 0, ready);
      return;
    }
    default: {
      if (Servo* s = find(id))
        reply(*s, {}, static_cast<std::uint8_t>(StatusError::kInstructionError), ready);
      return;
    }
  }
}

void DynamixelEmulator::flushOutgoing(double t) {
  while (!outgoing_.empty() && outgoing_.front().due <= t) {
    unsent_.insert(unsent_.end(), outgoing_.front().bytes.begin(), outgoing_.front().bytes.end());
    outgoing_.pop_front();
  }
  while (!unsent_.empty()) {
    const ssize_t n = ::write(master_, unsent_.data(), unsent_.size());
    if (n <= 0) return;  // the pty is full (or interrupted): the rest goes next turn
    unsent_.erase(unsent_.begin(), unsent_.begin() + n);
  }
}

void DynamixelEmulator::run() {
  std::array<std::uint8_t, 1024> buffer{};
  Packet packet;
  while (!quit_) {
    double wait = 0.01;
    bool want_out = false;
    {
      const std::lock_guard lock(mutex_);
      const double t = now();
      if (!incoming_.empty()) wait = std::min(wait, incoming_.front().due - t);
      if (!outgoing_.empty()) wait = std::min(wait, outgoing_.front().due - t);
      want_out = !unsent_.empty();
    }
    const auto ns = static_cast<long>(std::max(wait, 0.0) * 1e9);
    const timespec timeout{ns / 1'000'000'000L, ns % 1'000'000'000L};
    pollfd p{master_, static_cast<short>(POLLIN | (want_out ? POLLOUT : 0)), 0};
    ::ppoll(&p, 1, &timeout, nullptr);
    const std::lock_guard lock(mutex_);
    for (;;) {
      const ssize_t n = ::read(master_, buffer.data(), buffer.size());
      if (n <= 0) break;
      Timed in;
      in.bytes.assign(buffer.begin(), buffer.begin() + n);
      in.due = passLink(uplink_free_, now(), in.bytes.size());
      incoming_.push_back(std::move(in));
    }
    const double t = now();
    while (!incoming_.empty() && incoming_.front().due <= t) {
      parser_.feed(incoming_.front().bytes);
      incoming_.pop_front();
      while (parser_.next(packet)) {
        if (lose()) continue;  // the radio lost the instruction
        handle(packet, t);
      }
    }
    flushOutgoing(now());
  }
}

}  // namespace freefloat::dynamixel
