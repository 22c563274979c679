// `freefloat eval` as a user runs it: the binary, its JSON, its errors and exit statuses.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include <Eigen/Core>

#include "command_runner.hpp"

namespace {

using freefloat::test::CommandResult;
using freefloat::test::runFreefloat;

std::string model(const char* file) { return std::string(FREEFLOAT_SOURCE_DIR) + "/models/" + file; }

Eigen::MatrixXd matrix(const nlohmann::json& j) {
  Eigen::MatrixXd m(j.size(), j[0].size());
  for (std::size_t r = 0; r < j.size(); ++r)
    for (std::size_t c = 0; c < j[r].size(); ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = j[r][c].get<double>();
  return m;
}
Eigen::VectorXd vector(const nlohmann::json& j) {
  Eigen::VectorXd v(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) v[static_cast<Eigen::Index>(k)] = j[k].get<double>();
  return v;
}

using ::testing::HasSubstr;
using ::testing::Not;

TEST(EvalCommand, JsonHasEveryKeyAndItsDynamicsAreConsistent) {
  // The 12-DOF floating SR at a non-trivial state: M q̈ + n = τ must hold on the output.
  const std::string q = "0.1,0.2,0.3,0,0,0.3826834,0.9238795,0.3,-0.4,0.5,0.2,-0.1,0.7";
  const std::string v = "0.1,-0.2,0.05,0.3,0.1,-0.2,1,0.5,-0.5,0.2,0.1,-0.3";
  const std::string tau = "0,0,0,0,0,0,1,-1,0.5,0.2,0.1,0.05";
  const CommandResult r = runFreefloat("eval " + model("space_robot_spatial.urdf") + " --base floating --q " +
                                       q + " --v " + v + " --tau " + tau + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"nq", "nv", "mass", "com", "joints", "qdd", "M", "nle", "momentum", "energy"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["nq"], 13);
  EXPECT_EQ(j["nv"], 12);
  EXPECT_EQ(j["joints"][0]["name"], "root");
  EXPECT_EQ(j["joints"][0]["type"], "floating");
  EXPECT_EQ(j["joints"][0]["nq"], 7);
  EXPECT_EQ(j["joints"][1]["idx_q"], 7);
  EXPECT_EQ(j["joints"][1]["idx_v"], 6);
  const Eigen::MatrixXd M = matrix(j["M"]);
  EXPECT_LT((M - M.transpose()).norm(), 1e-15 * M.norm());
  const Eigen::VectorXd residual = M * vector(j["qdd"]) + vector(j["nle"]) - vector(j["tau"]);
  EXPECT_LT(residual.norm(), 1e-9 * (1.0 + vector(j["nle"]).norm()));  // 17 printed digits
  EXPECT_EQ(j["momentum"]["linear"].size(), 3U);
  EXPECT_GT(j["energy"]["kinetic"].get<double>(), 0.0);
}

TEST(EvalCommand, GravityOptionAndDefaults) {
  // A fixed-base planar testbed at rest under gravity along −z: the plane is horizontal, so
  // no joint of it feels gravity, and q̈ = 0. Tilting gravity into x moves the x axis.
  CommandResult r = runFreefloat("eval " + model("planar_testbed.urdf") + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(vector(j["qdd"]).norm(), 1e-12);
  EXPECT_EQ(j["gravity"][2], -9.81);
  r = runFreefloat("eval " + model("planar_testbed.urdf") + " --gravity 1,0,-9.81 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_GT(vector(j["qdd"])[0], 0.0);  // rp_x is a prismatic axis along x
}

TEST(EvalCommand, BenchReportsThreeTimings) {
  const CommandResult r =
      runFreefloat("eval " + model("space_robot_planar.urdf") + " --base planar --json --bench");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"aba", "crba", "rnea"}) EXPECT_GT(j["bench_ns"][key].get<double>(), 0.0) << key;
}

TEST(EvalCommand, SummaryListsTheJoints) {
  const CommandResult r = runFreefloat("eval " + model("space_robot_planar.urdf") + " --base planar");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("nq = 8, nv = 8"));
  EXPECT_THAT(r.out, HasSubstr("sr_wheel"));
  EXPECT_THAT(r.out, HasSubstr("planar"));
}

TEST(EvalCommand, AWrongVectorLengthSaysWhatWasExpected) {
  const CommandResult r =
      runFreefloat("eval " + model("space_robot_planar.urdf") + " --base planar --v 1,2,3");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("--v: expected 8 numbers (nv = 8), got 3"));
}

