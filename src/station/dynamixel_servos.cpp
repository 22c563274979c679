#include "freefloat/station/dynamixel_servos.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

namespace freefloat::station {

namespace {

std::string servoName(const std::vector<std::string>& joints, const ServoJoint& servo, std::size_t k) {
  return "joint " + joints[k] + " (id " + std::to_string(servo.id) + ")";
}

}  // namespace

double radiansFromCounts(std::int32_t counts, const ServoJoint& joint) {
  const double delta = static_cast<double>(counts) - static_cast<double>(joint.zero);
  return joint.sign * delta * (2.0 * std::numbers::pi / joint.counts_per_revolution);
}

std::int32_t countsFromRadians(double radians, const ServoJoint& joint) {
  const double counts =
      joint.zero + joint.sign * std::round(radians * joint.counts_per_revolution / (2.0 * std::numbers::pi));
  // Saturated before the cast: a huge goal is a far goal, not undefined behaviour.
  constexpr double kLow = std::numeric_limits<std::int32_t>::min();
  constexpr double kHigh = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::clamp(counts, kLow, kHigh));
}

std::string hardwareErrorText(std::uint8_t bits) {
  using namespace dynamixel;
  static constexpr std::pair<std::uint8_t, const char*> kNames[] = {
      {kInputVoltageError, "input voltage"},
      {kOverheatingError, "overheating"},
      {kMotorEncoderError, "motor encoder"},
      {kElectricalShockError, "electrical shock"},
      {kOverloadError, "overload"}};
  std::string text;
  for (const auto& [bit, name] : kNames)
    if ((bits & bit) != 0) text += (text.empty() ? "" : ", ") + std::string(name);
  if (text.empty() && bits != 0)
    text = (bits & ~kAlertBit) != 0 ? "unknown hardware error" : "hardware alert";
  return text;
}

DynamixelServos::DynamixelServos(std::string name, std::vector<std::string> joints,
                                 DynamixelServosOptions options,
                                 std::unique_ptr<dynamixel::DynamixelEmulator> emulator)
    : PositionServos(std::move(name), std::move(joints)),
      options_(std::move(options)),
      emulator_(std::move(emulator)) {
  const std::size_t n = this->joints().size();
  if (options_.servos.size() != n)
    throw std::invalid_argument(this->name() + ": " + std::to_string(options_.servos.size()) +
                                " servos for " + std::to_string(n) + " joints");
  for (std::size_t k = 0; k < n; ++k) {
    const ServoJoint& s = options_.servos[k];
    if (!(s.counts_per_revolution > 0.0) || !std::isfinite(s.counts_per_revolution))
      throw std::invalid_argument(this->name() + ": " + servoName(this->joints(), s, k) +
                                  ": counts_per_revolution must be positive");
    if (s.sign != 1 && s.sign != -1)
      throw std::invalid_argument(this->name() + ": " + servoName(this->joints(), s, k) +
                                  ": sign must be +1 or -1");
  }
  if (!(options_.rate_hz > 0.0) || !std::isfinite(options_.rate_hz))
    throw std::invalid_argument(this->name() + ": rate_hz must be positive");
  period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options_.rate_hz));

  std::vector<std::uint8_t> ids;
  ids.reserve(options_.servos.size());
  for (const ServoJoint& s : options_.servos) ids.push_back(s.id);
  bus_ = std::make_unique<dynamixel::DynamixelBus>(emulator_ ? emulator_->devicePath() : options_.port,
                                                   std::move(ids), options_.bus);

  // Every buffer at its size now: read(), write(), hold() and the cycle only copy.
  for (Snapshot* s : {&seen_, &published_}) {
    s->counts.assign(n, 0);
    s->status.assign(n, 0);
  }
  cycle_goals_.assign(n, 0);
  cycle_counts_.assign(n, 0);
  cycle_status_.assign(n, 0);
  rearm_.assign(n, false);
  offered_.assign(n, 0);
  goals_.assign(n, 0);
  health_.fresh = false;
  health_.age = std::numeric_limits<double>::infinity();
}

DynamixelServos::~DynamixelServos() { stop(); }

