// The record log: CsvLogger's file byte for byte, every record up to close() on disk or
// counted, a full disk reported without blocking the loop, .partial until a lossless close.
#include "freefloat/station/record_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "freefloat/sim/csv_logger.hpp"
#include "freefloat/sim/property_tree.hpp"
#include "log_files.hpp"

namespace freefloat {
namespace {

using test::logErrorOf;
using test::scratchFile;
using ::testing::HasSubstr;

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The first field of every row after the header, read back with strtod.
std::vector<double> timeColumn(const std::filesystem::path& file) {
  const std::vector<std::string> lines = test::readLines(file);
  std::vector<double> times;
  for (std::size_t k = 1; k < lines.size(); ++k) times.push_back(std::strtod(lines[k].c_str(), nullptr));
  return times;
}

struct Loop {
  PropertyTree tree;
  PropertyBlock q;
  Property tick, wrench_z;
  std::vector<std::string> patterns{"/q/*", "/ctrl/tick", "/ft/fz"};
  Loop() {
    q = tree.addVector("/q", {"x", "y", "psi"}, {"m", "m", "rad"});
    tick = tree.add("/ctrl/tick", "");
    wrench_z = tree.add("/ft/fz", "N");
  }
  /// Values that change each tick, with the awkward ones: -0, a subnormal-near 1e-300,
  /// irrationals, large and negative.
  void set(int n) {
    const double awkward[] = {-0.0, 1e-300, std::numbers::pi, -std::numbers::sqrt2, 6.02214076e23};
    tree.set(q[0], std::sin(0.001 * n) * std::numbers::e);
    tree.set(q[1], awkward[n % 5]);
    tree.set(q[2], n % 7 == 0 ? -0.0 : 1.0 / (n + 1));
    tree.set(tick, n);
    tree.set(wrench_z, -1e-300 * n);
  }
};

TEST(RecordLog, FileIsByteIdenticalToCsvLoggers) {
  Loop loop;
  const auto csv_file = scratchFile("_csv");
  const auto record_file = scratchFile();
  {
    CsvLogger csv(loop.tree, csv_file, loop.patterns);
    RecordLog log(loop.tree, record_file, loop.patterns);
    EXPECT_EQ(log.header(), csv.header());
    for (int n = 0; n < 5000; ++n) {
      loop.set(n);
      const double t = n * 0.001;
      csv.log(t);
      ASSERT_TRUE(log.push(t));
    }
    csv.close();
    const RecordLogStatus& status = log.close(true);
    EXPECT_EQ(status.pushed, 5000u);
    EXPECT_EQ(status.written, 5000u);
    EXPECT_EQ(status.dropped + status.unwritten, 0u);
    EXPECT_TRUE(status.complete);
    EXPECT_EQ(status.file, record_file);
    EXPECT_EQ(status.error, "");
  }
  const std::string expected = contents(csv_file);
  EXPECT_GT(expected.size(), 5000u * 10);
  EXPECT_EQ(contents(record_file), expected);
}

TEST(RecordLog, EveryRecordUpToCloseIsWrittenOrCountedDropped) {
  Loop loop;
  const auto file = scratchFile();
  constexpr int kRecords = 200000;
  std::vector<double> accepted;
  accepted.reserve(kRecords);
  RecordLog log(loop.tree, file, loop.patterns, {.capacity = 64, .flush_every = 16});
  for (int n = 0; n < kRecords; ++n) {
    loop.set(n);
    if (log.push(n)) accepted.push_back(n);
  }
  const RecordLogStatus status = log.close(true);
  EXPECT_EQ(status.pushed, static_cast<std::uint64_t>(kRecords));
  EXPECT_EQ(status.written + status.dropped, status.pushed);
  EXPECT_EQ(status.unwritten, 0u);
  EXPECT_EQ(status.written, accepted.size());
  // A lossy log stays .partial: only a lossless one looks complete.
  EXPECT_EQ(status.complete, status.dropped == 0);
  EXPECT_EQ(status.file, status.dropped == 0 ? file : std::filesystem::path(file.string() + ".partial"));
  EXPECT_EQ(std::filesystem::exists(file), status.dropped == 0);
  const std::vector<double> times = timeColumn(status.file);
  ASSERT_EQ(times.size(), accepted.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    ASSERT_EQ(times[k], accepted[k]) << "row " << k + 1;
    if (k > 0) ASSERT_GT(times[k], times[k - 1]);
  }
}

TEST(RecordLog, AWriterKeepsUpWithAPacedLoop) {
  Loop loop;
  const auto file = scratchFile();
  // 1024 records: some 100 ms of slack at this pacing, so the writer must drain as it goes.
  RecordLog log(loop.tree, file, loop.patterns, {.capacity = 1024});
  for (int n = 0; n < 2000; ++n) {
    loop.set(n);
    EXPECT_TRUE(log.push(n * 1e-4));
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  const RecordLogStatus& status = log.close(true);
  EXPECT_EQ(status.dropped, 0u);
  EXPECT_EQ(status.written, 2000u);
  EXPECT_EQ(timeColumn(file).size(), 2000u);
}

TEST(RecordLog, AFullDiskIsReportedAndCountedWithoutBlockingTheLoop) {
  Loop loop;
  RecordLog log(loop.tree, "/dev/full", loop.patterns, {.partial_until_close = false});
  // The header already failed; the loop goes on pushing, every record counted unwritten.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  int n = 0;
  while ((!log.failed() || n < 1000) && std::chrono::steady_clock::now() < deadline) {
    loop.set(n);
    EXPECT_TRUE(log.push(n++));
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  EXPECT_TRUE(log.failed());
  RecordLogStatus status;
  EXPECT_NO_THROW(status = log.close(true));
  EXPECT_EQ(status.pushed, static_cast<std::uint64_t>(n));
  EXPECT_EQ(status.dropped, 0u);
  EXPECT_EQ(status.unwritten, status.pushed - status.written);
  EXPECT_GT(status.unwritten, 0u);
  EXPECT_THAT(status.error, HasSubstr("No space left on device"));
  EXPECT_THAT(status.error, HasSubstr("/dev/full"));
  EXPECT_FALSE(status.complete);
}

TEST(RecordLog, PartialUntilACompleteClose) {
  Loop loop;
  const auto interrupted = scratchFile("_interrupted");
  const auto finished = scratchFile("_finished");
  const auto partial = [](const std::filesystem::path& f) {
    return std::filesystem::path(f.string() + ".partial");
  };
  {
    RecordLog a(loop.tree, interrupted, loop.patterns);
    RecordLog b(loop.tree, finished, loop.patterns);
    for (int n = 0; n < 10; ++n) {
      loop.set(n);
      a.push(n);
      b.push(n);
    }
    EXPECT_TRUE(std::filesystem::exists(partial(finished)));
    EXPECT_FALSE(a.close(false).complete);
    EXPECT_TRUE(b.close(true).complete);
  }
  EXPECT_TRUE(std::filesystem::exists(partial(interrupted)));
  EXPECT_FALSE(std::filesystem::exists(interrupted));
  EXPECT_EQ(timeColumn(partial(interrupted)).size(), 10u);  // every record up to the stop
  EXPECT_TRUE(std::filesystem::exists(finished));
  EXPECT_FALSE(std::filesystem::exists(partial(finished)));
  EXPECT_EQ(timeColumn(finished).size(), 10u);
}

TEST(RecordLog, TheDestructorKeepsAnUnclosedLogPartial) {
  Loop loop;
  const auto file = scratchFile();
  {
    RecordLog log(loop.tree, file, loop.patterns);
    log.push(0.0);
  }
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_EQ(timeColumn(file.string() + ".partial").size(), 1u);
}

TEST(RecordLog, BadPatternsAndPathsFailBeforeAnyFileIsMade) {
  Loop loop;
  const auto file = scratchFile();
  const std::vector<std::string> nothing{"/q/*", "/nope/*"};
  EXPECT_THAT(logErrorOf([&] { RecordLog log(loop.tree, file, nothing); }),
              HasSubstr("pattern '/nope/*' matches no property (the tree holds: /ctrl, /ft, /q)"));
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));

  const std::filesystem::path missing = "/nonexistent_dir_of_freefloat/log.csv";
  const std::string message = logErrorOf([&] { RecordLog log(loop.tree, missing, loop.patterns); });
  EXPECT_THAT(message, HasSubstr("record log " + missing.string() + ": cannot be written"));
  EXPECT_THAT(message, HasSubstr("does not exist"));
}

}  // namespace
}  // namespace freefloat
