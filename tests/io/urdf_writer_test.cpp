// URDF export: import → export → import gives the same dynamics (mass matrix, ABA, RNEA,
// energy, momentum) for the shipped models and random trees; export is idempotent; rotations
// survive rpy even at gimbal lock; frames survive; what URDF cannot express is rejected.
#include "freefloat/io/urdf_writer.hpp"
#include "io/shipped_models.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>

#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/data.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/model_builder.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "freefloat/multibody/sample_models.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;

constexpr double kEps = std::numeric_limits<double>::epsilon();  // 2u, u the unit roundoff

// Error budget. Text round-trips every double exactly, so the re-loaded model differs from the
// original only where the loader computes: a joint or frame rotation rebuilt from rpy through
// urdfdom's quaternion (rpy → R → rpy costs about 5 ε per entry, the fixed-point search up to
// 9 ε: asserted ≤ 16 ε = 3.6e-15), an axis normalised again and a centre of mass and CoM inertia
// shifted back to the link origin (a few ε each). With parameters perturbed by δ ≈ 16 ε and a
// tree depth d ≤ 13, M, τ, energy and momentum move by at most about d δ ≈ 5e-14 relative:
// 1e-12 leaves a margin of 20. q̈ = M⁻¹(τ − n̂) could in the worst case multiply that by M's
// condition number (up to 1e6 on the testbeds, whose stiff sensor joints and lead-screw rotors
// span six decades), but relative parameter errors of a few ε do not line up with M's weakest
// direction: measured ≤ 4e-15, printed at the end of the run.
constexpr double kRotationTolerance = 16.0 * kEps;
constexpr double kDynamicsTolerance = 1e-12;

int rpy_total = 0, rpy_changed = 0;  // rpy attributes compared on re-export, and those that changed

/// Largest relative errors seen, printed at the end of the run for the record.
struct Worst {
  double condition = 0.0, rotation = 0.0, mass_matrix = 0.0, aba = 0.0, rnea = 0.0, energy = 0.0,
         momentum = 0.0;
  ~Worst() {
    std::printf(
        "[urdf_writer_test] worst relative errors: rotation %.2e, M %.2e, ABA %.2e, RNEA %.2e, energy %.2e, "
        "momentum %.2e\n",
        rotation, mass_matrix, aba, rnea, energy, momentum);
    std::printf("[urdf_writer_test] largest condition number of M: %.3g\n", condition);
    std::printf("[urdf_writer_test] re-export changed the last digits of %d of %d rpy angles\n", rpy_changed,
                rpy_total);
  }
};
Worst worst;

double relativeError(const VectorX& a, const VectorX& b) {
  const double scale = std::max(a.norm(), b.norm());
  return scale == 0.0 ? 0.0 : (a - b).norm() / scale;
}

Model reload(const Model& model, const std::string& text) {
  return loadUrdfString(text, {.root = urdfRootJoint(model)}, "export.urdf");
}

