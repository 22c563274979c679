// The CSV logger: the header pandas and PlotJuggler read, rows at a counted rate, numbers
// that read back exactly, and every row logged before a failure still in the file after it.
#include "freefloat/sim/csv_logger.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "log_files.hpp"

namespace freefloat {
namespace {

using test::logErrorOf;
using test::readLines;
using test::scratchFile;
using ::testing::HasSubstr;

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  return out;
}

/// The rows of a log, each parsed back with std::strtod (the whole field must be consumed).
std::vector<std::vector<double>> readRows(const std::filesystem::path& file) {
  std::vector<std::vector<double>> rows;
  const std::vector<std::string> lines = readLines(file);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<double> row;
    for (const std::string& f : fields(lines[k])) {
      char* end = nullptr;
      row.push_back(std::strtod(f.c_str(), &end));
      EXPECT_EQ(*end, '\0') << "field '" << f << "' of line " << k + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

struct Testbed {
  PropertyTree tree;
  PropertyBlock q, wrench, momentum;
  Property count;
  Testbed() {
    q = tree.addVector("/rp/q", {"x", "y", "psi"}, {"m", "m", "rad"});
    wrench = tree.addVector("/ft/wrench", {"fx", "fy", "fz", "tx", "ty", "tz"},
                            {"N", "N", "N", "N m", "N m", "N m"});
    momentum = tree.addVector("/sr/momentum/linear", {"x", "y", "z"}, "kg m/s");
    count = tree.add("/ctrl/ticks", "");
  }
};

TEST(CsvLogger, HeaderIsTimeThenPathAndUnitPerColumn) {
  Testbed tb;
  const auto file = scratchFile();
  {
    CsvLogger log(tb.tree, file, {"/rp/q/x", "/ft/wrench/t?", "/sr/**", "/ctrl/*"});
    const std::string expected =
        "time[s],/rp/q/x[m],/ft/wrench/tx[N.m],/ft/wrench/ty[N.m],/ft/wrench/tz[N.m],"
        "/sr/momentum/linear/x[kg.m/s],/sr/momentum/linear/y[kg.m/s],/sr/momentum/linear/z[kg.m/s],/ctrl/"
        "ticks";
    EXPECT_EQ(log.header(), expected);
    EXPECT_EQ(log.columns().size(), 8U);
  }
  const std::vector<std::string> lines = readLines(file);
  ASSERT_EQ(lines.size(), 1U);  // the header is written at once, before any row
  EXPECT_EQ(lines[0],
            "time[s],/rp/q/x[m],/ft/wrench/tx[N.m],/ft/wrench/ty[N.m],/ft/wrench/tz[N.m],"
            "/sr/momentum/linear/x[kg.m/s],/sr/momentum/linear/y[kg.m/s],/sr/momentum/linear/z[kg.m/s],"
            "/ctrl/ticks");
  // Nothing for a reader to guess: no quote, no space (PlotJuggler counts spaces against commas
  // to guess the delimiter), no ';' or tab.
  EXPECT_EQ(lines[0].find_first_of("\" ;\t"), std::string::npos);
  EXPECT_EQ(fields(lines[0]).size(), 9U);
}

TEST(CsvLogger, ColumnsFollowPatternOrderThenRegistrationOrderOnce) {
  Testbed tb;
  CsvLogger log(tb.tree, scratchFile(), {"/sr/momentum/linear/z", "/rp/**", "/rp/q/x", "/sr/**"});
  std::vector<std::string> got;
  for (Property p : log.columns()) got.push_back(tb.tree.path(p));
  EXPECT_EQ(got, (std::vector<std::string>{"/sr/momentum/linear/z", "/rp/q/x", "/rp/q/y", "/rp/q/psi",
                                           "/sr/momentum/linear/x", "/sr/momentum/linear/y"}));
}

TEST(CsvLogger, OneSecondAt100HzFromZeroInclusiveIs101Rows) {
  Testbed tb;
  const auto file = scratchFile();
  {
    CsvLogger log(tb.tree, file, {"/ctrl/ticks"}, {.period = 0.01});
    for (int k = 0; k <= 1000; ++k) {  // a 1 kHz control loop, t = k dt
      tb.tree.set(tb.count, k);
      log.sample(k * 1e-3);
    }
    EXPECT_EQ(log.rows(), 101);
  }
  const auto rows = readRows(file);
  ASSERT_EQ(rows.size(), 101U);
  for (int n = 0; n <= 100; ++n) {
    EXPECT_EQ(rows[n][1], 10.0 * n) << "row " << n << " is the tick at its log time";
    EXPECT_EQ(rows[n][0], (10 * n) * 1e-3);
  }
}

TEST(CsvLogger, AccumulatedCallerTimeStillGivesEveryRow) {
  // t += dt drifts by ulps from k dt, either side of the log times: counting periods absorbs it.
  Testbed tb;
  CsvLogger log(tb.tree, scratchFile(), {"/ctrl/ticks"}, {.period = 0.01});
  double t = 0.0;
  for (int k = 0; k <= 1000; ++k, t += 1e-3) log.sample(t);
  EXPECT_EQ(log.rows(), 101);
}

TEST(CsvLogger, RateNotDividingTheTickTakesTheFirstTickAtOrAfterEachLogTime) {
  Testbed tb;
  const auto file = scratchFile();
  {
    CsvLogger log(tb.tree, file, {"/ctrl/ticks"}, {.period = 1.0 / 30.0});
    for (int k = 0; k <= 1000; ++k) {
      tb.tree.set(tb.count, k);
      log.sample(k * 1e-3);
    }
  }
  const auto rows = readRows(file);
  ASSERT_EQ(rows.size(), 31U);  // log times n/30 s, n = 0..30
  for (int n = 0; n <= 30; ++n) EXPECT_EQ(rows[n][1], std::ceil(n * 1000.0 / 30.0 - 1e-9)) << "row " << n;
}

TEST(CsvLogger, SlowCallerGetsOneRowPerCallAndStartDelaysTheFirst) {
  Testbed tb;
  CsvLogger slow(tb.tree, scratchFile("_slow"), {"/ctrl/ticks"}, {.period = 0.01});
  for (int k = 0; k <= 40; ++k) EXPECT_TRUE(slow.sample(k * 0.025));  // slower than the period: no burst
  EXPECT_EQ(slow.rows(), 41);

  CsvLogger late(tb.tree, scratchFile("_late"), {"/ctrl/ticks"}, {.period = 0.01, .start = 0.5});
  for (int k = 0; k <= 1000; ++k) late.sample(k * 1e-3);
  EXPECT_EQ(late.rows(), 51);  // 0.5 s to 1 s inclusive

  CsvLogger every(tb.tree, scratchFile("_every"), {"/ctrl/ticks"});  // period 0: each call
  for (int k = 0; k < 17; ++k) every.sample(k * 1e-3);
  EXPECT_EQ(every.rows(), 17);
}

TEST(CsvLogger, ValuesRoundTripExactlyThroughStrtod) {
  Testbed tb;
  const std::vector<double> values{0.1,
                                   1.0 / 3.0,
                                   std::numbers::pi,
                                   -0.0,
                                   std::numeric_limits<double>::denorm_min(),
                                   -std::numeric_limits<double>::min(),
                                   std::numeric_limits<double>::max(),
                                   -1.0000000000000002,
                                   123456789012345680.0,
                                   1e-300,
                                   -2.5e-7,
                                   42.0,
                                   6.02214076e23};
  const auto file = scratchFile();
  {
    CsvLogger log(tb.tree, file, {"/**"});
    ASSERT_EQ(log.columns().size(), 13U);
    for (std::size_t k = 0; k < values.size(); ++k) tb.tree.set(log.columns()[k], values[k]);
    log.log(0.30000000000000004);
    tb.tree.set(tb.count, std::numeric_limits<double>::quiet_NaN());
    tb.tree.set(tb.wrench[0], -std::numeric_limits<double>::infinity());
    log.log(1.0);
  }
  const auto rows = readRows(file);
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(rows[0][0]), std::bit_cast<std::uint64_t>(0.30000000000000004));
  // Exact to the bit, but for −0, which is written "0" (a sign no reader of a log wants).
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(rows[0][k + 1]), std::bit_cast<std::uint64_t>(values[k] + 0.0))
        << "column " << k + 1 << ": " << values[k];
  std::ifstream text(file);
  std::string header, first;
  std::getline(text, header);
  std::getline(text, first);
  EXPECT_EQ(first.find("-0,"), std::string::npos) << first;
  EXPECT_TRUE(std::isnan(rows[1][13]));
  EXPECT_EQ(rows[1][4], -std::numeric_limits<double>::infinity());
}

TEST(CsvLogger, AnExceptionInFlightLeavesEveryRowLogged) {
  // flush_rows 1 writes each row at once; 7 leaves rows buffered, which the destructor writes
  // while the exception unwinds.
  for (int flush_rows : {1, 7}) {
    Testbed tb;
    const auto file = scratchFile(std::to_string(flush_rows));
    constexpr int kRows = 25;
    try {
      CsvLogger log(tb.tree, file, {"/**"}, {.flush_rows = flush_rows});
      for (int k = 0;; ++k) {
        tb.tree.set(tb.count, k);
        tb.tree.set(tb.q[2], 0.1 * k);
        log.log(k * 1e-3);
        if (k + 1 == kRows) throw std::runtime_error("diverged");  // the run fails mid-loop
      }
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "diverged");
    }
    const auto rows = readRows(file);
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(kRows)) << "flush_rows " << flush_rows;
    for (int k = 0; k < kRows; ++k) {
      EXPECT_EQ(rows[k].size(), 14U);
      EXPECT_EQ(rows[k][13], k);
      EXPECT_EQ(rows[k][3], 0.1 * k);
    }
  }
}

