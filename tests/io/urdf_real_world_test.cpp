// URDF patterns of real robots' files (example-robot-data, issue 20) and very large trees: each
// small file below reproduces one pattern and checks the physics of the model it gives (merged
// masses, centres of mass, inertias), the explicit repairs of impossible bodies, and the
// messages of what stays refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <filesystem>

#include <algorithm>
#include <sstream>
#include <string>

#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/io/urdf_writer.hpp"

// Its own namespace: the io_tests unity build joins this file with urdf_loader_test.cpp, whose
// helpers (robot, link, joint, loadError) have the same names and other signatures.
namespace freefloat::real_world_test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSource = "real.urdf";

class UrdfRealWorld : public ::testing::Test {
 protected:
  void SetUp() override { ::testing::internal::CaptureStderr(); }
  void TearDown() override { EXPECT_EQ(::testing::internal::GetCapturedStderr(), ""); }
};

std::string loadError(const std::string& xml, const UrdfOptions& options = {}) {
  try {
    (void)loadUrdfString(xml, options, kSource);
  } catch (const UrdfError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a UrdfError for:\n" << xml.substr(0, 2000);
  return "";
}

int lineOf(const std::string& xml, const std::string& marker) {
  const auto pos = xml.find(marker);
  EXPECT_NE(pos, std::string::npos) << marker;
  if (pos == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

std::string robot(const std::string& body) { return "<robot name=\"r\">\n" + body + "</robot>\n"; }

/// A link with an <inertial>: mass, CoM xyz and the six inertia numbers "ixx iyy izz ixy ixz iyz".
std::string link(const std::string& name, const std::string& mass, const std::string& com = "0 0 0",
                 const std::string& inertia = "0.01 0.01 0.01 0 0 0") {
  std::istringstream in(inertia);
  std::string ixx, iyy, izz, ixy, ixz, iyz;
  in >> ixx >> iyy >> izz >> ixy >> ixz >> iyz;
  return "  <link name=\"" + name + "\">\n    <inertial><origin xyz=\"" + com + "\"/><mass value=\"" + mass +
         "\"/><inertia ixx=\"" + ixx + "\" iyy=\"" + iyy + "\" izz=\"" + izz + "\" ixy=\"" + ixy +
         "\" ixz=\"" + ixz + "\" iyz=\"" + iyz + "\"/></inertial>\n  </link>\n";
}

std::string bareLink(const std::string& name) { return "  <link name=\"" + name + "\"/>\n"; }

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + extra + "</joint>\n";
}

const std::string kAxisZ = R"(<axis xyz="0 0 1"/>)";

Matrix3 steiner(double m, const Vector3& c) {
  return m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
}

// ---- (a) zero-mass inertials on welded links and on the fixed root ----------------------------

TEST_F(UrdfRealWorld, AZeroMassInertialOnAWeldedLinkOrTheFixedRootLoads) {
  // As in many ROS files: a massless base_link, a massless "base" frame welded to it, a
  // massless tool0 at the end; the arm's body is unchanged by them.
  const std::string xml =
      robot(link("base_link", "0", "0 0 0", "0 0 0 0 0 0") +
            joint("base_weld", "fixed", "base_link", "base") + link("base", "0", "0 0 0", "0 0 0 0 0 0") +
            joint("shoulder", "continuous", "base_link", "arm", kAxisZ) + link("arm", "2", "0.1 0 0") +
            joint("tool_weld", "fixed", "arm", "tool0") + link("tool0", "0", "0 0 0", "0 0 0 0 0 0"));
  const Model model = loadUrdfString(xml, {}, kSource);
  ASSERT_EQ(model.nv(), 1);
  const Inertia& arm = model.inertia(model.bodyId("arm").value());
  EXPECT_DOUBLE_EQ(arm.mass, 2.0);
  EXPECT_TRUE(arm.centerOfMass().isApprox(Vector3(0.1, 0, 0), 1e-15));
  EXPECT_TRUE(arm.rotationalAboutCenterOfMass().isApprox(0.01 * Matrix3::Identity(), 1e-14));
  for (const char* frame : {"base_link", "base", "tool0"})
    EXPECT_TRUE(model.frameId(frame).has_value()) << frame;
}

TEST_F(UrdfRealWorld, AMassiveLinkWeldedToAMasslessFloatingBaseGivesTheBaseItsMass) {
  // Talos style: a massless base_link under a floating base, carried by a welded torso.
  const std::string xml =
      robot(link("base_link", "0", "0 0 0", "0 0 0 0 0 0") +
            joint("torso_weld", "fixed", "base_link", "torso", R"(<origin xyz="0 0 0.2"/>)") +
            link("torso", "10", "0 0 0.1", "0.2 0.3 0.4 0 0 0"));
  const Model model = loadUrdfString(xml, {.root = RootJoint::FreeFlyer}, kSource);
  ASSERT_EQ(model.nv(), 6);
  const Inertia& base = model.inertia(1);
  EXPECT_DOUBLE_EQ(base.mass, 10.0);
  EXPECT_TRUE(base.centerOfMass().isApprox(Vector3(0, 0, 0.3), 1e-15));
  EXPECT_TRUE(base.rotationalAboutCenterOfMass().isApprox(Vector3(0.2, 0.3, 0.4).asDiagonal().toDenseMatrix(),
                                                          1e-13));
}

// ---- (b) point masses on welded links -----------------------------------------------------------

TEST_F(UrdfRealWorld, APointMassOnAWeldedLinkMergesIntoItsBody) {
  // A sensor or a gripper's dummy mass: mass, no inertia.
  const std::string xml =
      robot(bareLink("base") + joint("j", "continuous", "base", "arm", kAxisZ) + link("arm", "1", "0.1 0 0") +
            joint("sensor_weld", "fixed", "arm", "sensor", R"(<origin xyz="0.3 0 0"/>)") +
            link("sensor", "0.5", "0 0 0", "0 0 0 0 0 0"));
  const Model model = loadUrdfString(xml, {}, kSource);
  const Inertia& arm = model.inertia(1);
  EXPECT_DOUBLE_EQ(arm.mass, 1.5);
  const Vector3 com((1.0 * 0.1 + 0.5 * 0.3) / 1.5, 0, 0);
  EXPECT_TRUE(arm.centerOfMass().isApprox(com, 1e-15));
  // About the arm frame's origin: the arm's own inertia shifted, plus the point mass's m r².
  const Matrix3 expected =
      0.01 * Matrix3::Identity() + steiner(1.0, Vector3(0.1, 0, 0)) + steiner(0.5, Vector3(0.3, 0, 0));
  EXPECT_TRUE(arm.rotational.isApprox(expected, 1e-14));
}

// ---- (c) dummy inertias on welded links, checked on the merged body -----------------------------

TEST_F(UrdfRealWorld, SingularDummyInertiasOnWeldedLinksAreCheckedOnTheMergedBody) {
  // Six entries of 1e-6 (a rank-one, triangle-violating tensor) on the fixed root and on a
  // link welded to a moving body: the root belongs to the world, the arm's merged body is physical.
  const std::string dummy = "1e-6 1e-6 1e-6 1e-6 1e-6 1e-6";
  const std::string xml =
      robot(link("base", "1e-3", "0 0 0", dummy) + joint("j", "continuous", "base", "arm", kAxisZ) +
            link("arm", "1", "0 0 0") + joint("weld", "fixed", "arm", "flange") +
            link("flange", "1e-3", "0 0 0", dummy));
  const Model model = loadUrdfString(xml, {}, kSource);
  const Inertia& arm = model.inertia(1);
  EXPECT_DOUBLE_EQ(arm.mass, 1.001);
  Matrix3 expected = 0.01 * Matrix3::Identity();
  expected += 1e-6 * Matrix3::Ones();
  EXPECT_TRUE(arm.rotational.isApprox(expected, 1e-14));

  // The same tensor on the moving body itself is refused, naming the repair.
  const std::string alone = robot(bareLink("base") + joint("j", "continuous", "base", "arm", kAxisZ) +
                                  link("arm", "1", "0 0 0", dummy));
  EXPECT_THAT(
      loadError(alone),
      HasSubstr("real.urdf:" + std::to_string(lineOf(alone, "<link name=\"arm\"") + 1) +
                ": <link 'arm'>: the body of link 'arm' has an inertia about its centre of mass that is "
                "not positive definite (principal moments "));
  EXPECT_THAT(loadError(alone),
              HasSubstr("but joint 'j' (line 3) moves it; expected every principal moment > 0 "
                        "(or UrdfOptions::min_inertia, the least principal moment a moving body "
                        "gets)"));
}

// ---- (d) <limit> without lower and upper ----------------------------------------------------

TEST_F(UrdfRealWorld, ALimitWithoutLowerAndUpperTakesUrdfsDefaultsOfZero) {
  const std::string xml =
      robot(bareLink("base") + joint("j", "revolute", "base", "arm", R"(<limit effort="10" velocity="2"/>)") +
            link("arm", "1"));
  const Model model = loadUrdfString(xml, {}, kSource);
  const JointLimits& limits = model.joint(1).limits;
  EXPECT_EQ(limits.lower, 0.0);
  EXPECT_EQ(limits.upper, 0.0);
  EXPECT_EQ(limits.effort, 10.0);
  EXPECT_EQ(limits.velocity, 2.0);

  const std::string lower_only =
      robot(bareLink("base") +
            joint("j", "revolute", "base", "arm", R"(<limit lower="0.5" effort="10" velocity="2"/>)") +
            link("arm", "1"));
  EXPECT_THAT(loadError(lower_only),
              HasSubstr("real.urdf:3: <joint 'j'>: lower limit 0.5 is above upper limit 0 "
                        "(URDF's default for a missing one is 0); expected lower <= upper"));
}

// ---- (e) a root link named world -------------------------------------------------------------

const std::string kOnWorld = robot(
    bareLink("world") + joint("world_joint", "fixed", "world", "base_link", R"(<origin xyz="0 0 0.5"/>)") +
    link("base_link", "3", "0 0 0.1") + joint("j", "continuous", "base_link", "arm", kAxisZ) +
    link("arm", "1"));

TEST_F(UrdfRealWorld, ARootLinkNamedWorldIsTheWorldUnderAFixedBase) {
  const Model model = loadUrdfString(kOnWorld, {}, kSource);
  EXPECT_EQ(model.nv(), 1);
  EXPECT_EQ(model.nbodies(), 2);
  EXPECT_EQ(model.frameId("world"), 0);  // the world's own frame, not a second one
  EXPECT_EQ(model.frames()[model.frameId("base_link").value()].body, 0);
  EXPECT_TRUE(
      model.frames()[model.frameId("base_link").value()].placement.translation.isApprox(Vector3(0, 0, 0.5)));
  EXPECT_TRUE(model.joint(1).placement.translation.isApprox(Vector3(0, 0, 0.5)));
}

TEST_F(UrdfRealWorld, UnderAMovingBaseTheLinkWeldedToWorldIsTheBase) {
  for (const RootJoint root : {RootJoint::Planar, RootJoint::FreeFlyer}) {
    const Model model = loadUrdfString(kOnWorld, {.root = root}, kSource);
    EXPECT_EQ(model.nv(), (root == RootJoint::Planar ? 3 : 6) + 1);
    ASSERT_EQ(model.nbodies(), 3);
    EXPECT_EQ(model.bodyName(1), "base_link");  // no body called "world"
    EXPECT_EQ(model.joint(1).name, "root");
    EXPECT_DOUBLE_EQ(model.inertia(1).mass, 3.0);
    // The root joint starts where the file's fixed joint puts the base.
    EXPECT_TRUE(model.joint(1).placement.translation.isApprox(Vector3(0, 0, 0.5)));
    EXPECT_FALSE(model.bodyId("world").value_or(0) > 0);
  }
}

TEST_F(UrdfRealWorld, AModelFromAWorldRootSurvivesExport) {
  // With the identity on world's fixed joint, export and load give the same bodies and frames.
  const std::string xml = robot(bareLink("world") + joint("world_joint", "fixed", "world", "base_link") +
                                link("base_link", "3", "0 0 0.1") +
                                joint("j", "continuous", "base_link", "arm", kAxisZ) + link("arm", "1"));
  for (const RootJoint root : {RootJoint::Fixed, RootJoint::FreeFlyer}) {
    const Model model = loadUrdfString(xml, {.root = root}, kSource);
    const Model again = loadUrdfString(toUrdf(model), {.root = urdfRootJoint(model)}, kSource);
    ASSERT_EQ(again.nbodies(), model.nbodies());
    EXPECT_EQ(again.nv(), model.nv());
    EXPECT_DOUBLE_EQ(again.totalMass(), model.totalMass());
    for (const char* frame : {"base_link", "arm"}) EXPECT_TRUE(again.frameId(frame).has_value()) << frame;
  }
}

TEST_F(UrdfRealWorld, AWorldRootThatAMovingBaseCannotUseIsRefused) {
  const std::string xml =
      robot(bareLink("world") + joint("j", "continuous", "world", "arm", kAxisZ) + link("arm", "1"));
  EXPECT_EQ(loadUrdfString(xml, {}, kSource).nv(), 1);  // fixed: a joint on the world
  EXPECT_THAT(
      loadError(xml, {.root = RootJoint::FreeFlyer}),
      HasSubstr("real.urdf:2: <link 'world'>: is the world (a root link named 'world' is URDF's name "
                "for it), which the floating base joint cannot move, and it has child joint 'j' "
                "(continuous); expected exactly one fixed joint from 'world' to the robot's base link, "
                "which the floating root joint then moves (or --base fixed)"));
}

// ---- (f) mimic joints ------------------------------------------------------------------------

TEST_F(UrdfRealWorld, MassesInertiasAndOffsetsPastAPhysicalRangeAreErrorsNotNaN) {
  // Finite numbers whose products overflow in the dynamics (m r², ½ vᵀ M v): refused at their line.
  const std::string xml = robot(link("base", "1e308") + link("arm", "1", "1e300 0 0", "1e13 1 1 0 0 0") +
                                joint("j", "continuous", "base", "arm", kAxisZ));
  const std::string e = loadError(xml, {.root = RootJoint::FreeFlyer});
  EXPECT_THAT(e, HasSubstr(kSource + ":" + std::to_string(lineOf(xml, "mass value=\"1e308\"")) +
                           ": <link 'base'>: mass 1e308 is past 1e+09 (a physical range"));
  EXPECT_THAT(e, HasSubstr("origin xyz '1e300 0 0' is past 1e+06"));
  EXPECT_THAT(e, HasSubstr("ixx 1e13 is past 1e+12"));
  // At the ranges' edge, a (very) large body still loads.
  EXPECT_NO_THROW((void)loadUrdfString(robot(link("base", "1e9", "1e6 0 0", "1e12 1e12 1e12 0 0 0")),
                                       {.root = RootJoint::FreeFlyer}, kSource));
}

TEST_F(UrdfRealWorld, AGripperWithMimicFingersLoadsWithOneCoordinate) {
  // Panda's and Robotiq's pattern: one finger driven, the other <mimic> of it on a sibling
  // branch (tests/io/urdf_mimic_test.cpp has the rest: chains, errors, round trips).
  const std::string xml =
      robot(bareLink("hand") +
            joint("finger1", "prismatic", "hand", "f1",
                  kAxisZ + R"(<limit lower="0" upper="0.04" effort="20" velocity="0.2"/>)") +
            link("f1", "0.1") +
            joint("finger2", "prismatic", "hand", "f2",
                  R"(<axis xyz="0 0 -1"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/>)"
                  R"(<mimic joint="finger1"/>)") +
            link("f2", "0.1"));
  const Model model = loadUrdfString(xml, {}, kSource);
  EXPECT_EQ(model.nq(), 1);
  const Joint& f2 = model.joint(*model.jointId("finger2"));
  ASSERT_TRUE(f2.isMimic());
  EXPECT_EQ(f2.mimic->leader, *model.jointId("finger1"));
  EXPECT_EQ(f2.mimic->multiplier, 1.0);  // URDF's defaults
  EXPECT_EQ(f2.mimic->offset, 0.0);
}

// ---- (g) physically impossible moving bodies: errors, or repaired on request ----------------

TEST_F(UrdfRealWorld, AMasslessMovingBodyIsAnErrorUnlessGivenAMinimumMass) {
  const std::string xml =
      robot(bareLink("base") + joint("j", "continuous", "base", "arm", kAxisZ) + link("arm", "0", "0.1 0 0") +
            joint("weld", "fixed", "arm", "tip") + bareLink("tip"));
  EXPECT_THAT(loadError(xml),
              HasSubstr("real.urdf:5: <link 'arm'>: the body of link 'arm' (with the welded link "
                        "'tip') has no mass, but joint 'j' (line 3) moves it; expected a mass > 0 kg "
                        "in the <inertial> of this link or of a link welded to it (or "
                        "UrdfOptions::min_mass, the least mass a moving body gets)"));
  const Model model = loadUrdfString(xml, {.min_mass = 1e-3}, kSource);
  const Inertia& arm = model.inertia(1);
  EXPECT_DOUBLE_EQ(arm.mass, 1e-3);
  // Massless, its CoM was undefined: the minimum mass sits at the body origin; the inertia stays.
  EXPECT_TRUE(arm.centerOfMass().isZero());
  EXPECT_TRUE(arm.rotationalAboutCenterOfMass().isApprox(0.01 * Matrix3::Identity(), 1e-14));
}

TEST_F(UrdfRealWorld, APointMassMovingBodyIsAnErrorUnlessGivenAMinimumInertia) {
  const std::string xml = robot(bareLink("base") + joint("j", "continuous", "base", "arm", kAxisZ) +
                                link("arm", "2", "0.1 0 0", "0 0 0 0 0 0"));
  EXPECT_THAT(
      loadError(xml),
      HasSubstr("<link 'arm'>: the body of link 'arm' has an inertia about its centre of mass that is not "
                "positive definite (principal moments 0, 0, 0 kg m^2)"));
  const Model model = loadUrdfString(xml, {.min_inertia = 1e-5}, kSource);
  const Inertia& arm = model.inertia(1);
  EXPECT_DOUBLE_EQ(arm.mass, 2.0);
  EXPECT_TRUE(arm.centerOfMass().isApprox(Vector3(0.1, 0, 0), 1e-15));
  EXPECT_TRUE(arm.rotationalAboutCenterOfMass().isApprox(1e-5 * Matrix3::Identity(), 1e-12));

  // A thin rod along x keeps its axes: only the zero moment about x is raised.
  const std::string rod = robot(bareLink("base") + joint("j", "continuous", "base", "arm", kAxisZ) +
                                link("arm", "2", "0 0 0", "0 0.01 0.01 0 0 0"));
  const Model repaired = loadUrdfString(rod, {.min_inertia = 0.005}, kSource);
  EXPECT_TRUE(repaired.inertia(1).rotational.isApprox(Vector3(0.005, 0.01, 0.01).asDiagonal().toDenseMatrix(),
                                                      1e-14));
}

TEST_F(UrdfRealWorld, ATriangleViolatingBodyIsAnErrorUnlessBalanced) {
  const std::string xml = robot(bareLink("base") + joint("j", "continuous", "base", "arm", kAxisZ) +
                                link("arm", "1", "0 0 0", "0.1 0.1 1 0 0 0"));
  EXPECT_THAT(
      loadError(xml),
      HasSubstr("real.urdf:5: <link 'arm'>: the body of link 'arm' has principal moments 0.1, 0.1, 1 kg m^2 "
                "about its centre of mass that violate the triangle inequality (1 > 0.1 + 0.1); expected "
                "each principal moment <= the sum of the other two (or UrdfOptions::balance_inertia, "
                "which replaces such moments by their mean)"));
  const Model model = loadUrdfString(xml, {.balance_inertia = true}, kSource);
  EXPECT_TRUE(model.inertia(1).rotationalAboutCenterOfMass().isApprox(0.4 * Matrix3::Identity(), 1e-14));

  // A valid body is left exactly as the file gives it, whatever the options.
  const std::string valid = robot(bareLink("base") + joint("j", "continuous", "base", "arm", kAxisZ) +
                                  link("arm", "1", "0.1 0.2 0", "0.1 0.2 0.25 0.01 0 0"));
  const Model plain = loadUrdfString(valid, {}, kSource);
  const Model options =
      loadUrdfString(valid, {.min_mass = 1e-6, .min_inertia = 1e-9, .balance_inertia = true}, kSource);
  EXPECT_EQ(plain.inertia(1).rotational, options.inertia(1).rotational);
  EXPECT_EQ(plain.inertia(1).first_moment, options.inertia(1).first_moment);
}

TEST_F(UrdfRealWorld, EveryImpossibleBodyIsReportedTogether) {
  const std::string xml =
      robot(bareLink("base") + joint("j1", "continuous", "base", "a", kAxisZ) + link("a", "0") +
            joint("j2", "continuous", "a", "b", kAxisZ) + link("b", "1", "0 0 0", "0.1 0.1 1 0 0 0"));
  const std::string message = loadError(xml);
  EXPECT_THAT(message, HasSubstr("<link 'a'>: the body of link 'a' has no mass"));
  EXPECT_THAT(message, HasSubstr("\nreal.urdf:9: <link 'b'>: the body of link 'b' has principal moments"));
}

TEST_F(UrdfRealWorld, NegativeRepairOptionsAreRefused) {
  const std::string xml = robot(link("base", "1"));
  EXPECT_THAT(loadError(xml, {.min_mass = -1.0}),
              HasSubstr("real.urdf: UrdfOptions::min_mass is -1; expected a finite value >= 0"));
}

// ---- (h) the error cap hides no kind of error --------------------------------------------------

TEST_F(UrdfRealWorld, TheErrorCapStillShowsTheFirstErrorOfEveryKind) {
  std::string body = bareLink("base");
  for (int i = 0; i < 30; ++i) {
    const std::string n = std::to_string(i);
    body += joint("j" + n, "continuous", "base", "a" + n, R"(<dynamics damping="-1"/>)") + link("a" + n, "1");
  }
  body += joint("bad", "continuous", "base", "ghost");
  const std::string xml = robot(body);
  const std::string message = loadError(xml);
  EXPECT_THAT(message, HasSubstr("<joint 'j0'>: damping -1 is negative"));
  EXPECT_THAT(message, Not(HasSubstr("<joint 'j25'>")));
  EXPECT_THAT(message, HasSubstr("<joint 'bad'>: child link 'ghost' does not exist"));
  EXPECT_THAT(message, HasSubstr("real.urdf: ... and 10 more errors of the kinds above"));
}

// ---- item 1: very large trees ----------------------------------------------------------------

/// A chain of n links of 1 kg, CoM 0.05 m along each link's x, 0.1 m apart, on revolute joints
/// (or fixed ones): generated here, so no large file is committed.
std::string chain(int n, const std::string& type) {
  std::string xml = "<robot name=\"chain\">\n";
  xml.reserve(static_cast<std::size_t>(n) * 400);
  const std::string inertial =
      R"(<inertial><origin xyz="0.05 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>)";
  for (int i = 0; i < n; ++i) {
    const std::string me = std::to_string(i);
    if (i > 0)
      xml +=
          "<joint name=\"j" + me + "\" type=\"" + type + "\"><parent link=\"l" + std::to_string(i - 1) +
          "\"/><child link=\"l" + me +
          R"("/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)" +
          "\n";
    xml += "<link name=\"l" + me + "\">" + inertial + "</link>\n";
  }
  return xml + "</robot>\n";
}