/// Same coordinates, joints and frames, and the same dynamics at random states.
void expectSameDynamics(const Model& a, const Model& b, unsigned seed) {
  ASSERT_EQ(a.nq(), b.nq());
  ASSERT_EQ(a.nv(), b.nv());
  ASSERT_EQ(a.nbodies(), b.nbodies());
  for (int i = 1; i < a.nbodies(); ++i) {
    SCOPED_TRACE("body " + a.bodyName(i));
    EXPECT_EQ(a.bodyName(i), b.bodyName(i));
    EXPECT_EQ(a.joint(i).name, b.joint(i).name);
    EXPECT_EQ(a.joint(i).type, b.joint(i).type);
    EXPECT_EQ(a.parent(i), b.parent(i));
    EXPECT_EQ(a.joint(i).idx_q, b.joint(i).idx_q);
    EXPECT_EQ(a.joint(i).idx_v, b.joint(i).idx_v);
    EXPECT_EQ(a.joint(i).aligned_axis, b.joint(i).aligned_axis);
    EXPECT_EQ(a.joint(i).compliance.has_value(), b.joint(i).compliance.has_value());
  }
  // Every frame but ModelBuilder's "world" keeps its body and placement.
  for (std::size_t f = 1; f < a.frames().size(); ++f) {
    const Frame& fa = a.frames()[f];
    const auto id = b.frameId(fa.name);
    ASSERT_TRUE(id.has_value()) << "frame " << fa.name;
    const Frame& fb = b.frames()[*id];
    EXPECT_EQ(fa.body, fb.body) << fa.name;
    EXPECT_LE((fa.placement.rotation - fb.placement.rotation).cwiseAbs().maxCoeff(), kRotationTolerance)
        << fa.name;
    EXPECT_EQ(fa.placement.translation, fb.placement.translation) << fa.name;
  }

  Data da(a), db(b);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random = [&](int n) {
    VectorX x(n);
    for (int i = 0; i < n; ++i) x[i] = u(rng);
    return x;
  };
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE("state " + std::to_string(trial));
    const VectorX q = randomConfiguration(a, rng);
    const VectorX v = random(a.nv()), qdd = random(a.nv()), tau = random(a.nv());

    const MatrixX Ma = crba(a, da, q), Mb = crba(b, db, q);
    const double e_m = (Ma - Mb).norm() / Ma.norm();
    const VectorX lambda = Eigen::SelfAdjointEigenSolver<MatrixX>(Ma, Eigen::EigenvaluesOnly).eigenvalues();
    worst.condition = std::max(worst.condition, lambda.maxCoeff() / lambda.minCoeff());
    const double e_aba = relativeError(aba(a, da, q, v, tau), aba(b, db, q, v, tau));
    const double e_rnea = relativeError(rnea(a, da, q, v, qdd), rnea(b, db, q, v, qdd));
    const double ta = kineticEnergy(a, da, q, v), tb = kineticEnergy(b, db, q, v);
    const double va = potentialEnergy(a, da, q), vb = potentialEnergy(b, db, q);
    const double e_energy = std::abs((ta + va) - (tb + vb)) / (std::abs(ta) + std::abs(va));
    const double e_momentum = relativeError(momentum(a, da, q, v).vector(), momentum(b, db, q, v).vector());
    EXPECT_LE(e_m, kDynamicsTolerance);
    EXPECT_LE(e_aba, kDynamicsTolerance);
    EXPECT_LE(e_rnea, kDynamicsTolerance);
    EXPECT_LE(e_energy, kDynamicsTolerance);
    EXPECT_LE(e_momentum, kDynamicsTolerance);
    worst.mass_matrix = std::max(worst.mass_matrix, e_m);
    worst.aba = std::max(worst.aba, e_aba);
    worst.rnea = std::max(worst.rnea, e_rnea);
    worst.energy = std::max(worst.energy, e_energy);
    worst.momentum = std::max(worst.momentum, e_momentum);
  }
}

/// The values of every rpy="..." in `text`, and the text with them cut out.
std::pair<std::string, std::vector<Vector3>> splitRpy(const std::string& text) {
  std::string rest;
  std::vector<Vector3> rpys;
  const std::string key = "rpy=\"";
  std::size_t at = 0;
  for (std::size_t found; (found = text.find(key, at)) != std::string::npos;) {
    const std::size_t start = found + key.size(), end = text.find('"', start);
    rest += text.substr(at, start - at);
    std::istringstream in(text.substr(start, end - start));
    Vector3 rpy;
    in >> rpy[0] >> rpy[1] >> rpy[2];
    rpys.push_back(rpy);
    at = end;
  }
  return {rest + text.substr(at), rpys};
}

/// Re-exporting gives the same text, but for rpy angles that are not a fixed point of
/// rpy → rotation → rpy (docs/urdf.md): those must give the same rotation to rounding.
void expectSameExport(const std::string& again, const std::string& text) {
  if (again == text) return;
  const auto [rest_again, rpy_again] = splitRpy(again);
  const auto [rest, rpy] = splitRpy(text);
  ASSERT_EQ(rest_again, rest) << "the export changed outside rpy angles";
  ASSERT_EQ(rpy_again.size(), rpy.size());
  for (std::size_t k = 0; k < rpy.size(); ++k) {
    const Matrix3 R = rpyRotation(rpy[k][0], rpy[k][1], rpy[k][2]);
    const Matrix3 R_again = rpyRotation(rpy_again[k][0], rpy_again[k][1], rpy_again[k][2]);
    EXPECT_LE((R - R_again).cwiseAbs().maxCoeff(), 2.0 * kRotationTolerance) << rpy[k].transpose();
    ++rpy_total;
    if (rpy[k] != rpy_again[k]) ++rpy_changed;
  }
}

/// Export, re-load, compare; then export the re-loaded model: the same text.
void expectRoundTrip(const Model& model, unsigned seed, bool exact_text = false) {
  const std::string text = toUrdf(model);
  const Model back = reload(model, text);
  expectSameDynamics(model, back, seed);
  if (exact_text)
    EXPECT_EQ(toUrdf(back), text) << "export is not idempotent";
  else
    expectSameExport(toUrdf(back), text);
}

