// A control tick can poll the Net F/T and log its record without allocating: once the driver
// exists, poll() drains, checks and averages records with no call to operator new, and once the
// record log exists, push() copies a record into its ring with none. This executable replaces
// the global allocator to count calls; the counter is global, so the emulator's thread (which
// makes no allocation while it streams records) and the log's writer (which formats into a
// buffer of its own) are counted too.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "freefloat/station/netft_emulator.hpp"
#include "freefloat/station/netft_rdt.hpp"
#include "freefloat/station/record_log.hpp"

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

}  // namespace
}  // namespace freefloat
