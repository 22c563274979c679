// `freefloat run` on a plant file under constant inputs (`--input`), as a user runs it:
// physics in its JSON, its CSV log, its errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "command_runner.hpp"

namespace {

using freefloat::test::CommandResult;
using freefloat::test::runFreefloat;

using ::testing::HasSubstr;

std::string modelFile(const char* file) { return std::string(FREEFLOAT_SOURCE_DIR) + "/models/" + file; }

double finalValue(const nlohmann::json& j, const char* path) { return j["final"][path].get<double>(); }

TEST(RunInputs, AThrusterCoupleSpinsTheFloatingRobotByItsImpulse) {
  // T3 (−x at y = +l_T) and T7 (+x at y = −l_T): no net force, a couple 2 l_T T = 0.2 N·m.
  // From rest, after 1 s: h_z = 0.2 kg·m²/s and no linear momentum. RK4's error on the
  // impulse of a constant couple is round-off; ROS2's is its first-order start on a step input.
  for (const char* integrator :
       {"simulation={integrator: rk4, step: 2.5e-4}", "simulation={integrator: ros2, step: 5e-4}"}) {
    const CommandResult r = runFreefloat("run " + modelFile("planar_space_robot.yaml") +
                                         " --input T3=1 --input T7=1 --json --set '" + integrator + "'");
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(finalValue(j, "/sr/momentum/angular/z"), 0.2, 1e-7) << integrator;
    EXPECT_NEAR(finalValue(j, "/sr/momentum/linear/x"), 0.0, 1e-6) << integrator;
    EXPECT_NEAR(finalValue(j, "/sr/momentum/linear/y"), 0.0, 1e-6) << integrator;
    EXPECT_EQ(j["simulated_seconds"].get<double>(), 1.0);
    EXPECT_GT(finalValue(j, "/q/root/psi"), 0.0) << "the base turns positive about z";
    EXPECT_EQ(finalValue(j, "/u/thrust/T3"), 1.0);
    EXPECT_EQ(finalValue(j, "/u/thrust/T1"), 0.0) << "unset inputs are 0";
  }
}

TEST(RunInputs, TestbedReportsItsSensorAndLogsEveryPeriod) {
  const auto csv = std::filesystem::temp_directory_path() / "freefloat_run_inputs_test.csv";
  std::filesystem::remove(csv);
  const CommandResult r = runFreefloat("run " + modelFile("planar_testbed.yaml") +
                                       " --input V:sr_joint1=3 --duration 0.2 --json --log " + csv.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  // The arm's motor pushes the SR; the sensor carries the reaction in the plane. Out of the
  // plane it carries the SR's weight: the planar motion has no vertical acceleration, so
  // F_z = −m_SR g exactly (the same number as the SR's own model gives).
  EXPECT_GT(std::abs(finalValue(j, "/ft/wrench/tz")), 1e-3);
  const CommandResult sr =
      runFreefloat("eval " + modelFile("space_robot_planar.urdf") + " --base planar --json");
  ASSERT_EQ(sr.status, 0) << sr.out;
  const auto e = nlohmann::json::parse(sr.out);
  const double weight = e["mass"].get<double>() * 9.81;
  EXPECT_NEAR(finalValue(j, "/ft/wrench/fz"), -weight, 1e-9 * weight);
  EXPECT_GT(finalValue(j, "/drive/current/sr_joint1"), 0.0);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_THAT(header, HasSubstr("time[s],/q/rp_x[m],"));
  EXPECT_THAT(header, HasSubstr(",/ft/wrench/fx[N],/ft/wrench/fy[N],/ft/wrench/fz[N],"));
  EXPECT_THAT(header, HasSubstr(",/drive/current/rp_x[A],"));
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 201);  // t = 0, 1 ms, ..., 200 ms
  EXPECT_FALSE(std::filesystem::exists(csv.string() + ".partial"));
  std::filesystem::remove(csv);
}

TEST(RunInputs, BadInputsAreErrorsThatSayWhatWasExpected) {
  CommandResult r = runFreefloat("run " + modelFile("planar_space_robot.yaml") + " --input V:rp_x=1");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("inputs.V:rp_x"));
  EXPECT_THAT(r.out, HasSubstr("V:sr_wheel"));  // what it could have been
  r = runFreefloat("run " + modelFile("planar_space_robot.yaml") + " --input T1");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("expected NAME=VALUE"));
  r = runFreefloat("run " + modelFile("planar_space_robot.yaml") + " --input T1=lots");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("--input T1"));
  r = runFreefloat("run " + modelFile("planar_space_robot.yaml") + " --set simulation.integrator=euler");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("simulation.integrator"));
  r = runFreefloat("run " + modelFile("planar_space_robot.yaml") + " --duration -1");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("simulation.duration"));
}

TEST(RunInputs, ADivergingRunStopsWithTimeAndSignalAndKeepsItsLog) {
  // RK4 at 5 ms is beyond its stability limit for the sensor's 261 Hz mode (1.7 ms).
  const auto csv = std::filesystem::temp_directory_path() / "freefloat_diverge_test.csv";
  std::filesystem::remove(csv.string() + ".partial");
  const CommandResult r = runFreefloat(
      "run " + modelFile("planar_testbed.yaml") +
      " --set 'simulation={integrator: rk4, step: 5e-3, control_period: 5e-3}' --set log.period=5e-3"
      " --set simulation.on_limit=warn"  // the sensor's overload comes first; the divergence is the point
                                         // here
      " --input V:sr_joint1=3 --duration 10 --log " +
      csv.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("the run diverged at t = "));
  EXPECT_THAT(r.out, HasSubstr("is kept in " + csv.string() + ".partial"));
  EXPECT_TRUE(std::filesystem::exists(csv.string() + ".partial"));
  EXPECT_FALSE(std::filesystem::exists(csv));
  std::filesystem::remove(csv.string() + ".partial");
}

}  // namespace