using test::shippedModel;

struct ExportedModel {
  const char* file;
  RootJoint root;
};
void PrintTo(const ExportedModel& m, std::ostream* os) { *os << m.file; }

class ExportedShippedModels : public ::testing::TestWithParam<ExportedModel> {};

TEST_P(ExportedShippedModels, ExportThenImportGivesTheSameDynamicsAndTheSameText) {
  const auto path = shippedModel(GetParam().file);
  if (!path) GTEST_SKIP() << GetParam().file << " not found (FREEFLOAT_SOURCE_DIR is set by CTest)";
  const Model model = loadUrdf(path->string(), {.root = GetParam().root});
  EXPECT_EQ(urdfRootJoint(model), GetParam().root);
  expectRoundTrip(model, 7, /*exact_text=*/true);
}

// The roots docs/models.md gives.
INSTANTIATE_TEST_SUITE_P(Models, ExportedShippedModels,
                         ::testing::Values(ExportedModel{"spatial_testbed.urdf", RootJoint::Fixed},
                                           ExportedModel{"space_robot_spatial.urdf", RootJoint::FreeFlyer},
                                           ExportedModel{"planar_testbed.urdf", RootJoint::Fixed},
                                           ExportedModel{"space_robot_planar.urdf", RootJoint::Planar}),
                         [](const auto& info) {
                           const std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

TEST(UrdfWriter, RandomTreesSurviveARoundTrip) {
  // Revolute and prismatic joints with random or aligned axes, branches, welded bodies, rotors,
  // compliance and armature on a fixed base: everything a URDF tree can hold.
  for (unsigned seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RandomTreeOptions o;
    o.bodies = 12;
    o.root = JointType::Revolute;
    o.planar_joints = false;
    o.aligned_axes = seed % 3 == 0;
    o.seed = seed;
    const Model model = randomTree(o);
    ASSERT_EQ(urdfRootJoint(model), RootJoint::Fixed);
    expectRoundTrip(model, seed);
  }
}

TEST(UrdfWriter, ArmatureRotorCompliancePassiveTermsAndLimitsAreWritten) {
  ModelBuilder builder("arm");
  JointSpec s;
  s.name = "shoulder";
  s.axis = Vector3(0.0, 1.0, 0.0);
  s.armature = 0.25;
  s.viscous_friction = 0.5;
  s.coulomb_friction = 0.125;
  s.limits = {-1.5, 2.0, 3.0, 40.0};
  const int upper =
      builder.addBody("upper", 0, s, Inertia::fromCenterOfMass(2.0, Vector3(0, 0, 0.1), Matrix3::Identity()));
  s = JointSpec{};
  s.name = "slide";
  s.type = JointType::Prismatic;
  s.rotor_inertia = 1e-4;
  s.gear_ratio = -300.0;
  s.compliance = JointCompliance{1e4, 2.0, 0.01};
  builder.addBody("carriage", upper, s,
                  Inertia::fromCenterOfMass(1.0, Vector3(0.1, 0, 0), Matrix3::Identity()));
  const Model model = builder.build();
  const std::string text = toUrdf(model);
  EXPECT_THAT(text, HasSubstr("<robot name=\"arm\" xmlns:freefloat=\"urn:freefloat\">"));
  EXPECT_THAT(text, HasSubstr("type=\"revolute\""));
  EXPECT_THAT(text, HasSubstr("<limit lower=\"-1.5\" upper=\"2\" effort=\"40\" velocity=\"3\"/>"));
  EXPECT_THAT(text, HasSubstr("<dynamics damping=\"0.5\" friction=\"0.125\"/>"));
  EXPECT_THAT(text, HasSubstr("<freefloat:armature value=\"0.25\"/>"));
  EXPECT_THAT(text, HasSubstr("<freefloat:rotor inertia=\"1e-04\" gear_ratio=\"-300\"/>"));
  EXPECT_THAT(text, HasSubstr("<freefloat:compliance stiffness=\"10000\" damping=\"2\" rest=\"0.01\"/>"));
  // An unlimited prismatic joint: URDF needs a <limit>, and has no infinity.
  EXPECT_THAT(text, HasSubstr("<limit lower=\"-1.7976931348623157e+308\" upper=\"1.7976931348623157e+308\""));

  const Model back = reload(model, text);
  const Joint& shoulder = back.joint(back.jointId("shoulder").value());
  EXPECT_EQ(shoulder.armature, 0.25);
  EXPECT_EQ(shoulder.viscous_friction, 0.5);
  EXPECT_EQ(shoulder.coulomb_friction, 0.125);
  EXPECT_EQ(shoulder.limits.lower, -1.5);
  EXPECT_EQ(shoulder.limits.upper, 2.0);
  EXPECT_EQ(shoulder.limits.velocity, 3.0);
  EXPECT_EQ(shoulder.limits.effort, 40.0);
  const Joint& slide = back.joint(back.jointId("slide").value());
  EXPECT_EQ(slide.type, JointType::Prismatic);
  EXPECT_EQ(slide.rotor_inertia, 1e-4);
  EXPECT_EQ(slide.gear_ratio, -300.0);
  ASSERT_TRUE(slide.compliance.has_value());
  EXPECT_EQ(slide.compliance->stiffness, 1e4);
  EXPECT_EQ(slide.compliance->damping, 2.0);
  EXPECT_EQ(slide.compliance->rest, 0.01);
  expectRoundTrip(model, 3);
}

TEST(UrdfWriter, AnUnlimitedRevoluteJointIsContinuous) {
  ModelBuilder builder("wheel");
  JointSpec s;
  s.name = "spin";
  builder.addBody("wheel", 0, s, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity()));
  const std::string text = toUrdf(builder.build());
  EXPECT_THAT(text, HasSubstr("type=\"continuous\""));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("<limit")));
}

