// A control tick can poll the Net F/T and log its record without allocating: once the driver
// exists, poll() drains, checks and averages records with no call to operator new, and once the
// record log exists, push() copies a record into its ring with none. This executable replaces
// the global allocator to count calls; the counter is global, so the emulator's thread (which
// makes no allocation while it streams records) and the log's writer (which formats into a
// buffer of its own) are counted too.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "freefloat/station/dynamixel_servos.hpp"
#include "freefloat/station/netft_emulator.hpp"
#include "freefloat/station/netft_rdt.hpp"
#include "freefloat/station/record_log.hpp"
#include "freefloat/station/station_file.hpp"

namespace freefloat {
namespace {

Vector6 constantLoad(double) { return Vector6::Constant(0.5); }

TEST(StationNoAllocation, NetFtPollDrainsAndAveragesWithoutOperatorNew) {
  NetFtEmulator box(constantLoad, {.rate_hz = 2000.0});
  NetFtDriver driver({"127.0.0.1", box.port(), NetFtScale{}, RdtCommand::kStartRealtime});
  driver.start();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (driver.poll().samples == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));

  int samples = 0;
  double sink = 0.0;
  const long before = test::allocationCount();
  for (int tick = 0; tick < 200; ++tick) {
    const NetFtPoll& p = driver.poll();
    samples += p.samples;
    sink += p.average.sum() + p.since_last;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  EXPECT_EQ(test::allocationCount() - before, 0);
  EXPECT_GT(samples, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(StationNoAllocation, RecordLogPushAndItsWriterWithoutOperatorNew) {
  PropertyTree tree;
  const PropertyBlock q = tree.addVector("/q", {"x", "y", "psi"}, "m");
  const std::vector<std::string> patterns{"/q/*"};
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "freefloat_station_no_alloc.csv";
  RecordLog log(tree, file, patterns, {.capacity = 1024, .flush_every = 16});

  bool accepted = true;
  const long before = test::allocationCount();
  for (int tick = 0; tick < 500; ++tick) {
    tree.set(q[0], tick * 0.5);
    accepted = log.push(tick * 1e-3) && accepted;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  while (log.written() < 500 && !log.failed()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(test::allocationCount() - before, 0);
  EXPECT_TRUE(accepted);
  EXPECT_EQ(log.close(true).written, 500u);
}

// The loop side of the servo device only: its bus thread and the emulator allocate (packets,
// the radio model's queues), so this counts the calling thread's allocations.
TEST(StationNoAllocation, DynamixelServosReadWriteHoldWithoutOperatorNew) {
  station::DynamixelServosOptions options;
  options.servos = {{1}, {2}};
  options.bus.baud = 1000000;
  options.bus.timeout_margin_s = 0.25;
  station::DynamixelServos servos(
      "arm", {"shoulder", "elbow"}, options,
      std::make_unique<dynamixel::DynamixelEmulator>(std::vector<dynamixel::EmulatedServo>{{1}, {2}}));
  servos.start();
  std::array<double, 2> positions{};
  std::array<double, 2> goals{0.1, -0.1};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (servos.health().sequence < 2 && std::chrono::steady_clock::now() < deadline) {
    servos.read(positions);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  std::uint64_t fresh = 0;
  const long before = test::threadAllocationCount();
  for (int tick = 0; tick < 300; ++tick) {
    servos.read(positions);
    fresh += servos.health().fresh ? 1 : 0;
    if (tick < 200) {
      goals[0] = 0.1 + tick * 1e-3;
      servos.write(goals);
    } else {
      servos.hold();
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  EXPECT_EQ(test::threadAllocationCount() - before, 0);
  EXPECT_GT(fresh, 0u);
  EXPECT_TRUE(std::isfinite(positions[0] + positions[1]));
}

}  // namespace
}  // namespace freefloat

namespace freefloat::station {
namespace {

// The station's whole tick on the simulated planar lab (read, watchdogs, FF with the CoM
// regulator, limits, write, the plant stepped, the record pushed): no operator new on the loop's
// thread once it runs (the log's writer formats into its own buffer; it is not counted here).
TEST(StationNoAllocation, AStationTickOnTheSimBackendWithoutOperatorNew) {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  const std::filesystem::path log =
      std::filesystem::path(::testing::TempDir()) / "freefloat_station_tick.csv";
  StationFile f =
      loadStation(std::string(dir != nullptr ? dir : ".") + "/stations/planar_sim.yaml",
                  std::vector<std::string>{"paced=false", "realtime=false", "log.file=" + log.string()});
  Station station(std::move(f.setup));
  station.step(300);  // past the force loop's tare, its first allocations (none expected) included
  const long before = test::threadAllocationCount();
  station.step(500);
  EXPECT_EQ(test::threadAllocationCount() - before, 0);
  EXPECT_EQ(station.state(), StationState::kRunning);
  EXPECT_TRUE(station.finish().faults.empty());
}

}  // namespace
}  // namespace freefloat::station
