// STATION.yaml: the station on the sim backend is `freefloat run`'s loop (its log matches bit for
// bit), and every error names file, line and key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "freefloat/io/config_tree.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/scenario_simulation.hpp"
#include "freefloat/station/station_file.hpp"
#include "log_files.hpp"

namespace freefloat::station {
namespace {

std::string sourceDir() {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return dir != nullptr ? dir : ".";
}

std::filesystem::path writeStation(const std::string& name, const std::string& text) {
  const std::filesystem::path p =
      std::filesystem::path(::testing::TempDir()) / ("freefloat_station_" + name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(StationFile, TheSimBackendMatchesFreefloatRunBitForBit) {
  // The planar lab: force feedback with the CoM regulator on the Mini40 through its noise, bias,
  // quantisation and one tick of latency; DOPRI5. Every state, input and controller signal.
  const std::string scenario = sourceDir() + "/scenarios/planar_lab.yaml";
  const std::vector<std::string> signals{"/q/**",  "/v/**",       "/u/**",
                                         "/ft/**", "/encoder/**", "/controller/**"};
  const std::vector<std::string> sets{"simulation.duration=0.5"};
  const auto run_log = test::scratchFile("_run");
  {
    const Scenario s = loadScenario(scenario, sets);
    const auto sim = makeSimulation(s);
    sim->openLog(run_log.string(), 1e-3, signals);
    sim->run();
  }
  const auto station_log = test::scratchFile("_station");
  std::string list;
  for (const std::string& g : signals) list += (list.empty() ? "\"" : ", \"") + g + "\"";
  const auto file =
      writeStation("bit_for_bit", "scenario: " + scenario +
                                      "\nautostart: true\npaced: false\nrealtime: false\nlog: {file: " +
                                      station_log.string() + ", signals: [" + list + "]}\n");
  StationFile f = loadStation(file, std::vector<std::string>{"scenario.simulation.duration=0.5"});
  EXPECT_EQ(f.setup.duration, 0.5);
  Station station(std::move(f.setup));
  station.step(1'000'000);  // to the duration's last tick, which finalizes
  const StationSummary s = station.finish();
  EXPECT_TRUE(s.faults.empty());
  EXPECT_EQ(s.ticks, 501);
  EXPECT_EQ(s.log.file, station_log.string());
  const std::string a = fileText(run_log), b = fileText(station_log);
  EXPECT_GT(a.size(), 100000U);
  EXPECT_TRUE(a == b) << "the station's log differs from freefloat run's";
}

TEST(StationFile, EveryDeviceKindAndItsChannels) {
  const std::string scenario = sourceDir() + "/scenarios/planar_lab.yaml";
  const auto file = writeStation("devices", "scenario: " + scenario + R"(
duration: 0.01
devices:
  ft: {kind: force_torque, backend: sim}
  platform: {kind: encoders, backend: sim, joints: [rp_x, rp_y, rp_psi]}
  arm: {kind: encoders, backend: sim}
  rp: {kind: drives, backend: sim, inputs: ["V:rp_x", "V:rp_y", "V:rp_psi"]}
  sr: {kind: drives, backend: sim}
watchdogs:
  ft: {stale_ticks: 2}
limits:
  positions: {rp_x: [-0.1, 0.1]}
  wrench: [10, 10, 50, 1, 1, 1]
)");
  const StationFile f = loadStation(file);
  ASSERT_EQ(f.setup.encoders.size(), 2U);
  EXPECT_EQ(f.setup.encoders[1]->joints(),
            (std::vector<std::string>{"sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"}));
  ASSERT_EQ(f.setup.actuators.size(), 2U);
  EXPECT_EQ(f.setup.actuators[1]->inputs().size(), 4U);  // the SR's four joints
  EXPECT_EQ(f.setup.limits.wrench.size(), 6U);
  EXPECT_EQ(f.setup.watchdogs.at("ft").stale_ticks, 2);
}

// The error of a station file, "" if it loads.
std::string errorOf(const std::string& name, const std::string& body) {
  const auto file = writeStation(name, "scenario: " + sourceDir() + "/scenarios/planar_lab.yaml\n" + body);
  try {
    (void)loadStation(file);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(StationFile, ErrorsNameFileLineAndKey) {
  EXPECT_NE(errorOf("unknown_key", "autostrat: true\n").find("freefloat_station_unknown_key.yaml:2"),
            std::string::npos);
  EXPECT_NE(errorOf("unknown_key", "autostrat: true\n").find("autostart"),
            std::string::npos);  // did you mean
  const std::string kind = errorOf("kind", "devices:\n  ft: {kind: forcetorque, backend: sim}\n");
  EXPECT_NE(kind.find("devices.ft.kind"), std::string::npos) << kind;
  EXPECT_NE(kind.find("force_torque"), std::string::npos) << kind;
  const std::string joint =
      errorOf("joint", "devices:\n  e: {kind: encoders, backend: sim, joints: [rp_z]}\n");
  EXPECT_NE(joint.find("rp_z"), std::string::npos) << joint;
  EXPECT_NE(joint.find(":3:"), std::string::npos) << joint;
  const std::string unserved = errorOf("unserved", "devices:\n  ft: {kind: force_torque, backend: sim}\n");
  EXPECT_EQ(unserved, "");  // the file loads; the Station refuses it (no encoders, no drives)
  const std::string watchdog = errorOf("watchdog", "watchdogs:\n  box: {timeout: 0.01}\n");
  EXPECT_NE(watchdog.find("box"), std::string::npos) << watchdog;
  const std::string limit = errorOf("limit", "limits:\n  positions: {rp_q: [-1, 1]}\n");
  EXPECT_NE(limit.find("rp_q"), std::string::npos) << limit;
  const std::string bounds = errorOf("bounds", "limits:\n  positions: {rp_x: [1, -1]}\n");
  EXPECT_NE(bounds.find("min < max"), std::string::npos) << bounds;
  const std::string netft = errorOf("netft", "devices:\n  ft: {kind: encoders, backend: netft}\n");
  EXPECT_NE(netft.find("netft"), std::string::npos) << netft;
}

TEST(StationFile, AStationThatLeavesAnInputUncommandedIsRefused) {
  const auto file =
      writeStation("partial_devices", "scenario: " + sourceDir() + "/scenarios/planar_lab.yaml\n" +
                                          "devices:\n  ft: {kind: force_torque, backend: sim}\n"
                                          "  enc: {kind: encoders, backend: sim}\n");
  StationFile f = loadStation(file);
  try {
    const Station st(std::move(f.setup));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no device commands input V:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace freefloat::station