void DynamixelServos::start() {
  if (thread_.joinable()) return;
  const std::vector<std::uint8_t>& ids = bus_->ids();
  // Goals = present positions before the torque comes on: a servo must not jump to whatever
  // goal its RAM held.
  if (!bus_->readPresentPositions(cycle_counts_).ok())
    for (std::size_t k = 0; k < ids.size(); ++k)
      if (!bus_->health(ids[k]).answered)
        throw std::runtime_error(name() + ": " + servoName(joints(), options_.servos[k], k) +
                                 " does not answer (its id, the baud rate, the wiring?)");
  cycle_goals_ = cycle_counts_;
  bus_->writeGoalPositions(cycle_goals_);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::optional<std::uint8_t> bits = bus_->hardwareErrorStatus(ids[k]);
    if (!bits)
      throw std::runtime_error(name() + ": " + servoName(joints(), options_.servos[k], k) +
                               " does not answer a read of Hardware Error Status");
    cycle_status_[k] = *bits;
    // A servo in a hardware-error shutdown refuses the torque: status shows it, reboot() clears it.
    if (*bits == 0 && !bus_->setTorque(ids[k], true))
      throw std::runtime_error(name() + ": " + servoName(joints(), options_.servos[k], k) +
                               " refuses the torque (status error " +
                               std::to_string(bus_->health(ids[k]).error) + ")");
  }
  {
    const std::lock_guard lock(goals_mutex_);
    goals_ = cycle_goals_;
  }
  offered_ = cycle_goals_;
  offer_pending_ = false;
  holding_ = false;
  publish(false);
  {
    const std::lock_guard lock(wake_mutex_);
    quit_ = false;
  }
  thread_ = std::thread([this] { run(); });
}

void DynamixelServos::stop() noexcept {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(wake_mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
  // The torque stays on (see the header): nothing is sent.
}

void DynamixelServos::reboot() {
  {
    const std::lock_guard lock(wake_mutex_);
    reboot_ = true;
  }
  wake_.notify_all();
}

void DynamixelServos::run() {
  auto next = std::chrono::steady_clock::now();
  try {
    for (;;) {
      bool reboot = false;
      {
        std::unique_lock lock(wake_mutex_);
        wake_.wait_until(lock, next, [this] { return quit_ || reboot_; });
        if (quit_) return;
        reboot = std::exchange(reboot_, false);
      }
      if (reboot) {
        const std::vector<std::uint8_t>& ids = bus_->ids();
        for (std::size_t k = 0; k < ids.size(); ++k)
          if (cycle_status_[k] != 0 && bus_->reboot(ids[k])) rearm_[k] = true;
      }
      next += period_;
      cycleOnce();
      // A cycle slower than the period: the next one at once, without a burst to catch up.
      next = std::max(next, std::chrono::steady_clock::now());
    }
  } catch (const std::exception& e) {
    // A port that fails (an adapter unplugged): the thread stops, age grows, the watchdog
    // calls the device silent; faultText() says why.
    failure_ = e.what();
    const std::lock_guard lock(snapshot_mutex_);
    published_.failed = true;
  }
}

void DynamixelServos::cycleOnce() {
  {
    const std::lock_guard lock(goals_mutex_);
    std::copy(goals_.begin(), goals_.end(), cycle_goals_.begin());
  }
  const dynamixel::BusReadResult r = bus_->cycle(cycle_goals_, cycle_counts_);
  updateStatus();
  rearm();
  publish(r.ok());
}

void DynamixelServos::updateStatus() {
  const std::vector<std::uint8_t>& ids = bus_->ids();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const dynamixel::ServoHealth& h = bus_->health(ids[k]);
    if (!h.answered) continue;  // nothing new of this servo
    if (!h.hardware_alert) {
      cycle_status_[k] = 0;
      continue;
    }
    // The alert bit says only that there is an error: register 70 says which, read once per
    // fault (a bare alert bit until that read succeeds).
    if (cycle_status_[k] == 0 || cycle_status_[k] == dynamixel::kAlertBit) {
      const std::optional<std::uint8_t> bits = bus_->hardwareErrorStatus(ids[k]);
      cycle_status_[k] = bits && *bits != 0 ? *bits : dynamixel::kAlertBit;
    }
  }
}

