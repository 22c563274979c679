#pragma once
// The log tests' scratch files and readers, shared by the CSV logger's and the station's
// record log's tests (which must write the same files).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "freefloat/sim/csv_logger.hpp"

namespace freefloat::test {

/// A fresh path in the test's temporary directory, named after the running test (no file, no
/// FILE.partial left from an earlier run).
inline std::filesystem::path scratchFile(const std::string& suffix = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path p =
      std::filesystem::path(::testing::TempDir()) /
      (std::string("freefloat_") + info->test_suite_name() + "_" + info->name() + suffix + ".csv");
  std::filesystem::remove(p);
  std::filesystem::remove(p.string() + ".partial");
  return p;
}

inline std::vector<std::string> readLines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The LogError's message that f() throws, or "" if it throws none.
template <class F>
std::string logErrorOf(F&& f) {
  try {
    f();
  } catch (const LogError& e) {
    return e.what();
  }
  return "";
}

}  // namespace freefloat::test