TEST_F(UrdfRealWorld, ATwentyThousandLinkChainLoadsWithItsMassAndCentreOfMass) {
  constexpr int kLinks = 20'000;
  const Model model = loadUrdfString(chain(kLinks, "revolute"), {.root = RootJoint::FreeFlyer}, kSource);
  ASSERT_EQ(model.nv(), 6 + kLinks - 1);
  EXPECT_DOUBLE_EQ(model.totalMass(), kLinks);
  EXPECT_EQ(model.frameId("l19999"), kLinks);  // world, then one frame per link in order
  // Straight at q = 0 (identity root): body i's origin at 0.1 i along x, its CoM 0.05 further.
  double x_world = 0.0, moment = 0.0;
  for (int i = 1; i < model.nbodies(); ++i) {
    ASSERT_EQ(model.parent(i), i - 1);
    x_world += model.joint(i).placement.translation.x();
    moment += model.inertia(i).mass * (x_world + model.inertia(i).centerOfMass().x());
  }
  EXPECT_NEAR(moment / model.totalMass(), 0.1 * (kLinks - 1) / 2.0 + 0.05, 1e-9);
}

TEST_F(UrdfRealWorld, ATwentyThousandLinkWeldedChainMergesIntoOneBody) {
  constexpr int kLinks = 20'000;
  const Model model = loadUrdfString(chain(kLinks, "fixed"), {.root = RootJoint::FreeFlyer}, kSource);
  ASSERT_EQ(model.nbodies(), 2);
  EXPECT_DOUBLE_EQ(model.inertia(1).mass, kLinks);
  EXPECT_NEAR(model.inertia(1).centerOfMass().x(), 0.1 * (kLinks - 1) / 2.0 + 0.05, 1e-9);
  EXPECT_EQ(model.frames().size(), static_cast<std::size_t>(kLinks) + 1);
}