/// The rotation of joint "j" after export and import of a one-joint model placed by R.
Matrix3 exportedRotation(const Matrix3& R) {
  ModelBuilder builder("r");
  JointSpec s;
  s.name = "j";
  s.placement = Transform(R, Vector3::Zero());
  builder.addBody("b", 0, s, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity()));
  const Model model = builder.build();
  const std::string text = toUrdf(model);
  expectSameExport(toUrdf(reload(model, text)), text);
  return reload(model, text).joint(1).placement.rotation;
}

TEST(UrdfWriter, RotationsSurviveRpyIncludingGimbalLock) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n;
  std::vector<Matrix3> rotations;
  rotations.reserve(260);
  for (int k = 0; k < 200; ++k)
    rotations.push_back(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix());
  // At and near pitch = ±π/2, where yaw and roll are not separately defined.
  for (const double pitch : {std::numbers::pi / 2, -std::numbers::pi / 2})
    for (const double offset : {0.0, 1e-16, -1e-12, 1e-9, 1e-7, -1e-5})
      for (const double yaw : {0.0, 0.3, -2.5, std::numbers::pi})
        rotations.push_back(rpyRotation(0.7, pitch + offset, yaw));
  Matrix3 exact_lock;  // R_y(π/2) with exact zeros: R(0,0) = R(1,0) = 0
  exact_lock << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  rotations.push_back(exact_lock);
  rotations.push_back(exact_lock.transpose());  // R_y(−π/2), exact
  rotations.push_back(Matrix3::Identity());
  rotations.push_back(Eigen::Vector3d(1, -1, -1).asDiagonal());  // roll = π
  for (const Matrix3& R : rotations) {
    const double error = (exportedRotation(R) - R).cwiseAbs().maxCoeff();
    EXPECT_LE(error, kRotationTolerance) << R;
    worst.rotation = std::max(worst.rotation, error);
  }
  EXPECT_EQ(exportedRotation(Matrix3::Identity()), Matrix3::Identity());
}

TEST(UrdfWriter, FramesBecomeMasslessLinksOnFixedJoints) {
  ModelBuilder builder("tool");
  JointSpec s;
  s.name = "j1";
  const int body =
      builder.addBody("link1", 0, s, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity()));
  const int weld =
      builder.addFixedBody("flange", body, Transform(rpyRotation(0.1, 0.2, 0.3), Vector3(0, 0, 0.5)),
                           Inertia::fromCenterOfMass(0.5, Vector3(0, 0, 0.1), 0.01 * Matrix3::Identity()));
  builder.addFrame("tcp", weld, Transform(Matrix3::Identity(), Vector3(0, 0, 0.1)));
  builder.addFrame("base_camera", 0, Transform(Matrix3::Identity(), Vector3(1, 0, 0)));
  s.name = "j2";
  builder.addBody("link2", weld, s, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity()));
  const Model model = builder.build();
  const std::string text = toUrdf(model);
  EXPECT_THAT(text, HasSubstr("<link name=\"world\"/>"));
  EXPECT_THAT(text, HasSubstr("<joint name=\"flange_joint\" type=\"fixed\">"));
  EXPECT_THAT(text, HasSubstr("<link name=\"tcp\"/>"));
  EXPECT_THAT(text, HasSubstr("<parent link=\"world\"/>\n    <child link=\"base_camera\"/>"));
  const Model back = reload(model, text);
  EXPECT_EQ(back.frameId("tcp").has_value(), true);
  expectRoundTrip(model, 5);
  UrdfWriteOptions options;
  options.root_link = "lab";
  EXPECT_THAT(toUrdf(model, options), HasSubstr("<parent link=\"lab\"/>"));
}

