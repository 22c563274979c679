// Every controller kind from a scenario file (tests/scenarios/), run as a user runs it:
// force feedback with the type-2 loops, the SR's joint servo, HIL tracking of a logged
// free-floating run, the spatial laws with the SR's joints compensated for gravity, and FF PID
// written in Lua against the C++ one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "command_runner.hpp"

namespace {

using freefloat::test::CommandResult;
using freefloat::test::runFreefloat;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

std::string testScenario(const char* file) {
  return std::string(FREEFLOAT_SOURCE_DIR) + "/tests/scenarios/" + file;
}

nlohmann::json runJson(const std::string& args) {
  const CommandResult r = runFreefloat("run " + args + " --json");
  EXPECT_EQ(r.status, 0) << r.out;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

double finalValue(const nlohmann::json& j, const std::string& path) { return j["final"][path].get<double>(); }

// A CSV log as columns by signal name (units stripped).
std::map<std::string, std::vector<double>> readLog(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell.substr(0, cell.find('[')));
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(row, cell, ','); ++k) columns[names[k]].push_back(std::stod(cell));
  }
  return columns;
}

double momentumNorm(const nlohmann::json& j) {
  return std::hypot(finalValue(j, "/sr/momentum/linear/x"), finalValue(j, "/sr/momentum/linear/y"),
                    finalValue(j, "/sr/momentum/angular/z"));
}

// FF2 keeps the interface wrench at zero, so the SR keeps its momentum (zero: it starts at
// rest) while its arm moves; on the unpowered platform the sensor passes the arm's reaction to
// 1038 kg of reflected rotor inertia per axis, and the SR's momentum goes with it.
TEST(ControllerScenarios, ForceFeedbackTypeTwoKeepsTheSrsMomentum) {
  const nlohmann::json ff2 = runJson(testScenario("planar_ff2.yaml"));
  const nlohmann::json unpowered = runJson(std::string(FREEFLOAT_SOURCE_DIR) +
                                           "/scenarios/planar_testbed.yaml --duration 1 --log /dev/null");
  ASSERT_TRUE(ff2.contains("final") && unpowered.contains("final"));
  EXPECT_TRUE(ff2["final"].contains("/controller/ff/force_inertial/x"));
  EXPECT_LT(momentumNorm(ff2), 0.1 * momentumNorm(unpowered));
}

// The servo drives each joint to its target; it stops where kp·e no longer beats the MX-28's
// static friction (about 1.3 V, models/planar_space_robot.yaml), so within 1.3/12 rad.
TEST(ControllerScenarios, JointServoReachesItsTargets) {
  const nlohmann::json j = runJson(testScenario("planar_joint_servo.yaml"));
  ASSERT_TRUE(j.contains("final"));
  EXPECT_NEAR(finalValue(j, "/q/sr_joint1"), 0.5, 1.3 / 12.0);
  EXPECT_NEAR(finalValue(j, "/q/sr_joint2"), -0.3, 1.3 / 12.0);
  EXPECT_LT(std::abs(finalValue(j, "/v/sr_joint1")), 1e-2) << "settled";
}

// HIL with the true model (the ASR) tracks the free-floating SR's logged run: the platform's
// axes follow the SR base's x, y, ψ and the SR's joints their angles. What is left is the
// reference's finite-difference accelerations and the loop's one-tick delay: measured 4e-6 m
// on x, y and 0.14 % of the joints' motion; the bounds are 25x and 7x that.
TEST(ControllerScenarios, ComputedTorqueTracksALoggedFreeFloatingRun) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_hil_scenario";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path reference = dir / "reference.csv", tracked = dir / "tracked.csv";
  const CommandResult free = runFreefloat(
      "run " + std::string(FREEFLOAT_SOURCE_DIR) + "/scenarios/planar_space_robot.yaml --duration 2 " +
      "--set coordinates.wrap=[] --set 'log={period: 0.001, signals: [\"/q/**\", \"/v/**\"]}' --log " +
      reference.string());
  ASSERT_EQ(free.status, 0) << free.out;
  const CommandResult hil =
      runFreefloat("run " + testScenario("planar_hil.yaml") +
                   " --set controller.computed_torque.reference.log=" + reference.string() +
                   " --set 'log={period: 0.001, signals: [\"/q/**\"]}' --log " + tracked.string());
  ASSERT_EQ(hil.status, 0) << hil.out;
  const auto want = readLog(reference), got = readLog(tracked);
  ASSERT_EQ(got.at("time").size(), want.at("time").size());
  double worst_position = 0.0, worst_joint = 0.0, motion = 0.0;
  for (std::size_t k = 0; k < want.at("time").size(); ++k) {
    worst_position = std::max({worst_position, std::abs(got.at("/q/rp_x")[k] - want.at("/q/root/x")[k]),
                               std::abs(got.at("/q/rp_y")[k] - want.at("/q/root/y")[k])});
    worst_joint = std::max({worst_joint, std::abs(got.at("/q/rp_psi")[k] - want.at("/q/root/psi")[k]),
                            std::abs(got.at("/q/sr_joint1")[k] - want.at("/q/sr_joint1")[k])});
    motion = std::max(motion, std::abs(want.at("/q/sr_joint1")[k]));
  }
  EXPECT_GT(motion, 0.05) << "the reference moves";
  EXPECT_LT(worst_position, 1e-4);
  EXPECT_LT(worst_joint, 0.01 * motion);
  fs::remove_all(dir);
}

