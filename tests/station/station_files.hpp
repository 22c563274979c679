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

/// A station on scenarios/planar_lab.yaml: `keys` (whole top-level lines), then `devices:`
/// with the ones the station tests share, the sensor and the platform's encoders and drives on
/// the sim backend; the caller appends its SR device (indented under `devices:`) and any keys
/// after it.
inline std::string planarLabStation(const std::string& keys) {
  return "scenario: " + sourceDir() + "/scenarios/planar_lab.yaml\n" + keys + R"(devices:
  ft: {kind: force_torque, backend: sim}
  platform: {kind: encoders, backend: sim, joints: [rp_x, rp_y, rp_psi]}
  rp: {kind: drives, backend: sim, inputs: ["V:rp_x", "V:rp_y", "V:rp_psi"]}
)";
}

/// The SR's four servos as device `sr` on an emulated Dynamixel bus: 1 Mbit/s, 200 cycles a
/// second (the simulated SR's joints when the plant is simulated).
inline constexpr const char* kEmulatedDynamixelSr = R"(  sr:
    kind: servos
    backend: dynamixel
    joints: [sr_joint1, sr_joint2, sr_joint3, sr_joint4]
    ids: {sr_joint1: 1, sr_joint2: 2, sr_joint3: 3, sr_joint4: 4}
    baud: 1000000
    rate: 200
    emulate: true
)";

}  // namespace freefloat::test
