// `freefloat simulate` as a user runs it: physics in its JSON, its CSV log, its errors.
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

TEST(SimulateCommand, AThrusterCoupleSpinsTheFloatingRobotByItsImpulse) {
  // T3 (−x at y = +l_T) and T7 (+x at y = −l_T): no net force, a couple 2 l_T T = 0.2 N·m.
  // From rest, after 1 s: h_z = 0.2 kg·m²/s and no linear momentum.
  for (const char* integrator : {"rk4 --step 2.5e-4", "ros2 --step 5e-4"}) {
    const CommandResult r = runFreefloat(std::string("simulate planar-sr --input T3=1 --input T7=1 --json ") +
                                         "--integrator " + integrator);
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["sr_momentum"]["angular"][2].get<double>(), 0.2, 1e-7) << integrator;
    EXPECT_NEAR(j["sr_momentum"]["linear"][0].get<double>(), 0.0, 1e-6) << integrator;
    EXPECT_NEAR(j["sr_momentum"]["linear"][1].get<double>(), 0.0, 1e-6) << integrator;
    EXPECT_EQ(j["duration"].get<double>(), 1.0);
    EXPECT_EQ(j["q"].size(), 8u);
    EXPECT_GT(j["q"][2].get<double>(), 0.0) << "the base turns positive about z";
  }
}

TEST(SimulateCommand, TestbedReportsItsSensorAndLogsEveryPeriod) {
  const auto csv = std::filesystem::temp_directory_path() / "freefloat_simulate_test.csv";
  std::filesystem::remove(csv);
  const CommandResult r = runFreefloat(
      "simulate planar-testbed --input V:sr_joint1=3 --duration 0.2 --json --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["sensor_wrench"].size(), 6u);
  // The arm's motor pushes the SR; the sensor carries the reaction in the plane only.
  EXPECT_GT(std::abs(j["sensor_wrench"][5].get<double>()), 1e-3);
  EXPECT_EQ(j["sensor_wrench"][2].get<double>(), 0.0);
  EXPECT_GT(j["drive_currents"]["sr_joint1"].get<double>(), 0.0);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_THAT(header, HasSubstr("t,q:rp_x,"));
  EXPECT_THAT(header, HasSubstr(",Fx,Fy,Fz,Tx,Ty,Tz,i:rp_x,"));
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 201);  // t = 0, 1 ms, ..., 200 ms
  EXPECT_FALSE(std::filesystem::exists(csv.string() + ".partial"));
  std::filesystem::remove(csv);
}

TEST(SimulateCommand, BadInputsAreUsageErrorsThatSayWhatWasExpected) {
  CommandResult r = runFreefloat("simulate planar-sr --input V:rp_x=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("no input 'V:rp_x' on this system; expected one of V:sr_wheel"));
  r = runFreefloat("simulate planar-rover");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(
      r.out,
      HasSubstr("unknown system 'planar-rover'; expected planar-sr, planar-testbed or spatial-testbed"));
  r = runFreefloat("simulate planar-sr --integrator euler");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("expected one of rk4, dopri5, ros2"));
  r = runFreefloat("simulate planar-sr --duration -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("--duration: expected a number > 0"));
  r = runFreefloat("simulate planar-sr --input T1");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("expected NAME=VALUE"));
}

TEST(SimulateCommand, ADivergingRunStopsWithTimeAndCoordinateAndKeepsItsLog) {
  // RK4 at 5 ms is beyond its stability limit for the sensor's 261 Hz mode (1.7 ms).
  const auto csv = std::filesystem::temp_directory_path() / "freefloat_diverge_test.csv";
  std::filesystem::remove(csv.string() + ".partial");
  const CommandResult r = runFreefloat(
      "simulate planar-testbed --integrator rk4 --step 5e-3 --period 5e-3 "
      "--input V:sr_joint1=3 --duration 10 --csv " +
      csv.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("non-finite at t = "));
  EXPECT_THAT(r.out, HasSubstr("is kept in " + csv.string() + ".partial"));
  EXPECT_TRUE(std::filesystem::exists(csv.string() + ".partial"));
  EXPECT_FALSE(std::filesystem::exists(csv));
  std::filesystem::remove(csv.string() + ".partial");
}

}  // namespace