TEST_F(UrdfRealWorld, AFileAboveTheLinkLimitIsRefusedWithTheLimit) {
  std::string xml = "<robot name=\"huge\">\n";
  for (int i = 0; i <= kMaxUrdfLinks; ++i) xml += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  xml += "</robot>\n";
  EXPECT_EQ(loadError(xml),
            "real.urdf:1: <robot 'huge'>: has 100001 links and 0 joints, more than freefloat's "
            "limit of 100000; expected at most 100000 links (kMaxUrdfLinks)");
}

TEST_F(UrdfRealWorld, AFileAboveTheSizeLimitIsRefusedBeforeItIsRead) {
  // A sparse file: 300 MiB long, no disk used; the loader must not read (or allocate) it.
  const std::filesystem::path big = std::filesystem::temp_directory_path() / "freefloat_too_big.urdf";
  { std::ofstream(big) << "<robot name=\"big\">"; }
  std::filesystem::resize_file(big, 300U << 20U);
  try {
    (void)loadUrdf(big.string());
    ADD_FAILURE() << "no error";
  } catch (const UrdfError& e) {
    EXPECT_EQ(std::string(e.what()),
              big.string() + ": is 300 MiB; expected a URDF of at most 256 MiB (kMaxUrdfBytes)");
  }
  std::filesystem::remove(big);
}

}  // namespace
}  // namespace freefloat::real_world_test