/// Logs `rows` rows then aborts, as a crash would: no destructor runs.
void logThenAbort(const std::filesystem::path& file, int flush_rows, int rows) {
  Testbed tb;
  CsvLogger log(tb.tree, file, {"/ctrl/ticks"}, {.flush_rows = flush_rows});
  for (int k = 0; k < rows; ++k) {
    tb.tree.set(tb.count, k);
    log.log(k * 1e-3);
  }
  std::abort();
}

TEST(CsvLoggerDeathTest, ACrashLosesNoRowWrittenWithFlushRowsOne) {
  const auto file = scratchFile();
  EXPECT_DEATH(logThenAbort(file, 1, 10), "");
  const auto rows = readRows(file);
  ASSERT_EQ(rows.size(), 10U);
  EXPECT_EQ(rows.back()[1], 9.0);
}

TEST(CsvLoggerDeathTest, ACrashLosesOnlyTheBufferedRowsWithFlushRowsFour) {
  const auto file = scratchFile();
  EXPECT_DEATH(logThenAbort(file, 4, 10), "");
  EXPECT_EQ(readRows(file).size(), 8U);  // two full batches of 4 reached the OS; 2 rows were buffered
}

TEST(CsvLogger, PartialUntilCloseRenamesOnlyOnClose) {
  Testbed tb;
  const auto file = scratchFile();
  const std::filesystem::path partial = file.string() + ".partial";
  {
    CsvLogger log(tb.tree, file, {"/rp/q/*"}, {.partial_until_close = true});
    log.log(0.0);
    EXPECT_EQ(log.file(), partial);
    EXPECT_TRUE(std::filesystem::exists(partial));
    EXPECT_FALSE(std::filesystem::exists(file));
    log.close();
    EXPECT_EQ(log.file(), file);
    log.close();  // idempotent
    EXPECT_THAT(logErrorOf([&] { log.log(1.0); }), HasSubstr("log() after close()"));
  }
  EXPECT_FALSE(std::filesystem::exists(partial));
  EXPECT_EQ(readRows(file).size(), 1U);

  const auto failed = scratchFile("_failed");
  try {
    CsvLogger log(tb.tree, failed, {"/rp/q/*"}, {.partial_until_close = true});
    log.log(0.0);
    log.log(0.1);
    throw std::runtime_error("diverged");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "diverged");  // the run's failure, not the logger's
  }
  EXPECT_FALSE(std::filesystem::exists(failed));
  EXPECT_EQ(readRows(failed.string() + ".partial").size(), 2U);
}