TEST(EvalCommand, ANonNumberIsNamed) {
  const CommandResult r = runFreefloat("eval " + model("space_robot_planar.urdf") + " --tau 1,x,3");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("--tau: 'x' (item 2) is not a finite number"));
}

TEST(EvalCommand, ListsAndNumbersAreStrict) {
  const std::string base = "eval " + model("space_robot_planar.urdf") + " --base planar ";
  // A trailing comma is a missing item, not the end of the list.
  const CommandResult trailing = runFreefloat(base + "--tau 1,2,");
  EXPECT_EQ(trailing.status, 2);
  EXPECT_THAT(trailing.out, HasSubstr("--tau: '' (item 3) is not a finite number"));
  EXPECT_EQ(runFreefloat(base + "--tau 1,,3").status, 2);
  // Decimal only: hexadecimal, inf and nan are not a physical quantity's value.
  for (const char* bad : {"0x10", "inf", "nan", "1e999"}) {
    const CommandResult r = runFreefloat(base + "--tau " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_THAT(r.out, HasSubstr(std::string("'") + bad + "' (item 1) is not a finite number")) << bad;
  }
}

TEST(EvalCommand, AnOverflowIsAnErrorNotAnInfOrNullAnswer) {
  // Finite inputs whose results overflow: the position (centre of mass), then the velocity
  // (momentum, energy: 1e200² is past a double).
  for (const std::string& state :
       {std::string("--q 1e308,0,0,0,0,0,0,0"), std::string("--v 1e200,0,0,0,0,0,0,0")})
    for (const char* json : {"", " --json"}) {
      const CommandResult r =
          runFreefloat("eval " + model("space_robot_planar.urdf") + " --base planar " + state + json);
      EXPECT_EQ(r.status, 1) << state << json << ": " << r.out;
      EXPECT_THAT(r.out, HasSubstr(" is infinite: the state or the model overflowed double arithmetic"))
          << state;
      EXPECT_THAT(r.out, Not(HasSubstr("null")));
      EXPECT_THAT(r.out, Not(HasSubstr("inf ")));
    }
}

TEST(EvalCommand, AnUnknownOptionListsTheKnownOnes) {
  const CommandResult r = runFreefloat("eval " + model("space_robot_planar.urdf") + " --frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("unknown option '--frobnicate'; expected one of --base"));
}

TEST(EvalCommand, ABadBaseAndANonUnitQuaternionAreUsageErrors) {
  CommandResult r = runFreefloat("eval " + model("space_robot_spatial.urdf") + " --base wobbly");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("expected fixed, planar or floating"));
  r = runFreefloat("eval " + model("space_robot_spatial.urdf") +
                   " --base floating --q 0,0,0,0,0,0,2,0,0,0,0,0,0");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("expected a unit quaternion"));
}

