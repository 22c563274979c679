// NetFtDriver against NetFtEmulator on 127.0.0.1: readings, averages, and each injected fault
// counted exactly once. Timing is only ever waited for (generous deadlines), never asserted
// tight: the machine may be loaded.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "freefloat/station/netft_emulator.hpp"
#include "freefloat/station/netft_rdt.hpp"

namespace freefloat {
namespace {

// Unequal scales, so that a force read as a torque (or the reverse) would show.
constexpr NetFtScale kRigScale{10000.0, 100000.0};

// A slow ramp: reconstructing t from ft_sequence (±1/14000 s) moves it far under a count.
Vector6 rampWrench(double t) {
  Vector6 w;
  w << 1.0 + 0.2 * t, -2.0 + 0.1 * t, 10.0 - 0.3 * t, 0.05 + 0.02 * t, -0.03, 0.01 - 0.01 * t;
  return w;
}

Vector6 countTolerance(const NetFtScale& s, double counts) {
  Vector6 tol;
  tol << Vector6::Constant(0.0);
  tol.head<3>().setConstant(counts / s.counts_per_force);
  tol.tail<3>().setConstant(counts / s.counts_per_torque);
  return tol;
}

bool withinCounts(const Vector6& a, const Vector6& b, const NetFtScale& s, double counts) {
  return ((a - b).cwiseAbs().array() <= countTolerance(s, counts).array()).all();
}

struct NetFtRig {
  explicit NetFtRig(WrenchSource source, NetFtEmulatorOptions emulator_options = {.scale = kRigScale},
                    RdtCommand stream = RdtCommand::kStartRealtime)
      : emulator(std::move(source), emulator_options),
        driver(NetFtDriverOptions{"127.0.0.1", emulator.port(), emulator_options.scale, stream}) {}

