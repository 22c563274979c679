// URDF <mimic>: a gripper whose fingers follow one leader loads with the leader's coordinate
// only, its follower frames move by q_f = m q_L + c, every malformed <mimic> is an error at
// its line, and load → write → load keeps the coupling.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "freefloat/io/urdf_compose.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/io/urdf_writer.hpp"
#include "freefloat/multibody/jacobian.hpp"
#include "freefloat/multibody/mimic.hpp"

// Its own namespace: the io_tests unity build joins this file with the other URDF tests.
namespace freefloat::mimic_urdf_test {
namespace {

using ::testing::HasSubstr;

const std::string kFile = "gripper.urdf";

std::string gripperXml(const std::string& finger2_mimic, const std::string& tip_mimic,
                       const std::string& finger2_type = "revolute") {
  const std::string inertial =
      R"(<inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>)";
  const auto link = [&](const std::string& name) {
    return "  <link name=\"" + name + "\">" + inertial + "</link>\n";
  };
  return "<robot name=\"gripper\">\n" + link("hand") +
         "  <joint name=\"finger1\" type=\"revolute\"><parent link=\"hand\"/><child link=\"f1\"/>\n"
         "    <origin xyz=\"0 0.02 0.05\"/><axis xyz=\"1 0 0\"/>\n"
         "    <limit lower=\"-0.5\" upper=\"0.8\" effort=\"5\" velocity=\"2\"/></joint>\n" +
         link("f1") + "  <joint name=\"finger2\" type=\"" + finger2_type +
         "\"><parent link=\"hand\"/><child link=\"f2\"/>\n"
         "    <origin xyz=\"0 -0.02 0.05\"/><axis xyz=\"1 0 0\"/>\n"
         "    <limit lower=\"-0.8\" upper=\"0.5\" effort=\"5\" velocity=\"2\"/>\n"
         "    " +
         finger2_mimic + "\n  </joint>\n" + link("f2") +
         "  <joint name=\"tip1\" type=\"continuous\"><parent link=\"f1\"/><child link=\"t1\"/>\n"
         "    <origin xyz=\"0 0 0.04\"/><axis xyz=\"1 0 0\"/>\n"
         "    " +
         tip_mimic + "\n  </joint>\n" + link("t1") +
         "  <joint name=\"tcp_weld\" type=\"fixed\"><parent link=\"t1\"/><child link=\"tcp\"/>"
         "<origin xyz=\"0 0 0.03\"/></joint>\n  <link name=\"tcp\"/>\n</robot>\n";
}

int lineOf(const std::string& xml, const std::string& marker) {
  const auto pos = xml.find(marker);
  EXPECT_NE(pos, std::string::npos) << marker;
  if (pos == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

std::string mimicLoadError(const std::string& xml) {
  try {
    (void)loadUrdfString(xml, {}, kFile);
  } catch (const UrdfError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a UrdfError for:\n" << xml;
  return "";
}

const std::string kFinger2 = R"(<mimic joint="finger1" multiplier="-1" offset="0.1"/>)";
const std::string kTip = R"(<mimic joint="finger1" multiplier="0.5"/>)";

TEST(UrdfMimic, AGripperCountsOnlyItsLeaderAndItsFollowersMoveWithIt) {
  const Model model = loadUrdfString(gripperXml(kFinger2, kTip), {}, kFile);
  EXPECT_EQ(model.nq(), 1);
  EXPECT_EQ(model.nv(), 1);
  EXPECT_EQ(model.nbodies(), 4);  // the world (the hand welded to it), f1, f2, t1
  const int f2 = *model.jointId("finger2"), t1 = *model.jointId("tip1");
  EXPECT_EQ(model.joint(f2).mimic->multiplier, -1.0);
  EXPECT_EQ(model.joint(f2).mimic->offset, 0.1);
  EXPECT_EQ(model.joint(t1).mimic->multiplier, 0.5);
  EXPECT_EQ(model.joint(t1).mimic->offset, 0.0);  // URDF's default
  // finger2's limits [−0.8, 0.5] at q_f = −q + 0.1 bound finger1 to [−0.4, 0.8] ∩ [−0.5, 0.8].
  const JointLimits limits = coupledLimits(model, *model.jointId("finger1"));
  EXPECT_DOUBLE_EQ(limits.lower, -0.4);
  EXPECT_DOUBLE_EQ(limits.upper, 0.8);

  // The followers' frames turn by their own angle m q + c about x.
  Data data(model);
  for (const double q : {-0.3, 0.0, 0.25, 0.7}) {
    forwardKinematics(model, data, VectorX::Constant(1, q));
    const auto angle = [&](const char* frame) {
      const Matrix3 R = framePlacement(model, data, *model.frameId(frame)).rotation;
      return std::atan2(R(2, 1), R(1, 1));
    };
    EXPECT_NEAR(angle("f1"), q, 1e-15);
    EXPECT_NEAR(angle("f2"), -q + 0.1, 1e-15);
    EXPECT_NEAR(angle("t1"), q + 0.5 * q, 1e-15);  // on finger1, turning about the same axis
    EXPECT_NEAR(angle("tcp"), 1.5 * q, 1e-15);
    // tcp is 0.04 + 0.03 along the tip's z, at f1's origin (0, 0.02, 0.05) in the hand.
    const Vector3 p = framePlacement(model, data, *model.frameId("tcp")).translation;
    EXPECT_NEAR(p.y(), 0.02 - 0.04 * std::sin(q) - 0.03 * std::sin(1.5 * q), 1e-15);
    EXPECT_NEAR(p.z(), 0.05 + 0.04 * std::cos(q) + 0.03 * std::cos(1.5 * q), 1e-15);
  }
}

TEST(UrdfMimic, AChainOfMimicsResolvesToItsRootLeader) {
  // tip1 follows finger2, which follows finger1: q_tip = 2 (−q + 0.1) + 0.3.
  const Model model = loadUrdfString(
      gripperXml(kFinger2, R"(<mimic joint="finger2" multiplier="2" offset="0.3"/>)"), {}, kFile);
  const JointMimic& m = *model.joint(*model.jointId("tip1")).mimic;
  EXPECT_EQ(m.leader, *model.jointId("finger1"));
  EXPECT_DOUBLE_EQ(m.multiplier, -2.0);
  EXPECT_DOUBLE_EQ(m.offset, 0.5);
}

TEST(UrdfMimic, LoadWriteLoadKeepsTheCoupling) {
  const Model model = loadUrdfString(gripperXml(kFinger2, kTip), {}, kFile);
  const std::string written = toUrdf(model);
  EXPECT_THAT(written, HasSubstr(R"(<mimic joint="finger1" multiplier="-1" offset="0.1"/>)"));
  const Model again = loadUrdfString(written, {}, "written.urdf");
  ASSERT_EQ(again.nq(), model.nq());
  ASSERT_EQ(again.nbodies(), model.nbodies());
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& a = model.joint(i);
    const Joint& b = again.joint(i);
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.isMimic(), b.isMimic()) << a.name;
    if (!a.isMimic()) continue;
    EXPECT_EQ(a.mimic->leader, b.mimic->leader);
    EXPECT_EQ(a.mimic->multiplier, b.mimic->multiplier);
    EXPECT_EQ(a.mimic->offset, b.mimic->offset);
    EXPECT_EQ(a.limits.lower, b.limits.lower);
    EXPECT_EQ(a.limits.upper, b.limits.upper);
  }
  EXPECT_EQ(toUrdf(again), written);
}

TEST(UrdfMimic, AComposedPartsPrefixReachesItsMimicsLeader) {
  const auto path = std::filesystem::temp_directory_path() / "freefloat_mimic_gripper_part.urdf";
  std::ofstream(path) << gripperXml(kFinger2, kTip);
  const std::vector<UrdfPart> parts = {{.urdf = path}, {.urdf = path, .prefix = "right_", .parent = "hand"}};
  const ComposedUrdf composed = composeUrdf(parts);
  std::filesystem::remove(path);
  const Model& model = composed.model;
  EXPECT_EQ(model.nq(), 2);
  const Joint& f2 = model.joint(*model.jointId("right_finger2"));
  ASSERT_TRUE(f2.isMimic());
  EXPECT_EQ(model.joint(f2.mimic->leader).name, "right_finger1");
  EXPECT_EQ(model.joint(model.joint(*model.jointId("finger2")).mimic->leader).name, "finger1");
}

struct MimicErrorCase {
  const char* finger2;  // the <mimic> (or the type) under test
  const char* expected;
  const char* finger2_type = "revolute";
};

TEST(UrdfMimic, EachMalformedMimicIsAnErrorAtItsLine) {
  const MimicErrorCase cases[] = {
      {R"(<mimic joint="fingr1"/>)",
       "<joint 'finger2'>: <mimic> names joint 'fingr1', which does not exist (did you mean 'finger1'?); "
       "expected the name of a revolute, continuous or prismatic <joint> in this file"},
      {R"(<mimic joint="finger2"/>)",
       "<joint 'finger2'>: <mimic> names the joint itself; expected another joint to follow"},
      {R"(<mimic joint="tcp_weld"/>)",
       "<joint 'finger2'>: <mimic> names joint 'tcp_weld' (line 18), which is fixed, so it has no coordinate "
       "to "
       "follow; expected a revolute, continuous or prismatic leader"},
      {R"(<mimic joint="finger1"/>)",
       "<joint 'finger2'>: <mimic> makes a prismatic joint follow 'finger1' (line 3), which is revolute: the "
       "multiplier would mix radians and metres; expected a leader of the same kind (revolute or continuous "
       "for "
       "a turning joint, prismatic for a sliding one)",
       "prismatic"},
      {R"(<mimic joint="finger1" multiplier="two"/>)",
       "<joint 'finger2'>: mimic multiplier 'two' is not a number; expected a non-zero multiplier m"},
      {R"(<mimic joint="finger1" multiplier="0"/>)",
       "<joint 'finger2'>: mimic multiplier 0 is zero; expected"},
      {R"(<mimic joint="finger1" offset="inf"/>)",
       "<joint 'finger2'>: mimic offset 'inf' is not finite; expected"},
      {R"(<mimic joint="finger1" offset="0x10"/>)", "<joint 'finger2'>: mimic offset '0x10' is not a number"},
      {R"(<mimic multiplier="1"/>)",
       "<joint 'finger2'>: <mimic> has no joint attribute; expected <mimic joint=\"...\"/> naming the joint "
       "it "
       "follows"},
      {R"(<mimic joint="finger1"/><mimic joint="finger1"/>)",
       "<joint 'finger2'>: has a second <mimic> (the first is on line 10); expected at most one <mimic> per "
       "joint"},
  };
  for (const MimicErrorCase& c : cases) {
    const std::string xml = gripperXml(c.finger2, "", c.finger2_type);
    const std::string e = mimicLoadError(xml);
    EXPECT_THAT(e, HasSubstr(kFile + ":" + std::to_string(lineOf(xml, "<mimic")) + ": " + c.expected)) << xml;
  }
}

// A <mimic> on a fixed joint has nothing to drive: ignored, as urdfdom and Pinocchio do (Talos's
// reduced arm welds its gripper's inner joints and keeps their <mimic>).
TEST(UrdfMimic, AMimicOnAFixedJointIsIgnored) {
  const Model model = loadUrdfString(gripperXml(R"(<mimic joint="finger1"/>)", "", "fixed"), {}, kFile);
  EXPECT_EQ(model.nq(), 2);  // finger1 and tip1: finger2 is welded, its link a frame of the hand
  EXPECT_FALSE(model.jointId("finger2").has_value());
  ASSERT_TRUE(model.frameId("f2").has_value());
  EXPECT_EQ(model.frames()[static_cast<std::size_t>(*model.frameId("f2"))].body, *model.bodyId("hand"));
}

TEST(UrdfMimic, FollowersInALoopAreAnErrorAtTheirLines) {
  std::string xml = gripperXml(R"(<mimic joint="tip1"/>)", R"(<mimic joint="finger2"/>)");
  const std::string e = mimicLoadError(xml);
  EXPECT_THAT(e, HasSubstr(kFile + ":" + std::to_string(lineOf(xml, "<mimic joint=\"tip1\"")) +
                           ": <joint 'finger2'>: <mimic> joints follow each other in a loop ('finger2' -> "
                           "'tip1' -> 'finger2'); expected a chain of <mimic> that ends at a joint without "
                           "<mimic>"));
}

}  // namespace
}  // namespace freefloat::mimic_urdf_test
