// A control tick can poll the Net F/T without allocating: once the driver exists, poll()
// drains, checks and averages records with no call to operator new. This executable replaces
// the global allocator to count calls; the counter is global, so the emulator's thread (which
// makes no allocation while it streams records) is counted too.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <chrono>
#include <thread>

#include "freefloat/station/netft_emulator.hpp"
#include "freefloat/station/netft_rdt.hpp"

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

}  // namespace
}  // namespace freefloat