void DynamixelServos::rearm() {
  const std::vector<std::uint8_t>& ids = bus_->ids();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    // After a reboot: goal = where the servo is now (it went limp at the fault and may have
    // moved), then the torque. A servo still booting does not answer: next cycle.
    if (!rearm_[k] || !bus_->health(ids[k]).answered || bus_->health(ids[k]).hardware_alert) continue;
    const std::int32_t here = cycle_counts_[k];
    const std::array<std::uint8_t, 4> goal{
        static_cast<std::uint8_t>(here), static_cast<std::uint8_t>(here >> 8),
        static_cast<std::uint8_t>(here >> 16), static_cast<std::uint8_t>(here >> 24)};
    if (!bus_->write(ids[k], dynamixel::kGoalPositionAddress, goal)) continue;
    {
      const std::lock_guard lock(goals_mutex_);
      goals_[k] = here;
    }
    cycle_goals_[k] = here;
    if (bus_->setTorque(ids[k], true)) rearm_[k] = false;
  }
}

std::uint64_t DynamixelServos::busErrors() const {
  const dynamixel::DynamixelBusCounters& c = bus_->counters();
  return c.crc_errors + c.timeouts;
}

void DynamixelServos::publish(bool complete) {
  const std::uint64_t errors = busErrors();
  const auto now = std::chrono::steady_clock::now();
  const std::lock_guard lock(snapshot_mutex_);
  std::copy(cycle_counts_.begin(), cycle_counts_.end(), published_.counts.begin());
  std::copy(cycle_status_.begin(), cycle_status_.end(), published_.status.begin());
  published_.errors = errors;
  if (complete) {
    ++published_.sequence;
    published_.complete = now;
  }
}

void DynamixelServos::read(std::span<double> positions) {
  const std::size_t n = joints().size();
  if (positions.size() != n)
    throw std::invalid_argument(name() + ": read of " + std::to_string(positions.size()) + " positions for " +
                                std::to_string(n) + " joints");
  const std::uint64_t before = seen_.sequence;
  if (snapshot_mutex_.try_lock()) {
    std::copy(published_.counts.begin(), published_.counts.end(), seen_.counts.begin());
    std::copy(published_.status.begin(), published_.status.end(), seen_.status.begin());
    seen_.sequence = published_.sequence;
    seen_.errors = published_.errors;
    seen_.complete = published_.complete;
    seen_.failed = published_.failed;
    snapshot_mutex_.unlock();
  }
  for (std::size_t k = 0; k < n; ++k) positions[k] = radiansFromCounts(seen_.counts[k], options_.servos[k]);
  health_.fresh = seen_.sequence != before;
  health_.sequence = seen_.sequence;
  health_.errors = seen_.errors;
  // steady_clock is the vDSO's clock_gettime: no system call.
  health_.age =
      seen_.sequence == 0
          ? std::numeric_limits<double>::infinity()
          : std::chrono::duration<double>(std::chrono::steady_clock::now() - seen_.complete).count();
  const int faulty = faultyJoint();
  health_.status = faulty < 0 ? 0U : seen_.status[static_cast<std::size_t>(faulty)];
  offerGoals();  // a write() that found the bus side busy
}

void DynamixelServos::write(std::span<const double> goals) {
  const std::size_t n = joints().size();
  if (goals.size() != n)
    throw std::invalid_argument(name() + ": write of " + std::to_string(goals.size()) + " goals for " +
                                std::to_string(n) + " joints");
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(goals[k])) offered_[k] = countsFromRadians(goals[k], options_.servos[k]);
  holding_ = false;
  offer_pending_ = true;
  offerGoals();
}

void DynamixelServos::hold() {
  if (holding_) {
    offerGoals();
    return;
  }
  std::copy(seen_.counts.begin(), seen_.counts.end(), offered_.begin());
  holding_ = true;
  offer_pending_ = true;
  offerGoals();
}

void DynamixelServos::offerGoals() {
  // The bus thread holds this lock only to copy the goals: a miss is retried next tick.
  if (!offer_pending_ || !goals_mutex_.try_lock()) return;
  std::copy(offered_.begin(), offered_.end(), goals_.begin());
  goals_mutex_.unlock();
  offer_pending_ = false;
}

int DynamixelServos::faultyJoint() const {
  for (std::size_t k = 0; k < seen_.status.size(); ++k)
    if (seen_.status[k] != 0) return static_cast<int>(k);
  return -1;
}

std::string DynamixelServos::faultText() const {
  if (seen_.failed) return "bus stopped: " + failure_;
  const int faulty = faultyJoint();
  if (faulty < 0) return "";
  const auto k = static_cast<std::size_t>(faulty);
  return servoName(joints(), options_.servos[k], k) + ": " + hardwareErrorText(seen_.status[k]);
}

}  // namespace freefloat::station
