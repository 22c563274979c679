#pragma once
// The station tests' files: the source tree (FREEFLOAT_SOURCE_DIR, set by ctest) and station
// files written into the test's temporary directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace freefloat::test {

inline std::string sourceDir() {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return dir != nullptr ? dir : ".";
}

/// TMP/freefloat_station_NAME.yaml holding `text`.
inline std::filesystem::path writeStation(const std::string& name, const std::string& text) {
  const std::filesystem::path p =
      std::filesystem::path(::testing::TempDir()) / ("freefloat_station_" + name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

}  // namespace freefloat::test