  // Polls every 2 ms (a control tick, roughly) until `done` holds or 5 s pass.
  template <class Done>
  bool pollUntil(Done done, double timeout_s = 5.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (done(driver.poll())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }

  // Streams until the emulator has made `records` in all, then `clean` more with faults off
  // (so a fault at the end is still seen), stops, and drains what is in flight.
  void streamThenStop(std::uint64_t records, std::uint64_t clean = 20) {
    ASSERT_TRUE(pollUntil([&](const NetFtPoll&) { return emulator.counters().records >= records; }));
    emulator.clearFaults();
    const std::uint64_t end = emulator.counters().records + clean;
    ASSERT_TRUE(pollUntil([&](const NetFtPoll&) { return emulator.counters().records >= end; }));
    driver.stop();
    ASSERT_TRUE(pollUntil([&](const NetFtPoll&) { return !emulator.streaming(); }));
    // What was sent before the stop is in the socket within this (loopback) time.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    driver.poll();
  }

  NetFtEmulator emulator;
  NetFtDriver driver;
};

TEST(NetFtDriver, ReadingsAreTheSourcesWrenchWithinOneCount) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  int polls_with_several = 0;
  int checked = 0;
  ASSERT_TRUE(rig.pollUntil([&](const NetFtPoll& p) {
    if (p.samples == 0) return false;
    const double t = p.ft_sequence / kNetFtInternalRateHz;
    EXPECT_TRUE(withinCounts(p.newest, rampWrench(t), kRigScale, 1.0)) << p.newest.transpose();
    // Samples are 1/rate apart: the mean of a ramp is the ramp at the mean sample time.
    if (rig.driver.counters().gaps == 0) {
      const double t_mean = t - (p.samples - 1) / (2.0 * 1000.0);
      EXPECT_TRUE(withinCounts(p.average, rampWrench(t_mean), kRigScale, 1.0))
          << p.samples << " samples: " << p.average.transpose();
    }
    if (p.samples >= 2) ++polls_with_several;
    return ++checked >= 60 && polls_with_several >= 3;
  }));
  EXPECT_EQ(rig.driver.counters().gaps, 0u);
  EXPECT_EQ(rig.driver.counters().reordered, 0u);
  EXPECT_EQ(rig.driver.counters().malformed, 0u);
  EXPECT_LT(rig.driver.poll().since_last, 1.0);
}

TEST(NetFtDriver, AFaultFreeStreamArrivesWhole) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  rig.streamThenStop(150);
  const auto sent = rig.emulator.counters();
  EXPECT_EQ(rig.driver.counters().records, sent.records);
  EXPECT_EQ(rig.driver.counters().gaps + rig.driver.counters().reordered + rig.driver.counters().duplicates,
            0u);
}

TEST(NetFtDriver, BufferedDatagramsCarrySeveralRecords) {
  NetFtRig rig(rampWrench, {.scale = kRigScale, .records_per_datagram = 5}, RdtCommand::kStartBuffered);
  rig.driver.start();
  rig.streamThenStop(150);
  const auto& c = rig.driver.counters();
  EXPECT_EQ(c.records, rig.emulator.counters().records);
  EXPECT_EQ(c.gaps, 0u);
  EXPECT_EQ(c.malformed, 0u);
  EXPECT_LE(c.datagrams, c.records / 5 + 2);  // the last datagram of a stop may be short
}

TEST(NetFtDriver, EveryDroppedRecordIsOneGap) {
  NetFtRig rig(rampWrench);
  rig.emulator.dropEvery(7);
  rig.driver.start();
  rig.streamThenStop(200);
  const auto sent = rig.emulator.counters();
  EXPECT_GT(sent.dropped, 20u);
  EXPECT_EQ(rig.driver.counters().gaps, sent.dropped);
  EXPECT_EQ(rig.driver.counters().records, sent.records - sent.dropped);
  EXPECT_EQ(rig.driver.counters().reordered, 0u);
}

TEST(NetFtDriver, RandomDropsAreCountedExactly) {
  NetFtRig rig(rampWrench);
  rig.emulator.dropFraction(0.1, 42);
  rig.driver.start();
  rig.streamThenStop(200);
  const auto sent = rig.emulator.counters();
  EXPECT_GT(sent.dropped, 0u);
  EXPECT_EQ(rig.driver.counters().gaps, sent.dropped);
}

TEST(NetFtDriver, ASwappedPairIsOneReorderAndOneGap) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  ASSERT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0; }));
  rig.emulator.reorderPairs(5);
  rig.streamThenStop(rig.emulator.counters().records + 100);
  const auto sent = rig.emulator.counters();
  EXPECT_EQ(sent.reordered, 5u);
  // The late record of each pair is dropped: it is missing from the accepted stream.
  EXPECT_EQ(rig.driver.counters().reordered, 5u);
  EXPECT_EQ(rig.driver.counters().gaps, 5u);
  EXPECT_EQ(rig.driver.counters().duplicates, 0u);
}

TEST(NetFtDriver, ARecordDelayedBySeveralPacketsIsDroppedAsLate) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  ASSERT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0; }));
  rig.emulator.delay(4);
  rig.streamThenStop(rig.emulator.counters().records + 100);
  EXPECT_EQ(rig.emulator.counters().reordered, 1u);
  EXPECT_EQ(rig.driver.counters().reordered, 1u);
  EXPECT_EQ(rig.driver.counters().gaps, 1u);
}

TEST(NetFtDriver, DuplicatesAreDroppedAndCounted) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  rig.emulator.duplicate(8);
  rig.streamThenStop(150);
  EXPECT_EQ(rig.emulator.counters().duplicated, 8u);
  EXPECT_EQ(rig.driver.counters().duplicates, 8u);
  EXPECT_EQ(rig.driver.counters().gaps, 0u);
  EXPECT_EQ(rig.driver.counters().records, rig.emulator.counters().records);
}

TEST(NetFtDriver, MalformedDatagramsAreCountedAndSkipped) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  ASSERT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0; }));
  rig.emulator.sendMalformed(3, 20);
  rig.emulator.sendMalformed(2, 37);
  rig.streamThenStop(rig.emulator.counters().records + 100);
  EXPECT_EQ(rig.emulator.counters().malformed, 5u);
  EXPECT_EQ(rig.driver.counters().malformed, 5u);
  EXPECT_EQ(rig.driver.counters().gaps, 0u);
  EXPECT_EQ(rig.driver.counters().records, rig.emulator.counters().records);
}