TEST(UrdfWriter, TheRootJointIsTheLoadersChoice) {
  RandomTreeOptions o;
  o.bodies = 4;
  o.planar_joints = false;
  o.root = JointType::FreeFlyer;
  EXPECT_EQ(urdfRootJoint(randomTree(o)), RootJoint::FreeFlyer);
  o.root = JointType::Planar;
  EXPECT_EQ(urdfRootJoint(randomTree(o)), RootJoint::Planar);
  o.root = JointType::Prismatic;
  EXPECT_EQ(urdfRootJoint(randomTree(o)), RootJoint::Fixed);

  // A random tree's free-flyer is placed off the origin; the loader's root joint never is.
  o.root = JointType::FreeFlyer;
  try {
    (void)toUrdf(randomTree(o));
    ADD_FAILURE() << "expected a UrdfWriteError";
  } catch (const UrdfWriteError& e) {
    EXPECT_THAT(e.what(), HasSubstr("placement other than the identity"));
  }
}

std::string writeError(const Model& model) {
  try {
    (void)toUrdf(model);
  } catch (const UrdfWriteError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a UrdfWriteError";
  return "";
}

TEST(UrdfWriter, RejectsWhatUrdfCannotExpress) {
  const Inertia unit = Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity());
  {
    ModelBuilder builder("planar_inside");
    JointSpec s;
    s.name = "j1";
    const int b1 = builder.addBody("b1", 0, s, unit);
    s.name = "slide";
    s.type = JointType::Planar;
    builder.addBody("b2", b1, s, unit);
    EXPECT_EQ(
        writeError(builder.build()),
        "URDF export: joint 'slide' is planar below the root; a URDF tree can hold only revolute, "
        "continuous, prismatic and fixed joints (a planar or floating root joint is the loader's choice)");
  }
  {
    ModelBuilder builder("massless");
    JointSpec s;
    s.name = "j1";
    builder.addBody("ghost", 0, s, Inertia::Zero());
    EXPECT_EQ(writeError(builder.build()),
              "URDF export: body 'ghost' has mass 0; a link moved by a joint needs a mass > 0");
  }
  {
    ModelBuilder builder("twins");
    JointSpec s;
    s.name = "j1";
    builder.addBody("twin", 0, s, unit);
    s.name = "j2";
    builder.addBody("twin", 0, s, unit);
    EXPECT_THAT(writeError(builder.build()), HasSubstr("two links would be named 'twin'"));
  }
  {
    ModelBuilder builder("floating_plus");
    JointSpec s;
    s.name = "root";
    s.type = JointType::FreeFlyer;
    builder.addBody("base", 0, s, unit);
    s = JointSpec{};
    s.name = "j2";
    builder.addBody("other", 0, s, unit);
    EXPECT_THAT(writeError(builder.build()), HasSubstr("hangs on the world beside the floating root"));
  }
  {
    ModelBuilder builder("nan");
    JointSpec s;
    s.name = "j1";
    s.viscous_friction = std::nan("");
    builder.addBody("b", 0, s, unit);
    EXPECT_THAT(writeError(builder.build()), HasSubstr("joint 'j1' viscous friction is nan"));
  }
}

TEST(UrdfWriter, WriteUrdfWritesAFileAndTellsTheRoot) {
  const auto path = shippedModel("space_robot_planar.urdf");
  if (!path) GTEST_SKIP() << "models/ not found (FREEFLOAT_SOURCE_DIR is set by CTest)";
  const Model model = loadUrdf(path->string(), {.root = RootJoint::Planar});
  const auto out =
      std::filesystem::temp_directory_path() / ("urdf_writer_test_" + std::to_string(::getpid()) + ".urdf");
  EXPECT_EQ(writeUrdf(model, out.string()), RootJoint::Planar);
  const Model back = loadUrdf(out.string(), {.root = RootJoint::Planar});
  std::filesystem::remove(out);
  expectSameDynamics(model, back, 9);
  EXPECT_THROW(writeUrdf(model, "/nonexistent-dir/x.urdf"), UrdfWriteError);
}

}  // namespace
}  // namespace freefloat
