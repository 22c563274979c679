// DynamixelBus against DynamixelEmulator on a pseudo terminal: cycles that drive the servos to
// their goals, and each fault (corrupt CRC, silence, hardware error, garbage, a radio link)
// seen by the driver as what it is. Timeouts are generous; only lower bounds of time are
// asserted (a loaded machine is slower, never faster).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdlib>

#include "freefloat/station/dynamixel_bus.hpp"
#include "freefloat/station/dynamixel_emulator.hpp"

namespace freefloat::dynamixel {
namespace {

const std::vector<EmulatedServo> kThreeServos{{1, 2048, 0.05}, {2, 2048, 0.05}, {3, 2048, 0.05}};

DynamixelBusOptions rigBusOptions() {
  DynamixelBusOptions o;
  o.baud = 1000000;
  o.retries = 2;
  o.timeout_margin_s = 0.25;  // scheduling on a loaded 2-core machine, not the wire
  return o;
}

struct ServoRig {
  explicit ServoRig(RadioLink link = {}, DynamixelBusOptions options = rigBusOptions())
      : emulator(kThreeServos, link), bus(emulator.devicePath(), {1, 2, 3}, options) {}

  void torqueOn() {
    for (const std::uint8_t id : bus.ids()) ASSERT_TRUE(bus.setTorque(id, true)) << "servo " << int{id};
  }

  DynamixelEmulator emulator;
  DynamixelBus bus;
  std::array<std::int32_t, 3> positions{};
};

double elapsedSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(DynamixelBus, PingAnswersWithTheModelNumberAndSilenceIsATimeout) {
  ServoRig rig;
  EXPECT_EQ(rig.bus.ping(2), std::optional<std::uint16_t>(kMx28ModelNumber));
  EXPECT_FALSE(rig.bus.ping(9).has_value());  // no such servo
  EXPECT_EQ(rig.bus.health(9).timeouts, 1u);
  EXPECT_EQ(rig.bus.counters().timeouts, 1u);
  EXPECT_EQ(rig.bus.counters().retries, 2u);
}

TEST(DynamixelBus, SyncWriteThenSyncReadApproachesTheGoals) {
  ServoRig rig;
  rig.torqueOn();
  const std::array<std::int32_t, 3> goals{1000, 3000, 2548};
  int first_error = -1, last_error = -1;
  const auto start = std::chrono::steady_clock::now();
  while (elapsedSince(start) < 5.0) {
    const BusReadResult r = rig.bus.cycle(goals, rig.positions);
    ASSERT_TRUE(r.ok());
    last_error = 0;
    for (std::size_t k = 0; k < 3; ++k)
      last_error = std::max(last_error, std::abs(goals[k] - rig.positions[k]));
    if (first_error < 0) first_error = last_error;
    if (last_error <= 2) break;
  }
  EXPECT_GT(first_error, 100);
  EXPECT_LE(last_error, 2);
  EXPECT_EQ(rig.emulator.goalPosition(1), 1000);
  EXPECT_EQ(rig.emulator.goalPosition(3), 2548);
  EXPECT_EQ(rig.bus.counters().timeouts, 0u);
}

TEST(DynamixelBus, WithTheTorqueOffAServoStaysWhereItIs) {
  ServoRig rig;
  const std::array<std::int32_t, 3> goals{0, 0, 0};
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.bus.cycle(goals, rig.positions).ok());
  EXPECT_EQ(rig.positions, (std::array<std::int32_t, 3>{2048, 2048, 2048}));
}

TEST(DynamixelBus, ACorruptReplyIsCountedAndRetried) {
  ServoRig rig;
  rig.emulator.corruptReplies(1);
  const BusReadResult r = rig.bus.readPresentPositions(rig.positions);
  EXPECT_TRUE(r.ok());
  EXPECT_GE(r.attempts, 2);
  EXPECT_EQ(rig.emulator.counters().corrupted, 1u);
  EXPECT_EQ(rig.bus.counters().crc_errors, 1u);
  EXPECT_GE(rig.bus.counters().retries, 1u);
  EXPECT_EQ(rig.positions, (std::array<std::int32_t, 3>{2048, 2048, 2048}));
}

TEST(DynamixelBus, ACrcStormBeyondTheRetriesIsReportedMissing) {
  ServoRig rig;
  rig.emulator.corruptReplies(1000);
  const BusReadResult r = rig.bus.readPresentPositions(rig.positions);
  EXPECT_EQ(r.missing, 3);
  EXPECT_EQ(r.attempts, 3);
  // Three servos on the first attempt, then the three again on each of two retries.
  EXPECT_EQ(rig.bus.counters().crc_errors, 9u);
}

TEST(DynamixelBus, ASilentServoIsATimeoutAfterEveryRetry) {
  ServoRig rig;
  rig.emulator.muteReplies(1000);
  const auto start = std::chrono::steady_clock::now();
  const BusReadResult r = rig.bus.readPresentPositions(rig.positions);
  EXPECT_EQ(r.missing, 3);
  EXPECT_EQ(r.attempts, 3);
  EXPECT_GE(elapsedSince(start), 3 * rig.bus.timeoutFor(0, 0, 0));  // each attempt waited its timeout
  EXPECT_EQ(rig.bus.counters().timeouts, 1u);
  for (const std::uint8_t id : rig.bus.ids()) EXPECT_EQ(rig.bus.health(id).timeouts, 1u);
  rig.emulator.muteReplies(0);
  EXPECT_TRUE(rig.bus.readPresentPositions(rig.positions).ok());
}

TEST(DynamixelBus, AHardwareErrorIsReportedWithItsIdUntilARebootClearsIt) {
  ServoRig rig;
  rig.torqueOn();
  rig.emulator.raiseHardwareError(2, kOverloadError);
  const std::array<std::int32_t, 3> goals{2048, 2048, 2048};
  const BusReadResult r = rig.bus.cycle(goals, rig.positions);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.hardware_alert);
  EXPECT_TRUE(rig.bus.health(2).hardware_alert);
  EXPECT_FALSE(rig.bus.health(1).hardware_alert);
  EXPECT_FALSE(rig.bus.health(3).hardware_alert);
  EXPECT_EQ(rig.bus.hardwareErrorStatus(2), std::optional<std::uint8_t>(kOverloadError));
  EXPECT_FALSE(rig.emulator.torqueEnabled(2));
  EXPECT_GE(rig.bus.counters().alerts, 1u);
  // Torque cannot come back before the reboot.
  rig.bus.setTorque(2, true);
  EXPECT_FALSE(rig.emulator.torqueEnabled(2));
  EXPECT_TRUE(rig.bus.reboot(2));
  EXPECT_EQ(rig.emulator.counters().reboots, 1u);
  EXPECT_FALSE(rig.bus.cycle(goals, rig.positions).hardware_alert);
  EXPECT_FALSE(rig.bus.health(2).hardware_alert);
  EXPECT_EQ(rig.bus.hardwareErrorStatus(2), std::optional<std::uint8_t>(0));
  EXPECT_TRUE(rig.bus.setTorque(2, true));
  EXPECT_TRUE(rig.emulator.torqueEnabled(2));
}

