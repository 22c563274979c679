// DynamixelServos (the station's position-servo device) against DynamixelEmulator: goals in,
// positions out in rad, health at the bus thread's rate, each fault in the field the watchdog
// judges, hold, a radio link, and a loop side that never waits for the bus. Waits have generous
// deadlines; only lower bounds of time are asserted, or counts.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>

#include "freefloat/station/dynamixel_servos.hpp"

namespace freefloat::station {
namespace {

using dynamixel::DynamixelEmulator;
using dynamixel::EmulatedServo;
using dynamixel::RadioLink;
using Clock = std::chrono::steady_clock;

constexpr double kCount = 2.0 * std::numbers::pi / 4096.0;  // one MX-28 count, rad

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Three servos as the SR's arm might have them: one reversed, one with its own zero.
DynamixelServosOptions armOptions(double rate_hz = 100.0) {
  DynamixelServosOptions o;
  o.servos = {{1, 4096.0, 2048, 1}, {2, 4096.0, 2048, -1}, {3, 4096.0, 1000, 1}};
  o.bus.baud = 1000000;
  o.bus.retries = 2;
  o.bus.timeout_margin_s = 0.25;  // scheduling on a loaded 2-core machine, not the wire
  o.rate_hz = rate_hz;
  return o;
}

struct ServoArm {
  explicit ServoArm(DynamixelServosOptions options = armOptions(), double time_constant_s = 0.01,
                    RadioLink link = {})
      : servos("arm", {"shoulder", "elbow", "wrist"}, std::move(options),
               std::make_unique<DynamixelEmulator>(
                   std::vector<EmulatedServo>{
                       {1, 2048, time_constant_s}, {2, 2048, time_constant_s}, {3, 1000, time_constant_s}},
                   link)),
        emulator(*servos.emulator()) {}