TEST(NetFtDriver, ANonZeroStatusWordIsFlagged) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  ASSERT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0 && !p.status_fault; }));
  rig.emulator.setStatus(0x80000004u);  // error + broken gage
  ASSERT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.status_fault; }));
  EXPECT_EQ(rig.driver.poll().status, 0x80000004u);
  EXPECT_GT(rig.driver.counters().status_faults, 0u);
  rig.emulator.setStatus(0);
  EXPECT_TRUE(
      rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0 && !p.status_fault && p.status == 0; }));
}

TEST(NetFtDriver, AStallShowsInTheTimeSinceTheLastDatagram) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  ASSERT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0; }));
  rig.emulator.stall(0.6);
  EXPECT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.since_last > 0.3; }));
  // The box resumes by itself; its sequence has no hole.
  EXPECT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0 && p.since_last < 0.3; }));
  EXPECT_EQ(rig.driver.counters().gaps, 0u);
}

TEST(NetFtDriver, BeforeAnyDatagramTheTimeSinceIsInfinite) {
  NetFtRig rig(rampWrench);
  EXPECT_TRUE(std::isinf(rig.driver.poll().since_last));
  EXPECT_EQ(rig.driver.poll().samples, 0);
}

TEST(NetFtDriver, BiasTaresTheBoxToItsPresentLoad) {
  NetFtRig rig([](double) { return rampWrench(0.0); });
  rig.driver.start();
  ASSERT_TRUE(rig.pollUntil([](const NetFtPoll& p) { return p.samples > 0; }));
  EXPECT_TRUE(withinCounts(rig.driver.poll().newest, rampWrench(0.0), kRigScale, 1.0));
  rig.driver.bias();
  EXPECT_TRUE(rig.pollUntil([](const NetFtPoll& p) {
    return p.samples > 0 && withinCounts(p.newest, Vector6::Zero(), kRigScale, 1.0);
  }));
  EXPECT_EQ(rig.emulator.counters().biases, 1u);
}

TEST(NetFtDriver, ARestartWithoutAStopIsANewStreamNotAReorder) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  ASSERT_TRUE(rig.pollUntil([&](const NetFtPoll&) { return rig.driver.counters().records >= 50; }));
  // Old-stream records may still be in flight: they are newer than the last accepted, and
  // the new stream's record 1 then restarts the check instead of being dropped as late.
  rig.driver.start();
  rig.streamThenStop(rig.emulator.counters().records + 50);
  EXPECT_EQ(rig.driver.counters().reordered, 0u);
  EXPECT_EQ(rig.driver.counters().gaps, 0u);
  EXPECT_LE(rig.driver.counters().restarts, 1u);
  EXPECT_EQ(rig.emulator.counters().requests, 3u);  // start, start, stop
}

TEST(NetFtDriver, StopEndsTheStreamAndACountedRequestEndsByItself) {
  NetFtRig rig(rampWrench);
  rig.driver.start();
  rig.streamThenStop(50);
  int late = 0;
  rig.pollUntil([&](const NetFtPoll& p) { return (late += p.samples) < 0; }, 0.1);
  EXPECT_EQ(late, 0);
  // A new request restarts rdt_sequence at 1: no reorder for the driver.
  const std::uint64_t before = rig.driver.counters().records;
  rig.driver.start(25);
  ASSERT_TRUE(rig.pollUntil([&](const NetFtPoll&) { return rig.driver.counters().records - before >= 25; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  rig.driver.poll();
  EXPECT_EQ(rig.driver.counters().records - before, 25u);
  EXPECT_FALSE(rig.emulator.streaming());
  EXPECT_EQ(rig.driver.counters().reordered, 0u);
}

}  // namespace
}  // namespace freefloat