// Both spatial laws with III.81 on the SR's joints run from a scenario file, publish their
// signals and hold the SR: it neither falls nor is thrown (the sensor's deflections stay
// within a millimetre, its URDF limit).
TEST(ControllerScenarios, SpatialForceFeedbackHoldsTheSrBothWays) {
  for (const char* file : {"spatial_ff_tj.yaml", "spatial_ff_os.yaml"}) {
    const nlohmann::json j = runJson(testScenario(file));
    ASSERT_TRUE(j.contains("final")) << file;
    bool has_signal = false;
    for (const auto& [path, value] : j["final"].items()) has_signal |= path.rfind("/controller/", 0) == 0;
    EXPECT_TRUE(has_signal) << file;
    for (const char* axis : {"ft_x", "ft_y", "ft_z"})
      EXPECT_LT(std::abs(finalValue(j, std::string("/q/") + axis)), 1e-3) << file;
  }
}

// scenarios/planar_testbed_lua.yaml's Lua FF PID computes what control/force_feedback.cpp does in
// the same order: the logs differ by rounding only (the C++ build may fuse multiply-adds, the
// Lua interpreter does not), 3e-14 at most over 5 s, in a closed loop that does not amplify it.
TEST(ControllerScenarios, LuaForceFeedbackGivesTheLogOfTheCppController) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_lua_ff";
  fs::create_directories(dir);
  const std::string scenario =
      std::string(FREEFLOAT_SOURCE_DIR) + "/scenarios/planar_testbed_lua.yaml --quiet";
  const CommandResult lua =
      runFreefloat("run " + scenario + " --duration 2 --log " + (dir / "lua.csv").string());
  ASSERT_EQ(lua.status, 0) << lua.out;
  EXPECT_THAT(lua.out, HasSubstr("emulation_watch: completed; peak SR momentum"));
  const CommandResult cpp =
      runFreefloat("run " + scenario + " --duration 2 --log " + (dir / "cpp.csv").string() +
                   " --set 'controller=~' --set 'controller.force_feedback={force: {kp: 0.1, ki: 1500, "
                   "input_filter: 0.02}, "
                   "torque: {kp: 4, ki: 1200}}'");
  ASSERT_EQ(cpp.status, 0) << cpp.out;
  const auto a = readLog(dir / "lua.csv"), b = readLog(dir / "cpp.csv");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a.contains("/controller/ff/force_inertial/x") && a.contains("/u/voltage/rp_x"));
  for (const auto& [name, column] : a) {
    ASSERT_TRUE(b.contains(name)) << name;
    ASSERT_EQ(column.size(), 2001u) << name;
    for (std::size_t k = 0; k < column.size(); ++k)
      ASSERT_NEAR(column[k], b.at(name)[k], 1e-12) << name << " at row " << k;
  }
  fs::remove_all(dir);
}

TEST(ControllerScenarios, ValidateNamesTheLuaControllerAndScript) {
  const CommandResult r =
      runFreefloat("validate " + std::string(FREEFLOAT_SOURCE_DIR) + "/scenarios/planar_testbed_lua.yaml");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("controller lua ("));
  EXPECT_THAT(r.out, HasSubstr("lua/force_feedback_pid.lua)"));
  EXPECT_THAT(r.out, HasSubstr("script "));
  EXPECT_THAT(r.out, HasSubstr("lua/emulation_watch.lua"));
}

// A Lua error stops the run at its tick, names the script's line, and keeps the log.
TEST(ControllerScenarios, ALuaErrorStopsTheRunWithItsFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_lua_error";
  fs::create_directories(dir);
  std::ofstream(dir / "fail.lua") << "function on_tick(t)\n  if t >= 0.02 then error('bad tick') end\nend\n";
  const CommandResult r =
      runFreefloat("run " + std::string(FREEFLOAT_SOURCE_DIR) +
                   "/scenarios/planar_testbed.yaml --quiet --set script=" + (dir / "fail.lua").string() +
                   " --log " + (dir / "log.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("freefloat run: stopped at t = 0.02 s by an error: "));
  EXPECT_THAT(r.out, HasSubstr("fail.lua:2: bad tick"));
  EXPECT_THAT(r.out, HasSubstr("log.csv.partial"));
  EXPECT_EQ(readLog(dir / "log.csv.partial").at("time").size(), 20u);  // t = 0 .. 0.019
  fs::remove_all(dir);
}

TEST(ControllerScenarios, AnUnknownKindNamesTheKinds) {
  const CommandResult r = runFreefloat("validate " + testScenario("planar_joint_servo.yaml") +
                                       " --set controller.joint_servo=~ --set controller.admittance.gain=1");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("controller.admittance: no controller kind 'admittance'"));
  EXPECT_THAT(r.out, HasSubstr("force_feedback, joint_servo, computed_torque, joint_gravity_compensation, "
                               "spatial_force_feedback"));
}

}  // namespace