TEST(DynamixelBus, AStatusErrorIsReportedWithItsNumberAndId) {
  ServoRig rig;
  EXPECT_FALSE(rig.bus.read(3, 250, 10).has_value());  // past the end of the control table
  EXPECT_EQ(statusError(rig.bus.health(3).error), StatusError::kDataRange);
  EXPECT_FALSE(rig.bus.health(3).hardware_alert);
  EXPECT_EQ(rig.bus.health(3).status_errors, 1u);
  EXPECT_EQ(rig.bus.health(1).status_errors, 0u);
  EXPECT_EQ(rig.bus.counters().status_errors, 1u);
  EXPECT_EQ(rig.bus.counters().retries, 0u);  // an answer, if a refusal: nothing to retry
}

TEST(DynamixelBus, EachReplyWaitsItsServosReturnDelayTime) {
  ServoRig rig;
  const auto delay = rig.bus.read(1, kReturnDelayTimeAddress, 1);
  ASSERT_TRUE(delay.has_value());
  EXPECT_EQ((*delay)[0], 250);  // 500 us, the MX-28's default
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(rig.bus.readPresentPositions(rig.positions).ok());
  EXPECT_GE(elapsedSince(start), 3 * 500e-6);  // three replies, one after another
}

TEST(DynamixelBus, GarbageBeforeAReplyIsSkippedAndCounted) {
  ServoRig rig;
  rig.emulator.garbageBeforeNextReply(13);
  EXPECT_TRUE(rig.bus.readPresentPositions(rig.positions).ok());
  EXPECT_EQ(rig.bus.counters().garbage_bytes, 13u);
  EXPECT_EQ(rig.bus.counters().retries, 0u);
}

TEST(DynamixelBus, ARadioLinksLatencyAndThroughputBoundTheRoundTrip) {
  RadioLink link;
  link.latency_s = 0.03;
  DynamixelBusOptions options = rigBusOptions();
  options.link_latency_s = link.latency_s;
  ServoRig rig(link, options);
  auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(rig.bus.ping(1).has_value());
  EXPECT_GE(elapsedSince(start), 2 * link.latency_s);  // there and back
  EXPECT_EQ(rig.bus.counters().retries, 0u);           // the timeout allowed for it

  link.bytes_per_s = 2000.0;
  rig.emulator.setLink(link);
  DynamixelBusOptions slow = options;
  slow.link_bytes_per_s = link.bytes_per_s;
  DynamixelBus radio_bus(rig.emulator.devicePath(), {1, 2, 3}, slow);
  const std::array<std::int32_t, 3> goals{2048, 2048, 2048};
  start = std::chrono::steady_clock::now();
  ASSERT_TRUE(radio_bus.cycle(goals, rig.positions).ok());
  // Up: sync write (29 bytes) and sync read (17); down: three replies of 15; twice the latency.
  EXPECT_GE(elapsedSince(start), 2 * link.latency_s + (29 + 17 + 45) / link.bytes_per_s);
  EXPECT_EQ(radio_bus.counters().retries, 0u);
}

TEST(DynamixelBus, RetriesRecoverWhatALossyRadioDrops) {
  RadioLink link;
  link.loss_probability = 0.2;
  link.seed = 5;
  DynamixelBusOptions options = rigBusOptions();
  options.retries = 8;
  options.timeout_margin_s = 0.1;
  ServoRig rig(link, options);
  const std::array<std::int32_t, 3> goals{2048, 2048, 2048};
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(rig.bus.cycle(goals, rig.positions).ok()) << "cycle " << i;
  EXPECT_GT(rig.emulator.counters().lost, 0u);
  EXPECT_GT(rig.bus.counters().retries, 0u);
}

}  // namespace
}  // namespace freefloat::dynamixel
