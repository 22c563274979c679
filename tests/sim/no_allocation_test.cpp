// A control tick can publish, read and log properties without allocating: after the logger's
// first row, set/value/view through handles and log()/sample() make no call to operator new.
// This executable replaces the global allocator to count calls.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "allocation_counter.hpp"
#include "freefloat/sim/csv_logger.hpp"

namespace freefloat {
namespace {

TEST(SimNoAllocation, PublishingReadingAndLoggingAfterTheFirstRow) {
  PropertyTree tree;
  const Property time = tree.add("/time", "s");
  std::vector<std::string> joints;
  joints.reserve(14);
  for (int k = 0; k < 14; ++k) joints.push_back("joint" + std::to_string(k));
  const PropertyBlock q = tree.addVector("/rp/q", joints, "rad");
  const PropertyBlock v = tree.addVector("/rp/v", joints, "rad/s");
  const PropertyBlock u = tree.addVector("/u", joints, "V");
  const PropertyBlock w = tree.addVector("/ft/wrench", {"fx", "fy", "fz", "tx", "ty", "tz"},
                                         {"N", "N", "N", "N m", "N m", "N m"});
  const Property gain = tree.add("/ctrl/gain", "");
  const auto file = std::filesystem::path(::testing::TempDir()) / "freefloat_sim_no_allocation.csv";
  for (int flush_rows : {1, 16}) {
    CsvLogger log(tree, file, {"/**"}, {.period = 2e-3, .flush_rows = flush_rows});
    ASSERT_EQ(log.columns().size(),
              49U);  // 49 columns and the time, as a testbed run logs (/time is the time)
    VectorX x = VectorX::LinSpaced(14, -1.0, 1.0), y(14);
    Vector6 wrench = Vector6::Constant(0.5);
    log.sample(0.0);  // the first row
    const long before = test::allocationCount();
    double sum = 0.0;
    for (int k = 1; k <= 1000; ++k) {
      const double t = k * 1e-3;
      tree.set(time, t);
      x *= 1.0001;
      tree.set(q, x);
      tree.set(v, x);
      tree.get(q, y);
      tree.view(u) = 0.5 * y;
      wrench[k % 6] = 1.0 / k;  // values of every length, up to 17 digits
      tree.set(w, wrench);
      sum += tree.value(gain) + tree.view(u).sum();
      log.sample(t);
    }
    log.log(1.5);
    log.flush();
    EXPECT_EQ(test::allocationCount() - before, 0) << "flush_rows " << flush_rows;
    EXPECT_EQ(log.rows(), 502);
    EXPECT_TRUE(std::isfinite(sum));
  }
}

}  // namespace
}  // namespace freefloat