TEST(CsvLogger, ErrorsNameWhatIsWrong) {
  Testbed tb;
  EXPECT_EQ(logErrorOf([&] {
              const CsvLogger log(tb.tree, scratchFile(), {"/rp/q/*", "/rp/qq/*"});
            }),
            "CSV log: pattern '/rp/qq/*' matches no property (the tree holds: /ctrl, /ft, /rp, /sr)");
  EXPECT_EQ(
      logErrorOf([&] { const CsvLogger log(tb.tree, "/nonexistent_dir_of_freefloat/run.csv", {"/rp/q/*"}); }),
      "CSV log /nonexistent_dir_of_freefloat/run.csv: cannot be written: its folder "
      "'/nonexistent_dir_of_freefloat' does not exist");
  // A directory would be found only at the end, when FILE.partial is renamed onto it.
  const auto folder = std::filesystem::temp_directory_path();
  EXPECT_EQ(
      logErrorOf([&] { const CsvLogger log(tb.tree, folder, {"/rp/q/*"}, {.partial_until_close = true}); }),
      "CSV log " + folder.string() + ": cannot be written: '" + folder.string() + "' is a directory");
  EXPECT_FALSE(std::filesystem::exists(folder.string() + ".partial"));
  EXPECT_THAT(logErrorOf([&] { const CsvLogger log(tb.tree, scratchFile(), {"/rp/q/*"}, {.period = -1.0}); }),
              HasSubstr("expected a finite period >= 0"));
  EXPECT_THAT(
      logErrorOf([&] { const CsvLogger log(tb.tree, scratchFile(), {"/rp/q/*"}, {.flush_rows = 0}); }),
      HasSubstr("flush_rows 0; expected at least 1"));
  EXPECT_EQ(logErrorOf([&] { const CsvLogger log(tb.tree, scratchFile(), std::span<const std::string>{}); }),
            "CSV log: no patterns, so nothing to log");
  EXPECT_THROW(const CsvLogger log(tb.tree, scratchFile(), {"/rp/q/**x"}), PropertyError);  // malformed glob
  const std::vector<std::string> patterns{"/ft/wrench/f?"};
  EXPECT_EQ(CsvLogger(tb.tree, scratchFile(), patterns).columns().size(), 3U);  // patterns from a vector
}

TEST(CsvLogger, AMovedLoggerKeepsWriting) {
  Testbed tb;
  const auto file = scratchFile();
  {
    CsvLogger a(tb.tree, file, {"/rp/q/x"});
    a.log(0.0);
    CsvLogger b(std::move(a));
    b.log(1.0);
  }
  EXPECT_EQ(readRows(file).size(), 2U);
}

}  // namespace
}  // namespace freefloat
