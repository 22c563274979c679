// URDF import: a hand-checked arm (tree order, merged inertias, limits, drives, frames and
// forward kinematics), the root options, every rejected input with its message checked word
// for word (file, line, element, problem, expectation), and the shipped models.
#include "freefloat/io/urdf_loader.hpp"
#include "io/shipped_models.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <tuple>

#include "freefloat/multibody/data.hpp"
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
// Values below pass through text and a quaternion: a few ulps of 1.
constexpr double kTight = 1e-12;

const std::string kSource = "test.urdf";

/// Every test: a load prints nothing (urdfdom's console output is captured), so an
/// unexpected warning fails the test.
class UrdfLoader : public ::testing::Test {
 protected:
  void SetUp() override { ::testing::internal::CaptureStderr(); }
  void TearDown() override { EXPECT_EQ(::testing::internal::GetCapturedStderr(), ""); }
};

/// The what() of the UrdfError that loading `xml` throws.
std::string loadError(const std::string& xml, const UrdfOptions& options = {}) {
  try {
    (void)loadUrdfString(xml, options, kSource);
  } catch (const UrdfError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a UrdfError for:\n" << xml;
  return "";
}

/// The line of `xml` holding `marker` (the first after `after`), so tests do not count lines.
int lineOf(const std::string& xml, const std::string& marker, const std::string& after = "") {
  const auto pos = xml.find(marker, after.empty() ? 0 : xml.find(after));
  EXPECT_NE(pos, std::string::npos) << "marker " << marker;
  if (pos == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

/// "test.urdf:LINE: " for that line.
std::string at(const std::string& xml, const std::string& marker, const std::string& after = "") {
  return kSource + ":" + std::to_string(lineOf(xml, marker, after)) + ": ";
}

std::string robot(const std::string& body) {
  return "<robot name=\"r\" xmlns:freefloat=\"urn:freefloat\">\n" + body + "</robot>\n";
}

const std::string kInertial =
    "<inertial><mass value=\"1\"/>"
    "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>";

std::string link(const std::string& name) {
  return "  <link name=\"" + name + "\">" + kInertial + "</link>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n" + (extra.empty() ? "" : "    " + extra + "\n") +
         "  </joint>\n";
}

/// A link whose inertial has the given <mass> and <inertia> elements.
std::string linkWith(const std::string& name, const std::string& mass, const std::string& inertia) {
  return "  <link name=\"" + name + "\">\n    <inertial>\n      " + mass + "\n      " + inertia +
         "\n    </inertial>\n  </link>\n";
}

const std::string kUnitInertia = R"(<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>)";

/// A base and one arm on a continuous joint, with `arm` giving the arm link.
std::string baseAnd(const std::string& arm, const std::string& joint_extra = "") {
  return robot(link("base") + joint("j", "continuous", "base", "arm", joint_extra) + arm);
}

// ---- a valid arm, checked by hand ------------------------------------------------------------

// base ─shoulder (continuous z)→ upper_arm ─slide (prismatic x)→ forearm ═tool_weld═ tool
const std::string kArm = R"(<?xml version="1.0"?>
<robot name="two_link_arm" xmlns:freefloat="urn:freefloat">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="5"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit effort="5" velocity="3"/>
    <dynamics damping="0.1" friction="0.2"/>
    <freefloat:rotor inertia="1e-5" gear_ratio="100"/>
    <freefloat:armature value="0.01"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2 0.01 0" rpy="0.1 0.2 0.3"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0" izz="0.025"/>
    </inertial>
    <visual><geometry><box size="0.4 0.05 0.05"/></geometry></visual>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="2 0 0"/>
    <limit lower="-0.05" upper="0.15" effort="100" velocity="0.5"/>
    <freefloat:compliance stiffness="1000" damping="5" rest="0.01"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="tool_weld" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/>
    </inertial>
  </link>
</robot>
)";

Matrix3 rotX(double a) { return Eigen::AngleAxisd(a, Vector3::UnitX()).toRotationMatrix(); }
Matrix3 rotY(double a) { return Eigen::AngleAxisd(a, Vector3::UnitY()).toRotationMatrix(); }
Matrix3 rotZ(double a) { return Eigen::AngleAxisd(a, Vector3::UnitZ()).toRotationMatrix(); }

/// Inertia about a frame's origin of a body with mass m, CoM c and Ī_c about the CoM (Steiner).
Matrix3 aboutOrigin(double m, const Vector3& c, const Matrix3& I_c) {
  return I_c + m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
}

TEST_F(UrdfLoader, ArmHasJointsInFileOrderWithTheirDrivesAndLimits) {
  const Model model = loadUrdfString(kArm, {}, kSource);
  EXPECT_EQ(model.name(), "two_link_arm");
  EXPECT_EQ(model.nq(), 2);
  EXPECT_EQ(model.nv(), 2);
  ASSERT_EQ(model.njoints(), 2);  // the base is welded to the world, the tool to the forearm

  const int upper = model.bodyId("upper_arm").value();
  const int fore = model.bodyId("forearm").value();
  const Joint& shoulder = model.joint(upper);
  const Joint& slide = model.joint(fore);
  EXPECT_EQ(shoulder.name, "shoulder");
  EXPECT_EQ(shoulder.type, JointType::Revolute);
  EXPECT_EQ(shoulder.parent, 0);
  EXPECT_EQ(shoulder.idx_v, 0);
  EXPECT_EQ(slide.name, "slide");
  EXPECT_EQ(slide.type, JointType::Prismatic);
  EXPECT_EQ(slide.parent, upper);
  EXPECT_EQ(slide.idx_v, 1);
  EXPECT_EQ(model.jointId("slide"), fore);
  EXPECT_TRUE(slide.axis.isApprox(Vector3::UnitX(), kTight));  // "2 0 0", normalised

  // continuous: no position limits, but the effort and velocity limits stay
  EXPECT_EQ(shoulder.limits.lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(shoulder.limits.upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(shoulder.limits.effort, 5.0);
  EXPECT_EQ(shoulder.limits.velocity, 3.0);
  EXPECT_EQ(slide.limits.lower, -0.05);
  EXPECT_EQ(slide.limits.upper, 0.15);
  EXPECT_EQ(slide.limits.effort, 100.0);
  EXPECT_EQ(slide.limits.velocity, 0.5);

  EXPECT_EQ(shoulder.viscous_friction, 0.1);
  EXPECT_EQ(shoulder.coulomb_friction, 0.2);
  EXPECT_EQ(shoulder.rotor_inertia, 1e-5);
  EXPECT_EQ(shoulder.gear_ratio, 100.0);
  EXPECT_EQ(shoulder.armature, 0.01);
  EXPECT_FALSE(shoulder.compliance.has_value());
  EXPECT_EQ(slide.viscous_friction, 0.0);
  EXPECT_EQ(slide.rotor_inertia, 0.0);
  EXPECT_EQ(slide.gear_ratio, 1.0);
  ASSERT_TRUE(slide.compliance.has_value());
  EXPECT_EQ(slide.compliance->stiffness, 1000.0);
  EXPECT_EQ(slide.compliance->damping, 5.0);
  EXPECT_EQ(slide.compliance->rest, 0.01);
  EXPECT_TRUE(model.hasRotors());
}

TEST_F(UrdfLoader, ArmInertiasFollowTheInertialFramesAndMergeTheWeldedTool) {
  const Model model = loadUrdfString(kArm, {}, kSource);

  // upper_arm: CoM frame at (0.2, 0.01, 0) turned by rpy (0.1, 0.2, 0.3) = Rz Ry Rx.
  const Inertia& upper = model.inertia(model.bodyId("upper_arm").value());
  Matrix3 I_upper;
  I_upper << 0.01, 0.001, 0.0, 0.001, 0.02, 0.0, 0.0, 0.0, 0.025;
  const Matrix3 R = rotZ(0.3) * rotY(0.2) * rotX(0.1);
  EXPECT_EQ(upper.mass, 2.0);
  EXPECT_TRUE(upper.centerOfMass().isApprox(Vector3(0.2, 0.01, 0.0), kTight));
  EXPECT_TRUE(upper.rotationalAboutCenterOfMass().isApprox(R * I_upper * R.transpose(), 1e-10));

  // forearm + tool: the tool's CoM sits at (0.3, 0, 0) + Rz(90°) (0.05, 0, 0) = (0.3, 0.05, 0).
  const Inertia& fore = model.inertia(model.bodyId("forearm").value());
  EXPECT_DOUBLE_EQ(fore.mass, 1.5);
  const Vector3 c_fore(0.15, 0.0, 0.0), c_tool(0.3, 0.05, 0.0);
  EXPECT_TRUE(fore.centerOfMass().isApprox((1.0 * c_fore + 0.5 * c_tool) / 1.5, kTight));
  const Matrix3 I_expected =
      aboutOrigin(1.0, c_fore, Vector3(0.001, 0.004, 0.004).asDiagonal().toDenseMatrix()) +
      aboutOrigin(0.5, c_tool, 1e-4 * Matrix3::Identity());
  EXPECT_TRUE(fore.rotational.isApprox(I_expected, kTight));

  // The base's 5 kg is welded to the world, so it moves with nothing.
  EXPECT_DOUBLE_EQ(model.totalMass(), 3.5);
}

TEST_F(UrdfLoader, ArmFramesAndPlacementsMatchAHandComputation) {
  const Model model = loadUrdfString(kArm, {}, kSource);
  for (const char* name : {"world", "base", "upper_arm", "forearm", "tool"})
    EXPECT_TRUE(model.frameId(name).has_value()) << name;
  EXPECT_FALSE(model.bodyId("tool").has_value());
  EXPECT_FALSE(model.bodyId("base").has_value());
  const Frame& base = model.frames()[model.frameId("base").value()];
  EXPECT_EQ(base.body, 0);
  EXPECT_TRUE(base.placement.isApprox(Transform::Identity()));
  const Frame& tool = model.frames()[model.frameId("tool").value()];
  const int fore = model.bodyId("forearm").value();
  EXPECT_EQ(tool.body, fore);
  EXPECT_TRUE(tool.placement.isApprox(Transform(rotZ(kPi / 2), Vector3(0.3, 0.0, 0.0)), kTight));

  // q = (π/2, 0.1): the shoulder's 90° origin yaw plus 90° of q turn the upper arm by π about z,
  // at (0, 0, 0.1). The slide's frame, 0.4 along the upper arm's x and rolled 90°, is at
  // (−0.4, 0, 0.1) with axes R = Rz(π) Rx(90°) = [−x, z, y]; 0.1 along its x gives the forearm
  // (−0.5, 0, 0.1); the tool is 0.3 further along it and turned 90° about its z.
  Data data(model);
  VectorX q(2);
  q << kPi / 2, 0.1;
  forwardKinematics(model, data, q);
  Matrix3 R_fore;
  R_fore << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  Matrix3 R_tool;
  R_tool << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  const Transform X_upper(rotZ(kPi), Vector3(0.0, 0.0, 0.1));
  EXPECT_TRUE(data.X_world[model.bodyId("upper_arm").value()].isApprox(X_upper, kTight));
  EXPECT_TRUE(data.X_world[fore].isApprox(Transform(R_fore, Vector3(-0.5, 0.0, 0.1)), kTight));
  EXPECT_TRUE((data.X_world[tool.body] * tool.placement)
                  .isApprox(Transform(R_tool, Vector3(-0.8, 0.0, 0.1)), kTight));
}

TEST_F(UrdfLoader, PlanarRootAddsXYPsiNamedRootOnTheRootLink) {
  const Model model = loadUrdfString(kArm, {.root = RootJoint::Planar}, kSource);
  EXPECT_EQ(model.nq(), 3 + 2);
  EXPECT_EQ(model.nv(), 3 + 2);
  EXPECT_EQ(model.joint(1).name, "root");
  EXPECT_EQ(model.joint(1).type, JointType::Planar);
  EXPECT_EQ(model.bodyName(1), "base");
  EXPECT_EQ(model.bodyId("base"), 1);
  EXPECT_EQ(model.jointId("root"), 1);
  EXPECT_DOUBLE_EQ(model.inertia(1).mass, 5.0);
  EXPECT_EQ(model.joint(model.bodyId("upper_arm").value()).parent, 1);
  EXPECT_EQ(model.joint(model.bodyId("upper_arm").value()).idx_v, 3);
}

TEST_F(UrdfLoader, FloatingRootAddsAFreeFlyerNamedRoot) {
  const Model model = loadUrdfString(kArm, {.root = RootJoint::FreeFlyer}, kSource);
  EXPECT_EQ(model.nq(), 7 + 2);
  EXPECT_EQ(model.nv(), 6 + 2);
  EXPECT_EQ(model.joint(1).name, "root");
  EXPECT_EQ(model.joint(1).type, JointType::FreeFlyer);
  EXPECT_EQ(model.bodyName(1), "base");
  EXPECT_DOUBLE_EQ(model.totalMass(), 8.5);
}

TEST_F(UrdfLoader, JointsFollowTheFileDepthFirstNotTheirNames) {
  // urdfdom keeps a link's child joints sorted by name; q must follow the file.
  const std::string xml = robot(link("base") + joint("zulu", "continuous", "base", "z") + link("z") +
                                joint("alpha", "continuous", "base", "a") + link("a") +
                                joint("mike", "continuous", "z", "m") + link("m"));
  const Model model = loadUrdfString(xml, {}, kSource);
  ASSERT_EQ(model.nv(), 3);
  EXPECT_EQ(model.joint(model.jointId("zulu").value()).idx_v, 0);
  EXPECT_EQ(model.joint(model.jointId("mike").value()).idx_v, 1);
  EXPECT_EQ(model.joint(model.jointId("alpha").value()).idx_v, 2);
}

TEST_F(UrdfLoader, LinksWithoutInertialAreAllowedWhenWeldedOrAFixedRoot) {
  // The massless root is carried by a welded link with mass; a massless tool frame hangs on the arm.
  const std::string xml = robot("  <link name=\"base\"/>\n" + joint("weld", "fixed", "base", "body") +
                                link("body") + joint("j", "continuous", "body", "arm") + link("arm") +
                                joint("tip_weld", "fixed", "arm", "tip") + "  <link name=\"tip\"/>\n");
  const Model fixed = loadUrdfString(xml, {}, kSource);
  EXPECT_EQ(fixed.nv(), 1);
  const Model floating = loadUrdfString(xml, {.root = RootJoint::FreeFlyer}, kSource);
  EXPECT_EQ(floating.nv(), 7);
  EXPECT_DOUBLE_EQ(floating.inertia(floating.bodyId("base").value()).mass, 1.0);
  for (const char* name : {"base", "body", "arm", "tip"})
    EXPECT_TRUE(floating.frameId(name).has_value()) << name;
}

TEST_F(UrdfLoader, AFlatPlateMeetsTheTriangleInequalityWithEquality) {
  const std::string xml =
      robot(linkWith("plate", R"(<mass value="1"/>)",
                     R"(<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>)"));
  EXPECT_EQ(loadUrdfString(xml, {.root = RootJoint::FreeFlyer}, kSource).nv(), 6);
}

TEST_F(UrdfLoader, LoadsAFileAndNamesItsPathInErrors) {
  const auto dir = std::filesystem::temp_directory_path() / ("freefloat_urdf_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto good = dir / "arm.urdf", bad = dir / "bad.urdf";
  std::ofstream(good) << kArm;
  const std::string bad_xml = baseAnd(linkWith("arm", R"(<mass value="-1"/>)", kUnitInertia));
  std::ofstream(bad) << bad_xml;
  EXPECT_EQ(loadUrdf(good.string()).nv(), 2);
  try {
    (void)loadUrdf(bad.string());
    ADD_FAILURE() << "expected a UrdfError";
  } catch (const UrdfError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr(bad.string() + ":" + std::to_string(lineOf(bad_xml, "<mass", "name=\"arm\"")) +
                          ": <link 'arm'>: mass -1 is negative"));
  }
  std::filesystem::remove_all(dir);
}

// ---- errors: the file ---------------------------------------------------------------------

TEST_F(UrdfLoader, AMissingFileCannotBeOpened) {
  try {
    (void)loadUrdf("/nonexistent/robot.urdf");
    ADD_FAILURE() << "expected a UrdfError";
  } catch (const UrdfError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: cannot open file");
  }
}

TEST_F(UrdfLoader, MalformedXmlGivesTinyxml2sLine) {
  const std::string xml = "<robot name=\"r\">\n  <link name=\"a\">\n  <joint name=\"j\"/>\n</robot>\n";
  EXPECT_THAT(loadError(xml),
              HasSubstr("test.urdf:2: malformed XML: a closing tag does not match the open element "
                        "(tinyxml2: XML_ERROR_MISMATCHED_ELEMENT, XMLElement name=link)"));
  EXPECT_THAT(loadError(xml), HasSubstr("expected well-formed XML"));
  const std::string attribute = "<robot name=\"r\">\n  <link name=a/>\n</robot>\n";
  EXPECT_THAT(loadError(attribute), HasSubstr("test.urdf:2: malformed XML"));
}

TEST_F(UrdfLoader, ADocumentWithoutRobotIsRejected) {
  const std::string xml = "<?xml version=\"1.0\"?>\n<model name=\"m\"/>\n";
  EXPECT_THAT(loadError(xml),
              HasSubstr("test.urdf:2: <model>: no <robot>: the root element is <model>; expected a "
                        "URDF whose root element is <robot name=\"...\">"));
  EXPECT_THAT(loadError(""), HasSubstr("malformed XML: the document is empty"));
}

// ---- errors: links and their inertia -------------------------------------------------------

TEST_F(UrdfLoader, ALinkMovedByAJointNeedsAnInertial) {
  const std::string xml = baseAnd("  <link name=\"arm\"/>\n");
  EXPECT_THAT(loadError(xml),
              HasSubstr(at(xml, "<link name=\"arm\"") +
                        "<link 'arm'>: the body of link 'arm' has no mass, but joint 'j' (line " +
                        std::to_string(lineOf(xml, "<joint")) +
                        ") moves it; expected a mass > 0 kg in the <inertial> of this link or of "
                        "a link welded to it (or UrdfOptions::min_mass, the least mass a moving "
                        "body gets)"));
}

TEST_F(UrdfLoader, AMissingMassIsRejected) {
  const std::string xml = baseAnd("  <link name=\"arm\">\n    <inertial>\n      " + kUnitInertia +
                                  "\n    </inertial>\n  </link>\n");
  EXPECT_THAT(loadError(xml), HasSubstr(at(xml, "<inertial>", "name=\"arm\"") +
                                        "<link 'arm'>: <inertial> has no <mass>; expected "
                                        "<mass value=\"...\"/> with a mass >= 0 kg"));
  const std::string no_value = baseAnd(linkWith("arm", "<mass/>", kUnitInertia));
  EXPECT_THAT(loadError(no_value),
              HasSubstr(at(no_value, "<mass/>") +
                        "<link 'arm'>: <mass> has no value attribute; expected a mass >= 0 kg"));
}

TEST_F(UrdfLoader, ANegativeOrZeroMassIsRejected) {
  const std::string negative = baseAnd(linkWith("arm", R"(<mass value="-1"/>)", kUnitInertia));
  EXPECT_THAT(loadError(negative), HasSubstr(at(negative, "<mass", "name=\"arm\"") +
                                             "<link 'arm'>: mass -1 is negative; expected a mass >= 0 kg"));
  // A zero mass is URDF; a moving body without mass is not (checked on the merged body).
  const std::string zero = baseAnd(linkWith("arm", R"(<mass value="0"/>)", kUnitInertia));
  EXPECT_THAT(loadError(zero), HasSubstr(at(zero, "<inertial>", "name=\"arm\"") +
                                         "<link 'arm'>: the body of link 'arm' has no mass, but joint 'j'"));
}

TEST_F(UrdfLoader, ANonNumericNumberIsRejected) {
  const std::string mass = baseAnd(linkWith("arm", R"(<mass value="heavy"/>)", kUnitInertia));
  EXPECT_THAT(loadError(mass),
              HasSubstr(at(mass, "<mass", "name=\"arm\"") +
                        "<link 'arm'>: mass 'heavy' is not a number; expected a mass >= 0 kg"));
  const std::string origin = baseAnd(link("arm"), R"(<origin xyz="0 a 0"/>)");
  EXPECT_THAT(loadError(origin),
              HasSubstr(at(origin, "<origin") + "<joint 'j'>: origin xyz '0 a 0' is not three numbers "
                                                "('a' is not a number); expected three numbers x y z in m"));
  const std::string short_rpy = baseAnd(link("arm"), R"(<origin rpy="0 1"/>)");
  EXPECT_THAT(loadError(short_rpy),
              HasSubstr(at(short_rpy, "<origin") + "<joint 'j'>: origin rpy '0 1' has 2 numbers; "
                                                   "expected three numbers roll pitch yaw in rad"));
  const std::string infinite = baseAnd(linkWith("arm", R"(<mass value="inf"/>)", kUnitInertia));
  EXPECT_THAT(loadError(infinite),
              HasSubstr("<link 'arm'>: mass 'inf' is not finite; expected a mass >= 0 kg"));
}

TEST_F(UrdfLoader, NegativeFrictionAndMomentsAreRejected) {
  const std::string damping = baseAnd(link("arm"), R"(<dynamics damping="-0.1" friction="0.2"/>)");
  EXPECT_THAT(loadError(damping),
              HasSubstr(at(damping, "<dynamics") + "<joint 'j'>: damping -0.1 is negative; expected "
                                                   "a viscous friction coefficient >= 0"));
  const std::string moment =
      baseAnd(linkWith("arm", R"(<mass value="1"/>)",
                       R"(<inertia ixx="-0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>)"));
  EXPECT_THAT(loadError(moment), HasSubstr(at(moment, "<inertia ", "name=\"arm\"") +
                                           "<link 'arm'>: ixx -0.01 is negative; expected a "
                                           "principal-axis moment of inertia >= 0 kg m^2"));
  const std::string effort = baseAnd(link("arm"), R"(<limit effort="-1" velocity="1"/>)");
  EXPECT_THAT(loadError(effort),
              HasSubstr(at(effort, "<limit") + "<joint 'j'>: effort limit -1 is negative"));
}

TEST_F(UrdfLoader, AnInertiaThatIsNotPositiveDefiniteIsRejected) {
  // Principal moments 0.01 ∓ 0.02 and 0.01: one is negative.
  const std::string xml =
      baseAnd(linkWith("arm", R"(<mass value="1"/>)",
                       R"(<inertia ixx="0.01" ixy="0.02" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>)"));
  EXPECT_THAT(loadError(xml),
              HasSubstr(at(xml, "<inertia ", "name=\"arm\"") +
                        "<link 'arm'>: the body of link 'arm' has an inertia about its centre "
                        "of mass that is not positive definite (principal moments -0.01, 0.01, "
                        "0.03 kg m^2), but joint 'j' (line 3) moves it; expected every principal "
                        "moment > 0"));
}

TEST_F(UrdfLoader, AnInertiaViolatingTheTriangleInequalityIsRejected) {
  const std::string xml = baseAnd(linkWith(
      "arm", R"(<mass value="1"/>)", R"(<inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="1"/>)"));
  EXPECT_THAT(loadError(xml),
              HasSubstr(at(xml, "<inertia ", "name=\"arm\"") +
                        "<link 'arm'>: the body of link 'arm' has principal moments 0.1, 0.1, 1 "
                        "kg m^2 about its centre of mass that violate the triangle inequality (1 > "
                        "0.1 + 0.1); expected each principal moment <= the sum of the other two"));
}

TEST_F(UrdfLoader, DuplicateLinkAndJointNamesAreRejected) {
  const std::string links = robot(link("base") + link("base"));
  EXPECT_THAT(loadError(links),
              HasSubstr("test.urdf:3: <link 'base'>: link name 'base' is already used on line 2; "
                        "expected unique link names"));
  const std::string joints = robot(link("base") + joint("j", "continuous", "base", "a") + link("a") +
                                   joint("j", "continuous", "base", "b") + link("b"));
  EXPECT_THAT(loadError(joints),
              HasSubstr("test.urdf:8: <joint 'j'>: joint name 'j' is already used on line 3; "
                        "expected unique joint names"));
}

// ---- errors: joints ------------------------------------------------------------------------

TEST_F(UrdfLoader, AZeroLengthAxisIsRejected) {
  const std::string xml = baseAnd(link("arm"), R"(<axis xyz="0 0 0"/>)");
  EXPECT_THAT(loadError(xml),
              HasSubstr(at(xml, "<axis") + "<joint 'j'>: axis '0 0 0' has zero length; expected a "
                                           "non-zero direction x y z"));
}

TEST_F(UrdfLoader, AnUnknownJointTypeIsRejectedWithASuggestion) {
  const std::string ball = robot(link("base") + joint("j", "ball", "base", "arm") + link("arm"));
  EXPECT_THAT(loadError(ball),
              HasSubstr(at(ball, "<joint") + "<joint 'j'>: unknown joint type 'ball'; expected "
                                             "revolute, continuous, prismatic or fixed"));
  const std::string typo = robot(link("base") + joint("j", "revolut", "base", "arm") + link("arm"));
  EXPECT_THAT(loadError(typo),
              HasSubstr("<joint 'j'>: unknown joint type 'revolut' (did you mean 'revolute'?)"));
}

TEST_F(UrdfLoader, FloatingAndPlanarJointsInsideTheTreeAreRejected) {
  for (const char* type : {"floating", "planar"}) {
    const std::string xml = robot(link("base") + joint("j", type, "base", "arm") + link("arm"));
    EXPECT_THAT(loadError(xml),
                HasSubstr(at(xml, "<joint") + "<joint 'j'>: type '" + type +
                          "' is not supported inside the tree; expected revolute, continuous, "
                          "prismatic or fixed (the root joint's type is chosen by the caller, with "
                          "--base fixed, planar or floating)"));
  }
}

TEST_F(UrdfLoader, ARevoluteJointNeedsPositionLimits) {
  const std::string none = robot(link("base") + joint("j", "revolute", "base", "arm") + link("arm"));
  EXPECT_THAT(loadError(none),
              HasSubstr(at(none, "<joint") + "<joint 'j'>: a revolute joint has no <limit>; expected "
                                             "<limit lower upper effort velocity/> (or "
                                             "type=\"continuous\" for a joint without position limits)"));
  const std::string reversed = robot(
      link("base") +
      joint("j", "revolute", "base", "arm", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)") +
      link("arm"));
  EXPECT_THAT(loadError(reversed),
              HasSubstr(at(reversed, "<limit") +
                        "<joint 'j'>: lower limit 1 is above upper limit -1; expected lower <= upper"));
}

TEST_F(UrdfLoader, AJointToAMissingLinkIsRejectedWithASuggestion) {
  const std::string parent = robot(link("base") + joint("j", "continuous", "bsae", "arm") + link("arm"));
  EXPECT_THAT(loadError(parent),
              HasSubstr(at(parent, "<parent") + "<joint 'j'>: parent link 'bsae' does not exist (did "
                                                "you mean 'base'?); expected the name of a <link> in "
                                                "this file"));
  const std::string child = robot(link("base") + joint("j", "continuous", "base", "ghost"));
  EXPECT_THAT(loadError(child),
              HasSubstr(at(child, "<child") + "<joint 'j'>: child link 'ghost' does not exist; "
                                              "expected the name of a <link> in this file"));
}

TEST_F(UrdfLoader, ALinkWithTwoParentsIsRejected) {
  const std::string xml = robot(link("base") + joint("j0", "continuous", "base", "other") + link("other") +
                                joint("j1", "continuous", "base", "arm") + link("arm") +
                                joint("j2", "continuous", "other", "arm"));
  EXPECT_THAT(loadError(xml),
              HasSubstr(at(xml, "<child", "<joint name=\"j2\"") +
                        "<joint 'j2'>: link 'arm' already has parent joint 'j1' (line " +
                        std::to_string(lineOf(xml, "<joint name=\"j1\"")) +
                        "), so it would have two parents; expected each link to be the child of at "
                        "most one joint (a tree)"));
}

TEST_F(UrdfLoader, ACycleOrSeveralRootsAreRejected) {
  const std::string loop = robot(link("a") + link("b") + joint("j1", "continuous", "a", "b") +
                                 joint("j2", "continuous", "b", "a"));
  EXPECT_THAT(loadError(loop),
              HasSubstr(at(loop, "<joint name=\"j2\"") +
                        "<joint 'j2'>: the joints form a cycle (b -> a -> b), so no link is the root; "
                        "expected a tree: one root link"));
  const std::string island =
      robot(link("base") + joint("j0", "continuous", "base", "arm") + link("arm") + link("c") + link("d") +
            joint("j1", "continuous", "c", "d") + joint("j2", "continuous", "d", "c"));
  EXPECT_THAT(loadError(island),
              HasSubstr(at(island, "<joint name=\"j2\"") +
                        "<joint 'j2'>: the joints form a cycle (d -> c -> d); expected a tree"));
  const std::string two_roots =
      robot(link("base") + joint("j", "continuous", "base", "arm") + link("arm") + link("orphan"));
  EXPECT_THAT(loadError(two_roots),
              HasSubstr("test.urdf:1: <robot 'r'>: no unique root: 2 links have no parent joint: "
                        "'base' (line 2), 'orphan' (line " +
                        std::to_string(lineOf(two_roots, "orphan")) + "); expected exactly one root link"));
}

TEST_F(UrdfLoader, AMassiveRootIsNeededForAPlanarOrFloatingBase) {
  const std::string xml =
      robot("  <link name=\"base\"/>\n" + joint("j", "continuous", "base", "arm") + link("arm"));
  EXPECT_EQ(loadUrdfString(xml, {}, kSource).nv(), 1);  // a fixed base may be massless
  EXPECT_THAT(
      loadError(xml, {.root = RootJoint::Planar}),
      HasSubstr("test.urdf:2: <link 'base'>: the body of link 'base' has no mass, but the planar base joint "
                "moves it; expected a mass > 0 kg in the <inertial> of this link or of a link welded to it"));
  EXPECT_THAT(loadError(xml, {.root = RootJoint::FreeFlyer}),
              HasSubstr("but the floating base joint moves it"));
}

TEST_F(UrdfLoader, TheRootJointNameIsReservedForAMovingBase) {
  const std::string xml = robot(link("base") + joint("root", "continuous", "base", "arm") + link("arm"));
  EXPECT_EQ(loadUrdfString(xml, {}, kSource).nv(), 1);
  EXPECT_THAT(
      loadError(xml, {.root = RootJoint::Planar}),
      HasSubstr(
          "test.urdf:3: <joint 'root'>: the name 'root' is reserved for the planar root joint; expected "
          "another joint name"));
}

// ---- errors: freefloat extensions -----------------------------------------------------------

TEST_F(UrdfLoader, BadExtensionValuesAreRejected) {
  const std::string gear = baseAnd(link("arm"), R"(<freefloat:rotor inertia="1e-5" gear_ratio="0"/>)");
  EXPECT_THAT(loadError(gear),
              HasSubstr(at(gear, "<freefloat:rotor") + "<joint 'j'>: freefloat:rotor gear_ratio 0 is "
                                                       "zero; expected a non-zero gear ratio N"));
  const std::string rotor = baseAnd(link("arm"), R"(<freefloat:rotor inertia="-1"/>)");
  EXPECT_THAT(loadError(rotor),
              HasSubstr("<joint 'j'>: freefloat:rotor inertia -1 is negative; expected a rotor inertia "
                        "J_m >= 0 kg m^2"));
  const std::string armature = baseAnd(link("arm"), R"(<freefloat:armature value="-0.1"/>)");
  EXPECT_THAT(loadError(armature),
              HasSubstr("<joint 'j'>: freefloat:armature value -0.1 is negative; expected an "
                        "armature >= 0"));
  const std::string stiffness = baseAnd(link("arm"), R"(<freefloat:compliance stiffness="0" damping="1"/>)");
  EXPECT_THAT(loadError(stiffness),
              HasSubstr(at(stiffness, "<freefloat:compliance") +
                        "<joint 'j'>: freefloat:compliance stiffness 0 is not positive; "
                        "expected a stiffness k > 0"));
  const std::string damping = baseAnd(link("arm"), R"(<freefloat:compliance stiffness="10" damping="-1"/>)");
  EXPECT_THAT(loadError(damping),
              HasSubstr("freefloat:compliance damping -1 is negative; expected a damping d >= 0"));
  const std::string missing = baseAnd(link("arm"), R"(<freefloat:compliance damping="1"/>)");
  EXPECT_THAT(loadError(missing),
              HasSubstr("<joint 'j'>: <freefloat:compliance> has no stiffness attribute; expected a "
                        "stiffness k > 0"));
}

TEST_F(UrdfLoader, UnknownExtensionsAndAttributesAreRejectedWithASuggestion) {
  const std::string element = baseAnd(link("arm"), R"(<freefloat:rotr inertia="1e-5"/>)");
  EXPECT_THAT(loadError(element), HasSubstr(at(element, "<freefloat:rotr") +
                                            "<joint 'j'>: unknown extension <freefloat:rotr> (did you mean "
                                            "<freefloat:rotor>?); expected <freefloat:rotor>, "
                                            "<freefloat:armature> or <freefloat:compliance>"));
  const std::string attribute = baseAnd(link("arm"), R"(<freefloat:rotor inertia="1e-5" gear_ration="10"/>)");
  EXPECT_THAT(loadError(attribute),
              HasSubstr("<joint 'j'>: <freefloat:rotor> has unknown attribute 'gear_ration' (did "
                        "you mean 'gear_ratio'?); expected inertia or gear_ratio"));
  const std::string twice =
      baseAnd(link("arm"), "<freefloat:armature value=\"1\"/>\n    <freefloat:armature value=\"2\"/>");
  EXPECT_THAT(loadError(twice),
              HasSubstr("<joint 'j'>: has a second <freefloat:armature> (the first is on line 6)"));
}

TEST_F(UrdfLoader, ExtensionsBelongOnMovingJoints) {
  const std::string fixed = robot(
      link("base") + joint("weld", "fixed", "base", "tool", R"(<freefloat:compliance stiffness="10"/>)") +
      link("tool"));
  EXPECT_THAT(loadError(fixed),
              HasSubstr(at(fixed, "<freefloat:compliance") +
                        "<joint 'weld'>: <freefloat:compliance> is on a fixed joint; expected it on a "
                        "revolute, continuous or prismatic joint"));
  const std::string outside =
      robot("  <link name=\"base\">" + kInertial + "<freefloat:armature value=\"1\"/></link>\n");
  EXPECT_THAT(loadError(outside),
              HasSubstr("test.urdf:2: <link 'base'>: <freefloat:armature> is outside a <joint>"));
}

// ---- errors: the rest ----------------------------------------------------------------------

TEST_F(UrdfLoader, LikelyTyposOfStandardElementsAreRejected) {
  const std::string xml = baseAnd(link("arm"), R"(<dynamic damping="0.1"/>)");
  EXPECT_THAT(loadError(xml),
              HasSubstr(at(xml, "<dynamic ") + "<joint 'j'>: unknown element <dynamic> (did you mean "
                                               "<dynamics>?)"));
  // Elements of other tools are no typo and pass.
  EXPECT_EQ(loadUrdfString(baseAnd(link("arm"), "<gazebo_plugin_stuff/>"), {}, kSource).nv(), 1);
}

TEST_F(UrdfLoader, WhatOnlyUrdfdomRejectsStillNamesTheFileAndPrintsNothing) {
  // The loader does not check <safety_controller>; urdfdom needs its k_velocity and fails.
  const std::string safety = baseAnd(link("arm"), "<safety_controller soft_lower_limit=\"0\"/>");
  EXPECT_THAT(loadError(safety),
              HasSubstr("test.urdf:1: <robot 'r'>: liburdfdom rejected the file: joint safety: no "
                        "k_velocity"));
  EXPECT_THAT(loadError(safety), HasSubstr("; expected a URDF that liburdfdom reads without errors"));
  // A <box> without a size: urdfdom logs an error and returns a model anyway; that fails too.
  const std::string box =
      robot("  <link name=\"base\">" + kInertial + "<visual><geometry><box/></geometry></visual></link>\n");
  EXPECT_THAT(loadError(box),
              HasSubstr("test.urdf:1: <robot 'r'>: liburdfdom reports errors: Box shape has no size "
                        "attribute"));
  // The fixture checks that nothing reached the console.
}

TEST_F(UrdfLoader, AllErrorsOfAFileAreReportedTogether) {
  const std::string xml =
      robot(link("base") + joint("j1", "continuous", "base", "a") +
            linkWith("a", R"(<mass value="-1"/>)", kUnitInertia) + joint("j2", "continuous", "a", "b") +
            linkWith("b", R"(<mass value="x"/>)", kUnitInertia));
  const std::string message = loadError(xml);
  EXPECT_THAT(message, HasSubstr(at(xml, "<mass value=\"-1\"") + "<link 'a'>: mass -1 is negative"));
  EXPECT_THAT(message,
              HasSubstr("\n" + at(xml, "<mass value=\"x\"") + "<link 'b'>: mass 'x' is not a number"));
}

TEST(ParseRootJoint, ReadsTheThreeBaseWordsAndRejectsOthers) {
  EXPECT_EQ(parseRootJoint("fixed"), RootJoint::Fixed);
  EXPECT_EQ(parseRootJoint("planar"), RootJoint::Planar);
  EXPECT_EQ(parseRootJoint("floating"), RootJoint::FreeFlyer);
  try {
    (void)parseRootJoint("ball");
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'ball'"));
    EXPECT_THAT(e.what(), HasSubstr("expected fixed, planar or floating"));
  }
}

// ---- the shipped models ---------------------------------------------------------------------

struct ShippedModel {
  const char* file;
  RootJoint root;
  int nq, nv;
  double mass;         ///< moving mass as docs/models.md gives it (fixed roots: not counted), 0 = unchecked
  double mass_digits;  ///< half a unit of its last digit
};
void PrintTo(const ShippedModel& m, std::ostream* os) { *os << m.file; }

using test::shippedModel;

class ShippedModels : public UrdfLoader, public ::testing::WithParamInterface<ShippedModel> {};

TEST_P(ShippedModels, LoadWithTheirCoordinateCountsAndMass) {
  const auto path = shippedModel(GetParam().file);
  if (!path) GTEST_SKIP() << GetParam().file << " not found (FREEFLOAT_SOURCE_DIR is set by CTest)";
  const Model model = loadUrdf(path->string(), {.root = GetParam().root});
  EXPECT_EQ(model.nq(), GetParam().nq);
  EXPECT_EQ(model.nv(), GetParam().nv);
  if (GetParam().mass > 0.0) EXPECT_NEAR(model.totalMass(), GetParam().mass, GetParam().mass_digits);
}

// nq = nv + 1 with a free-flyer (its quaternion). The planar SR alone is x, y, ψ, the wheel and
// four arm joints, 3 + 5 = 8: the planar testbed's 11 = 3 (RP) + 3 (sensor) + the same 5.
INSTANTIATE_TEST_SUITE_P(
    Models, ShippedModels,
    ::testing::Values(ShippedModel{"spatial_testbed.urdf", RootJoint::Fixed, 19, 19, 0.0, 0.0},
                      ShippedModel{"space_robot_spatial.urdf", RootJoint::FreeFlyer, 13, 12, 18.80, 0.005},
                      ShippedModel{"planar_testbed.urdf", RootJoint::Fixed, 11, 11, 0.0, 0.0},
                      ShippedModel{"space_robot_planar.urdf", RootJoint::Planar, 8, 8, 3.341, 0.0005}),
    [](const auto& info) {
      const std::string name = info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST_F(UrdfLoader, ShippedPlanarModelsPutTheWheelBeforeTheArmAsTheFileDoes) {
  // urdfdom would list sr_joint1 before sr_wheel (by name); III.1 and III.28 put θ_MW first.
  for (const auto& [file, root, wheel_index] : {std::tuple{"space_robot_planar.urdf", RootJoint::Planar, 3},
                                                std::tuple{"planar_testbed.urdf", RootJoint::Fixed, 6}}) {
    const auto path = shippedModel(file);
    if (!path) GTEST_SKIP() << file << " not found (FREEFLOAT_SOURCE_DIR is set by CTest)";
    const Model model = loadUrdf(path->string(), {.root = root});
    EXPECT_EQ(model.joint(model.jointId("sr_wheel").value()).idx_v, wheel_index) << file;
    EXPECT_EQ(model.joint(model.jointId("sr_joint1").value()).idx_v, wheel_index + 1) << file;
  }
}

}  // namespace
}  // namespace freefloat

namespace freefloat {
namespace {

TEST(UrdfLoaderNames, SuggestionsForVeryLongNamesStayCheap) {
  // A fuzzer's case: 15 000-character names. The did-you-mean search is banded (at most two
  // edits are suggested), so this is an ordinary error, not gigabytes of table.
  const std::string a(15000, 'a'), b = "b" + std::string(14999, 'a');
  const std::string xml =
      "<robot name=\"r\"><link name=\"" + a +
      "\"/><link name=\"c\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" "
      "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link><joint name=\"j\" type=\"continuous\">"
      "<parent link=\"" +
      b + "\"/><child link=\"c\"/></joint></robot>";
  try {
    (void)loadUrdfString(xml, {}, "long.urdf");
    ADD_FAILURE() << "no error";
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("(did you mean '" + a + "'?)"), std::string::npos);
  }
}

}  // namespace
}  // namespace freefloat
