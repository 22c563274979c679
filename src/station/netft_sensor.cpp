#include "freefloat/station/netft_sensor.hpp"

#include <limits>

namespace freefloat::station {

NetFtSensor::NetFtSensor(std::string name, NetFtDriverOptions options, bool newest,
                         std::unique_ptr<NetFtEmulator> emulator)
    : ForceTorqueSensor(std::move(name)), emulator_(std::move(emulator)), newest_(newest) {
  if (emulator_) {
    options.address = "127.0.0.1";
    options.port = emulator_->port();
  }
  driver_ = std::make_unique<NetFtDriver>(options);
  health_.age = std::numeric_limits<double>::infinity();
  health_.fresh = false;
}

void NetFtSensor::start() { driver_->start(); }

void NetFtSensor::stop() noexcept {
  try {
    driver_->stop();
    // A stop request that cannot be sent leaves the box streaming to a closed port: harmless.
    // NOLINTNEXTLINE(bugprone-empty-catch)
  } catch (...) {
  }
}

void NetFtSensor::read(Vector6& wrench) {
  const NetFtPoll& p = driver_->poll();
  const NetFtCounters& c = driver_->counters();
  wrench = newest_ ? p.newest : p.average;
  // Fresh when the box delivered something, a repeat included: a box that repeats its last
  // record is then stale (the sequence stands still), not silent.
  health_.fresh = p.samples > 0 || c.duplicates > duplicates_;
  duplicates_ = c.duplicates;
  health_.age = p.since_last;
  health_.sequence = p.rdt_sequence;
  health_.errors = c.gaps + c.reordered + c.malformed;
  health_.status = p.status != 0 ? p.status : (p.status_fault ? 1U : 0U);
}

}  // namespace freefloat::station