  // Reads like the loop (every ms) until `done` or 20 s.
  bool readUntil(const std::function<bool()>& done) {
    const auto start = Clock::now();
    while (secondsSince(start) < 20.0) {
      servos.read(positions);
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }
  bool cycles(std::uint64_t n) {
    servos.read(positions);
    const std::uint64_t target = servos.health().sequence + n;
    return readUntil([&] { return servos.health().sequence >= target; });
  }

  DynamixelServos servos;
  DynamixelEmulator& emulator;
  std::array<double, 3> positions{};
};

TEST(DynamixelServoCounts, CountsAndRadiansBothWays) {
  const ServoJoint mx28{1, 4096.0, 2048, 1};
  EXPECT_EQ(radiansFromCounts(2048, mx28), 0.0);
  EXPECT_DOUBLE_EQ(radiansFromCounts(3072, mx28), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(radiansFromCounts(0, mx28), -std::numbers::pi);
  EXPECT_EQ(countsFromRadians(std::numbers::pi / 2, mx28), 3072);
  const ServoJoint reversed{2, 4096.0, 1000, -1};
  EXPECT_DOUBLE_EQ(radiansFromCounts(2024, reversed), -std::numbers::pi / 2);
  EXPECT_EQ(countsFromRadians(-std::numbers::pi / 2, reversed), 2024);
  for (const ServoJoint& j : {mx28, reversed, ServoJoint{3, 1003.0, -7, -1}})
    for (std::int32_t c = -5000; c <= 5000; c += 7)
      EXPECT_EQ(countsFromRadians(radiansFromCounts(c, j), j), c);
  // The nearest count, and saturation instead of an overflowing cast.
  EXPECT_EQ(countsFromRadians(0.6 * kCount, mx28), 2049);
  EXPECT_EQ(countsFromRadians(0.4 * kCount, mx28), 2048);
  EXPECT_EQ(countsFromRadians(1e12, mx28), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(countsFromRadians(-1e12, mx28), std::numeric_limits<std::int32_t>::min());
}

TEST(DynamixelServoCounts, HardwareErrorBitsInWords) {
  EXPECT_EQ(hardwareErrorText(0), "");
  EXPECT_EQ(hardwareErrorText(dynamixel::kOverloadError), "overload");
  EXPECT_EQ(hardwareErrorText(dynamixel::kOverheatingError | dynamixel::kOverloadError),
            "overheating, overload");
  EXPECT_EQ(hardwareErrorText(dynamixel::kAlertBit), "hardware alert");
}

TEST(DynamixelServos, ABadConfigurationIsRefusedByName) {
  DynamixelServosOptions o = armOptions();
  o.servos.pop_back();
  EXPECT_THROW(DynamixelServos("arm", {"a", "b", "c"}, o,
                               std::make_unique<DynamixelEmulator>(std::vector<EmulatedServo>{{1}, {2}})),
               std::invalid_argument);
  o = armOptions();
  o.servos[1].sign = 0;
  try {
    DynamixelServos s("arm", {"a", "b", "c"}, o,
                      std::make_unique<DynamixelEmulator>(std::vector<EmulatedServo>{{1}, {2}, {3}}));
    FAIL() << "a sign of 0 was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint b (id 2)"), std::string::npos) << e.what();
  }
}

TEST(DynamixelServos, StartHoldsWhereTheServosAreWithTheTorqueOn) {
  ServoArm arm;
  arm.servos.read(arm.positions);
  EXPECT_FALSE(arm.servos.health().fresh);
  EXPECT_TRUE(std::isinf(arm.servos.health().age));
  arm.servos.start();
  ASSERT_TRUE(arm.cycles(3));
  for (std::uint8_t id = 1; id <= 3; ++id) EXPECT_TRUE(arm.emulator.torqueEnabled(id)) << int{id};
  EXPECT_EQ(arm.emulator.goalPosition(1), 2048);
  EXPECT_EQ(arm.emulator.goalPosition(3), 1000);
  EXPECT_EQ(arm.positions, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_EQ(arm.servos.health().status, 0u);
  EXPECT_EQ(arm.servos.health().errors, 0u);
  arm.servos.stop();
  // Torque stays on after stop: an arm must not fall when the station finalizes.
  EXPECT_TRUE(arm.emulator.torqueEnabled(2));
}

TEST(DynamixelServos, GoalsReachTheServosAndPositionsComeBackInRadians) {
  ServoArm arm;
  arm.servos.start();
  const std::array<double, 3> goals{0.5, -0.3, 1.0};
  arm.servos.write(goals);
  const bool reached = arm.readUntil([&] {
    for (std::size_t k = 0; k < 3; ++k)
      if (std::abs(arm.positions[k] - goals[k]) > kCount) return false;
    return true;
  });
  EXPECT_TRUE(reached) << arm.positions[0] << " " << arm.positions[1] << " " << arm.positions[2];
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(arm.emulator.goalPosition(static_cast<std::uint8_t>(k + 1)),
              countsFromRadians(goals[k], arm.servos.servos()[k]));
  EXPECT_EQ(arm.emulator.goalPosition(2), 2048 + 196);  // reversed: −0.3 rad is +196 counts
  EXPECT_EQ(arm.servos.health().errors, 0u);
}

TEST(DynamixelServos, FreshAndSequenceFollowTheBusThreadsRate) {
  const double rate_hz = 50.0;
  ServoArm arm(armOptions(rate_hz));
  arm.servos.start();
  arm.servos.read(arm.positions);
  const std::uint64_t first = arm.servos.health().sequence;
  const auto start = Clock::now();
  int fresh = 0, reads = 0;
  std::uint64_t last = first;
  const bool done = arm.readUntil([&] {
    ++reads;
    const DeviceHealth& h = arm.servos.health();
    // Fresh exactly when the sequence moved.
    EXPECT_EQ(h.fresh, h.sequence != last);
    if (h.fresh) ++fresh;
    last = h.sequence;
    return h.sequence >= first + 25;
  });
  const double elapsed = secondsSince(start);
  ASSERT_TRUE(done);
  EXPECT_GE(elapsed, 24.0 / rate_hz);  // never faster than rate_hz
  EXPECT_GT(reads, fresh);             // a 1 kHz loop reads most ticks without a new cycle
  EXPECT_GE(fresh, 1);
  EXPECT_LT(arm.servos.health().age, 1.0);
}

TEST(DynamixelServos, AgeGrowsWhileTheBusIsSilentAndRecovers) {
  ServoArm arm;
  arm.servos.start();
  ASSERT_TRUE(arm.cycles(3));
  arm.emulator.muteReplies(1'000'000);
  // A cycle silent after its retries (3 × 0.25 s here) is one timeout.
  ASSERT_TRUE(
      arm.readUntil([&] { return arm.servos.health().age > 0.5 && arm.servos.health().errors >= 1; }));
  const std::uint64_t silent = arm.servos.health().sequence;
  EXPECT_FALSE(arm.servos.health().fresh);
  arm.emulator.muteReplies(0);
  ASSERT_TRUE(arm.readUntil([&] { return arm.servos.health().sequence > silent; }));
  EXPECT_LT(arm.servos.health().age, 0.5);
}

TEST(DynamixelServos, ACrcStormShowsAsGrowingErrors) {
  ServoArm arm;
  arm.servos.start();
  ASSERT_TRUE(arm.cycles(2));
  const std::uint64_t before = arm.servos.health().errors;
  arm.emulator.corruptReplies(30);
  // Each corrupt reply is a CRC error; a cycle whose every attempt was corrupt adds a timeout.
  EXPECT_TRUE(arm.readUntil([&] {
    return arm.emulator.counters().corrupted == 30 && arm.servos.health().errors >= before + 30;
  })) << arm.servos.health().errors - before;
  // The storm passes, the cycles go on.
  EXPECT_TRUE(arm.cycles(3));
  EXPECT_EQ(arm.servos.health().status, 0u);
}

TEST(DynamixelServos, AHardwareErrorIsTheStatusUntilTheOperatorReboots) {
  ServoArm arm;
  arm.servos.start();
  ASSERT_TRUE(arm.cycles(2));
  // Two faults: the status is the first servo's in joint order (elbow, id 2).
  arm.emulator.raiseHardwareError(3, dynamixel::kOverheatingError);
  arm.emulator.raiseHardwareError(2, dynamixel::kOverloadError);
  ASSERT_TRUE(arm.readUntil([&] { return arm.servos.health().status == dynamixel::kOverloadError; }))
      << arm.servos.health().status;
  ASSERT_TRUE(arm.readUntil([&] { return arm.servos.servoStatus(2) == dynamixel::kOverheatingError; }));
  EXPECT_EQ(arm.servos.faultyJoint(), 1);
  EXPECT_EQ(arm.servos.faultText(), "joint elbow (id 2): overload");
  EXPECT_FALSE(arm.emulator.torqueEnabled(2));
  // The status stays until a reboot, and the cycles go on meanwhile.
  ASSERT_TRUE(arm.cycles(5));
  EXPECT_EQ(arm.servos.health().status, dynamixel::kOverloadError);

  arm.servos.reboot();
  ASSERT_TRUE(arm.readUntil([&] {
    return arm.servos.health().status == 0 && arm.emulator.torqueEnabled(2) && arm.emulator.torqueEnabled(3);
  })) << arm.servos.faultText();
  EXPECT_EQ(arm.emulator.counters().reboots, 2u);
  EXPECT_EQ(arm.servos.faultyJoint(), -1);
  EXPECT_EQ(arm.servos.faultText(), "");
  EXPECT_TRUE(arm.emulator.torqueEnabled(1));
  // Torque back on where the servo was: no jump.
  EXPECT_EQ(arm.emulator.goalPosition(2), 2048);
}

TEST(DynamixelServos, HoldKeepsTheServosWhereTheyWere) {
  ServoArm arm(armOptions(), 0.5);  // slow servos: still moving when the hold comes
  arm.servos.start();
  arm.servos.write(std::array<double, 3>{1.0, 1.0, 1.0});
  ASSERT_TRUE(arm.readUntil([&] { return arm.positions[0] > 0.2; }));
  arm.servos.hold();
  EXPECT_TRUE(arm.servos.holding());
  std::array<std::int32_t, 3> held{};
  for (std::size_t k = 0; k < 3; ++k) held[k] = countsFromRadians(arm.positions[k], arm.servos.servos()[k]);
  ASSERT_TRUE(arm.readUntil([&] { return arm.emulator.goalPosition(1) == held[0]; }));
  // Held: later holds keep the first hold's goals though the servos move on a little.
  ASSERT_TRUE(arm.cycles(5));
  for (int i = 0; i < 50; ++i) {
    arm.servos.read(arm.positions);
    arm.servos.hold();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  for (std::uint8_t id = 1; id <= 3; ++id) EXPECT_EQ(arm.emulator.goalPosition(id), held[id - 1u]) << int{id};
  EXPECT_LT(arm.positions[0], 0.9);
  // A write leaves the hold.
  arm.servos.write(std::array<double, 3>{0.0, 0.0, 0.0});
  EXPECT_FALSE(arm.servos.holding());
  EXPECT_TRUE(arm.readUntil([&] { return arm.emulator.goalPosition(1) == 2048; }));
}

TEST(DynamixelServos, CyclesCompleteOverARadioLink) {
  // An XBee at 115200 baud: 11520 bytes/s, 5 ms one way.
  RadioLink link;
  link.latency_s = 0.005;
  link.bytes_per_s = 11520.0;
  const double rate_hz = 20.0;
  DynamixelServosOptions o = armOptions(rate_hz);
  o.bus.link_latency_s = link.latency_s;
  o.bus.link_bytes_per_s = link.bytes_per_s;
  ServoArm arm(o, 0.01, link);
  arm.servos.start();
  ASSERT_TRUE(arm.cycles(2));
  const double bound = 2.0 / rate_hz + link.latency_s;
  int reads = 0, within = 0;
  const std::uint64_t first = arm.servos.health().sequence;
  ASSERT_TRUE(arm.readUntil([&] {
    ++reads;
    if (arm.servos.health().age < bound) ++within;
    return arm.servos.health().sequence >= first + 20;
  }));
  EXPECT_EQ(arm.servos.health().errors, 0u);
  // Most ticks: a loaded machine may delay a cycle now and then, which is not the link's.
  EXPECT_GE(within, reads * 9 / 10) << within << " of " << reads << " reads younger than " << bound << " s";
}

TEST(DynamixelServos, ReadNeverWaitsForTheBus) {
  DynamixelServosOptions o = armOptions();
  o.bus.timeout_margin_s = 0.5;
  ServoArm arm(o);
  arm.servos.start();
  ASSERT_TRUE(arm.cycles(2));
  arm.emulator.muteReplies(1'000'000);
  // Wait until the bus thread has just sent an attempt: it now waits 0.5 s for replies that
  // will not come, then asks again. A read that waited for the bus would let that retry out.
  ASSERT_TRUE(arm.readUntil([&] { return arm.emulator.counters().muted >= 3; }));
  const std::uint64_t instructions = arm.emulator.counters().instructions;
  const std::uint64_t sequence = arm.servos.health().sequence;
  for (int i = 0; i < 1000; ++i) {
    arm.servos.read(arm.positions);
    arm.servos.write(std::array<double, 3>{0.1, 0.1, 0.1});
  }
  EXPECT_EQ(arm.emulator.counters().instructions, instructions);
  EXPECT_EQ(arm.servos.health().sequence, sequence);
  arm.emulator.muteReplies(0);  // so that the destructor's stop finds the next attempt answered
}

}  // namespace
}  // namespace freefloat::station