TEST(EvalCommand, AMimicGripperHasOneCoordinateAndItsClosedFormDynamics) {
  // Two fingers at ±q about x, each 0.1 kg with its CoM 0.02 m out and 1e-4 kg m² about it:
  // M = 2 (1e-4 + 0.1 · 0.02²) = 2.8e-4, g(q) = ∂(2 m g 0.02 cos q)/∂q = −0.03924 sin q.
  const auto path = std::filesystem::temp_directory_path() / "freefloat_eval_mimic.urdf";
  const std::string finger =
      R"(<inertial><origin xyz="0 0 0.02"/><mass value="0.1"/>)"
      R"(<inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>)";
  std::ofstream(path) << R"(<robot name="gripper"><link name="hand"/>
<joint name="finger1" type="continuous"><parent link="hand"/><child link="f1"/><origin xyz="0 0.02 0.05"/><axis xyz="1 0 0"/></joint>
<link name="f1">)" + finger + R"(</link>
<joint name="finger2" type="continuous"><parent link="hand"/><child link="f2"/><origin xyz="0 -0.02 0.05"/><axis xyz="1 0 0"/>
<mimic joint="finger1" multiplier="-1"/></joint>
<link name="f2">)" + finger + R"(</link></robot>
)";
  CommandResult r = runFreefloat("eval " + path.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("nq = 1, nv = 1"));
  EXPECT_THAT(r.out, HasSubstr("mimic of finger1 (-1 q + 0)"));
  r = runFreefloat("eval " + path.string() + " --q 0.3 --json");
  std::filesystem::remove(path);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["joints"][1]["mimic"]["leader"], "finger1");
  EXPECT_EQ(j["joints"][1]["mimic"]["multiplier"], -1.0);
  EXPECT_EQ(j["joints"][1]["nv"], 0);
  EXPECT_NEAR(matrix(j["M"])(0, 0), 2.8e-4, 1e-18);
  EXPECT_NEAR(vector(j["nle"])[0], -2 * 0.1 * 9.81 * 0.02 * std::sin(0.3), 1e-15);
}

TEST(EvalCommand, TheSummarySaysWhereTheRootsMassGoesAndFitsLongNames) {
  // A real robot's link names run to 30 characters (Talos's gripper_left_motor_double_link).
  const std::string name(32, 'l');
  const auto path = std::filesystem::temp_directory_path() / "freefloat_eval_long_names.urdf";
  const std::string inertial =
      R"(<inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>)";
  std::ofstream(path) << "<robot name=\"r\"><link name=\"base\">" << inertial
                      << "</link><joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\""
                      << name << "\"/></joint><link name=\"" << name << "\">" << inertial
                      << "</link></robot>\n";
  const CommandResult fixed = runFreefloat("eval " + path.string());
  ASSERT_EQ(fixed.status, 0) << fixed.out;
  EXPECT_THAT(fixed.out, HasSubstr("moving mass 0.5 kg (a fixed root link belongs to the world)"));
  EXPECT_THAT(fixed.out, HasSubstr(name + "  0.5"));  // the body's name, then its mass: apart
  const CommandResult floating = runFreefloat("eval " + path.string() + " --base floating");
  ASSERT_EQ(floating.status, 0) << floating.out;
  EXPECT_THAT(floating.out, HasSubstr("moving mass 1 kg, centre of mass"));
  std::filesystem::remove(path);
}

TEST(EvalCommand, RepairOptionsLoadAMasslessArm) {
  const auto path = std::filesystem::temp_directory_path() / "freefloat_eval_massless.urdf";
  std::ofstream(path) << R"(<robot name="r"><link name="base"/>
<joint name="j" type="continuous"><parent link="base"/><child link="arm"/></joint>
<link name="arm"/></robot>
)";
  CommandResult r = runFreefloat("eval " + path.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("UrdfOptions::min_mass"));
  r = runFreefloat("eval " + path.string() + " --min-mass 0.5 --min-inertia 1e-4 --balance-inertia");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("moving mass 0.5 kg"));
  r = runFreefloat("eval " + path.string() + " --min-mass -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("--min-mass: expected one number >= 0, got '-1'"));
  std::filesystem::remove(path);
}

TEST(EvalCommand, AMissingModelFileFailsWithItsPath) {
  const CommandResult r = runFreefloat("eval /nonexistent/robot.urdf");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("/nonexistent/robot.urdf: cannot open file"));
}

TEST(EvalCommand, HelpAndUnknownCommand) {
  EXPECT_EQ(runFreefloat("--help").status, 0);
  EXPECT_THAT(runFreefloat("eval --help").out, HasSubstr("Usage: freefloat eval MODEL.urdf"));
  const CommandResult r = runFreefloat("evaluate x");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("unknown command 'evaluate'"));
}

}  // namespace
