// Mimic joints against the independent tree they reduce: a follower q_f = m q_L + c makes
// v_full = G v, so the reduced dynamics must be M_r = Gᵀ M G, h_r = Gᵀ h and q̈ solving
// M_r q̈ = τ − h_r (virtual work), with the twin built here joint by joint and G by hand.
// Then physics the projection does not presuppose: power balance and Jacobians against
// finite differences of the kinematics.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>

#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/forward_dynamics.hpp"
#include "freefloat/multibody/jacobian.hpp"
#include "freefloat/multibody/mimic.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "multibody/mimic_models.hpp"
#include "test_support.hpp"

namespace freefloat {
namespace {

using test::Coupling;
using test::Follower;
using test::followersOf;
using test::gripper;

constexpr double kMimicEps = std::numeric_limits<double>::epsilon();

/// G (nv_full × nv) from the declared couplings, by joint names: independent of MimicMap.
MatrixX velocityMapByHand(const Model& reduced, const Model& full, Coupling coupling) {
  MatrixX G = MatrixX::Zero(full.nv(), reduced.nv());
  for (int i = 1; i < full.nbodies(); ++i) {
    const Joint& j = full.joint(i);
    const Joint& r = reduced.joint(*reduced.jointId(j.name));
    for (int d = 0; d < r.nv; ++d) G(j.idx_v + d, r.idx_v + d) = 1.0;
  }
  for (const Follower& f : followersOf(coupling))
    G(full.joint(*full.jointId(f.name)).idx_v, reduced.joint(*reduced.jointId(f.leader)).idx_v) =
        f.multiplier;
  return G;
}

VectorX fullConfigurationByHand(const Model& reduced, const Model& full, Coupling coupling,
                                const VectorX& q) {
  VectorX q_full(full.nq());
  for (int i = 1; i < full.nbodies(); ++i) {
    const Joint& j = full.joint(i);
    const Joint& r = reduced.joint(*reduced.jointId(j.name));
    q_full.segment(j.idx_q, r.nq) = q.segment(r.idx_q, r.nq);
  }
  for (const Follower& f : followersOf(coupling))
    q_full[full.joint(*full.jointId(f.name)).idx_q] =
        f.multiplier * q[reduced.joint(*reduced.jointId(f.leader)).idx_q] + f.offset;
  return q_full;
}

struct MimicCase {
  Coupling coupling;
  JointType base;
};

class Mimic : public ::testing::TestWithParam<MimicCase> {
 protected:
  Model model = gripper(GetParam().coupling, GetParam().base, true);
  Model twin = gripper(GetParam().coupling, GetParam().base, false);
  MatrixX G = velocityMapByHand(model, twin, GetParam().coupling);
  VectorX expand(const VectorX& q) const {
    return fullConfigurationByHand(model, twin, GetParam().coupling, q);
  }
};

TEST_P(Mimic, CoordinatesCountOnlyIndependentJoints) {
  const auto followers = followersOf(GetParam().coupling);
  EXPECT_TRUE(model.hasMimic());
  EXPECT_FALSE(twin.hasMimic());
  EXPECT_EQ(model.nv(), twin.nv() - static_cast<int>(followers.size()));
  EXPECT_EQ(model.nq(), twin.nq() - static_cast<int>(followers.size()));
  EXPECT_EQ(model.nbodies(), twin.nbodies());
  EXPECT_EQ(model.frames().size(), twin.frames().size());
  for (const Follower& f : followers) {
    const Joint& j = model.joint(*model.jointId(f.name));
    ASSERT_TRUE(j.isMimic()) << f.name;
    EXPECT_EQ(j.nq, 0);
    EXPECT_EQ(j.nv, 0);
    EXPECT_EQ(j.mimic->leader, *model.jointId(f.leader)) << f.name;
    EXPECT_NEAR(j.mimic->multiplier, f.multiplier, 4 * kMimicEps) << f.name;
    EXPECT_NEAR(j.mimic->offset, f.offset, 4 * kMimicEps) << f.name;
  }
  EXPECT_LT((mimicVelocityMap(model) - G).norm(), 4 * kMimicEps);
  EXPECT_EQ(model.independentModel().nv(), twin.nv());
  std::mt19937 rng(3);
  const VectorX q = randomConfiguration(model, rng);
  VectorX q_full(twin.nq());
  expandConfiguration(model, q, q_full);
  EXPECT_LT((q_full - expand(q)).norm(), 8 * kMimicEps);
}

TEST_P(Mimic, KinematicsAreTheTwinsAtTheExpandedState) {
  Data data(model), twin_data(twin);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = test::randomVector(model.nv(), rng), a = test::randomVector(model.nv(), rng);
    forwardKinematics(model, data, q, v, a);
    forwardKinematics(twin, twin_data, expand(q), G * v, G * a);
    for (int i = 1; i < model.nbodies(); ++i) {
      EXPECT_LT((data.X_world[i].translation - twin_data.X_world[i].translation).norm(), 1e-14);
      EXPECT_LT((data.X_world[i].rotation - twin_data.X_world[i].rotation).norm(), 1e-14);
      EXPECT_LT((data.v[i].vector() - twin_data.v[i].vector()).norm(), 1e-13);
      EXPECT_LT((data.a[i].vector() - twin_data.a[i].vector()).norm(), 1e-13);
    }
  }
}

// The algebra is exact: the only differences are the rounding of sums over a few dozen
// terms, so 1e-12 relative holds with orders to spare.
constexpr double kMimicExact = 1e-12;

TEST_P(Mimic, ReducedDynamicsAreTheProjectionOfTheTwins) {
  Data data(model), twin_data(twin);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = test::randomVector(model.nv(), rng), a = test::randomVector(model.nv(), rng);
    const VectorX tau = test::randomVector(model.nv(), rng, 5.0);
    const VectorX q_full = expand(q), v_full = G * v;

    const MatrixX M_r = G.transpose() * crba(twin, twin_data, q_full) * G;
    EXPECT_LT(test::relativeError(crba(model, data, q), M_r), kMimicExact);
    EXPECT_LT(test::relativeError(massMatrixByNe0Columns(model, data, q), M_r), kMimicExact);

    const VectorX tau_r = G.transpose() * rnea(twin, twin_data, q_full, v_full, G * a);
    EXPECT_LT(test::relativeError(rnea(model, data, q, v, a), tau_r), kMimicExact);
    const VectorX h_r = G.transpose() * nonLinearEffects(twin, twin_data, q_full, v_full);
    EXPECT_LT(test::relativeError(nonLinearEffects(model, data, q, v), h_r), kMimicExact);
    EXPECT_LT(test::relativeError(generalizedGravity(model, data, q),
                                  G.transpose() * generalizedGravity(twin, twin_data, q_full)),
              kMimicExact);

    const VectorX qdd = M_r.llt().solve(tau - h_r);
    EXPECT_LT(test::relativeError(aba(model, data, q, v, tau), qdd), kMimicExact);
    EXPECT_LT(test::relativeError(forwardDynamicsCholesky(model, data, q, v, tau), qdd), kMimicExact);
    // ABA's bodies accelerate as the twin's at G q̈ (with gravity as the world's acceleration).
    aba(model, data, q, v, tau);
    const VectorX tau_full = rnea(twin, twin_data, q_full, v_full, G * qdd);
    aba(twin, twin_data, q_full, v_full, tau_full);
    for (int i = 1; i < model.nbodies(); ++i)
      EXPECT_LT((data.a[i].vector() - twin_data.a[i].vector()).norm(), 1e-9) << "body " << i;

    // External wrenches reach the leader through the follower's body.
    std::vector<Force> f_ext(static_cast<std::size_t>(model.nbodies()), Force::Zero());
    for (Force& f : f_ext) f = Force(Vector6(test::randomVector(6, rng)));
    const VectorX h_ext = G.transpose() * rnea(twin, twin_data, q_full, v_full, VectorX::Zero(twin.nv()),
                                               RneaOptions{.external = f_ext});
    EXPECT_LT(test::relativeError(aba(model, data, q, v, tau, f_ext), M_r.llt().solve(tau - h_ext)),
              kMimicExact);

    // Passive forces at the follower's own q and q̇, onto the leader by m (damping m² d).
    VectorX p(model.nv()), p_full(twin.nv());
    passiveJointForces(model, q, v, p, 0.01);
    passiveJointForces(twin, q_full, v_full, p_full, 0.01);
    EXPECT_LT(test::relativeError(p, G.transpose() * p_full), kMimicExact);
  }
}

TEST_P(Mimic, EnergyAndMomentumAreTheTwins) {
  Data data(model), twin_data(twin);
  std::mt19937 rng(8);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  const double T = kineticEnergy(model, data, q, v);
  EXPECT_NEAR(T, kineticEnergy(twin, twin_data, expand(q), G * v), kMimicExact * std::max(1.0, T));
  EXPECT_NEAR(T, 0.5 * v.dot(crba(model, data, q) * v), kMimicExact * std::max(1.0, T));
  const double V = potentialEnergy(model, data, q);
  EXPECT_NEAR(V, potentialEnergy(twin, twin_data, expand(q)), kMimicExact * std::max(1.0, std::abs(V)));
  const Force h = momentum(model, data, q, v, 0, Vector3(0.1, -0.2, 0.3));
  const Force h_twin = momentum(twin, twin_data, expand(q), G * v, 0, Vector3(0.1, -0.2, 0.3));
  EXPECT_LT((h.vector() - h_twin.vector()).norm(), kMimicExact * std::max(1.0, h_twin.vector().norm()));
}

// Central differences: truncation h²/6·|x'''| and rounding ε/h, both ~1e-11 at h = 1e-5 for
// O(1) kinematics and energies; 1e-7 leaves orders of margin (kinematics_test.cpp's bound).
constexpr double kMimicStep = 1e-5;
constexpr double kMimicFd = 1e-7;

TEST_P(Mimic, PowerBalanceOfTheReducedDynamics) {
  // d/dt (T + V) = vᵀ τ along q̈ = FD(q, v, τ): T and V come from the bodies' motion (the
  // kinematics), q̈ from the projected CRBA and RNEA, so this checks one against the other.
  Data data(model);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 4; ++trial) {
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = test::randomVector(model.nv(), rng);
    const VectorX tau = test::randomVector(model.nv(), rng, 2.0);
    // Without the springs' potential (passive forces are not in τ here): V is gravity's only.
    const auto energy = [&](double h) {
      const VectorX qdd = aba(model, data, q, v, tau);
      VectorX qh(model.nq());
      integrate(model, q, VectorX(v * h + 0.5 * h * h * qdd), 1.0, qh);
      const VectorX vh = v + h * qdd;
      double E = kineticEnergy(model, data, qh, vh);
      forwardKinematics(model, data, qh);
      for (int i = 1; i < model.nbodies(); ++i) {
        const Inertia& I = model.inertia(i);
        E -= I.mass * model.gravity().dot(data.X_world[i].point(I.centerOfMass()));
      }
      return E;
    };
    // The Taylor path is off the trajectory by O(h³), which a central difference turns into
    // O(h²) with the state's jerk (large on light fingers): Richardson's step halving cancels
    // it, leaving O(h⁴) and the rounding ε E / h ≲ 1e-9 at h = 1e-4.
    const auto rate = [&](double h) { return (energy(h) - energy(-h)) / (2.0 * h); };
    const double h = 10 * kMimicStep;
    const double power = (4.0 * rate(0.5 * h) - rate(h)) / 3.0;
    EXPECT_NEAR(power, v.dot(tau), kMimicFd * std::max(1.0, std::abs(v.dot(tau)))) << "trial " << trial;
  }
}

TEST_P(Mimic, JacobiansMatchFiniteDifferencesWithTheFollowersMoving) {
  Data data(model);
  std::mt19937 rng(12);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  VectorX qp(model.nq()), qm(model.nq());
  integrate(model, q, v, kMimicStep, qp);
  integrate(model, q, v, -kMimicStep, qm);
  computeJointJacobians(model, data, q);
  Matrix6X J(6, model.nv());
  for (int frame = 1; frame < static_cast<int>(model.frames().size()); ++frame) {
    frameJacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J);
    const Vector6 twist = J * v;
    forwardKinematics(model, data, qp);
    const Transform Xp = framePlacement(model, data, frame);
    forwardKinematics(model, data, qm);
    const Transform Xm = framePlacement(model, data, frame);
    const Vector3 linear = (Xp.translation - Xm.translation) / (2.0 * kMimicStep);
    const Eigen::AngleAxisd turn(Xp.rotation * Xm.rotation.transpose());
    const Vector3 angular = turn.angle() * turn.axis() / (2.0 * kMimicStep);
    EXPECT_LT((twist.tail<3>() - linear).norm(), kMimicFd) << model.frames()[frame].name;
    EXPECT_LT((twist.head<3>() - angular).norm(), kMimicFd) << model.frames()[frame].name;
    computeJointJacobians(model, data, q);  // frameJacobian reads the axes at q
  }
  const Vector3 com_rate = centerOfMassJacobian(model, data, q) * v;
  const Vector3 fd = (centerOfMass(model, data, qp) - centerOfMass(model, data, qm)) / (2.0 * kMimicStep);
  EXPECT_LT((com_rate - fd).norm(), kMimicFd);
  // The linear momentum is the mass times the centre of mass's rate.
  EXPECT_LT((momentum(model, data, q, v).linear - model.totalMass() * com_rate).norm(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Couplings, Mimic,
                         ::testing::Values(MimicCase{Coupling::CrossBranch, JointType::Revolute},
                                           MimicCase{Coupling::SameBranch, JointType::Revolute},
                                           MimicCase{Coupling::All, JointType::Revolute},
                                           MimicCase{Coupling::All, JointType::FreeFlyer}));

TEST(MimicLimits, AFollowersRangeNarrowsItsLeaders) {
  ModelBuilder b;
  JointSpec leader{.name = "leader"};
  leader.limits = {.lower = -1.0, .upper = 1.0, .velocity = 4.0, .effort = 10.0};
  const int l =
      b.addBody("l", 0, leader, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity()));
  JointSpec follower{.name = "follower"};
  follower.limits = {.lower = -0.2, .upper = 2.0, .velocity = 3.0, .effort = 1.0};
  follower.mimic = MimicSpec{"leader", -2.0, 0.4};  // q_L = (q_f − 0.4)/−2 ∈ [−0.8, 0.3]
  b.addBody("f", l, follower, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity()));
  const Model m = b.build();
  const JointLimits c = coupledLimits(m, *m.jointId("leader"));
  EXPECT_DOUBLE_EQ(c.lower, -0.8);
  EXPECT_DOUBLE_EQ(c.upper, 0.3);
  EXPECT_DOUBLE_EQ(c.velocity, 1.5);
  EXPECT_DOUBLE_EQ(c.effort, 10.0);
  std::mt19937 rng(1);
  for (int k = 0; k < 200; ++k) {
    const VectorX q = randomConfiguration(m, rng);
    ASSERT_EQ(q.size(), 1);
    EXPECT_GE(q[0], -0.8);
    EXPECT_LE(q[0], 0.3);
  }
}

/// A builder error's message, or "" if it builds.
std::string mimicBuildError(const std::vector<JointSpec>& joints) {
  ModelBuilder b;
  const Inertia I = Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity());
  try {
    int parent = 0;
    for (const JointSpec& s : joints) parent = b.addBody(s.name, parent, s, I);
    (void)b.build();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

JointSpec mimicSpec(const char* name, JointType type, std::optional<MimicSpec> mimic = std::nullopt) {
  JointSpec s{.name = name, .type = type};
  s.mimic = std::move(mimic);
  return s;
}

TEST(MimicErrors, EachIsRefusedWithItsReason) {
  const JointType R = JointType::Revolute, P = JointType::Prismatic;
  EXPECT_EQ(mimicBuildError({mimicSpec("a", R), mimicSpec("b", R, MimicSpec{"a"})}), "");
  EXPECT_EQ(mimicBuildError({mimicSpec("a", R), mimicSpec("b", R, MimicSpec{"nope"})}),
            "joint 'b': mimics joint 'nope', which does not exist; expected the name of a revolute or "
            "prismatic joint");
  EXPECT_EQ(mimicBuildError({mimicSpec("a", R, MimicSpec{"a"})}),
            "joint 'a': mimics itself; expected another joint");
  EXPECT_EQ(mimicBuildError({mimicSpec("a", R, MimicSpec{"b"}), mimicSpec("b", R, MimicSpec{"a"})}),
            "joint 'a': its mimic chain 'a' -> 'b' -> 'a' loops and never reaches an independent joint");
  EXPECT_EQ(mimicBuildError({mimicSpec("a", R), mimicSpec("b", P, MimicSpec{"a"})}),
            "joint 'b' (prismatic): cannot mimic 'a' (revolute); expected a leader of the same type, so "
            "that the multiplier is a pure number");
  EXPECT_EQ(mimicBuildError({mimicSpec("root", JointType::FreeFlyer), mimicSpec("b", R, MimicSpec{"root"})}),
            "joint 'b' (revolute): cannot mimic 'root' (floating); expected a leader of the same type, so "
            "that the multiplier is a pure number");
  EXPECT_EQ(mimicBuildError({mimicSpec("a", R), mimicSpec("b", JointType::Planar, MimicSpec{"a"})}),
            "joint 'b' (mimic of 'a'): a planar joint cannot mimic; expected a revolute or prismatic joint");
  EXPECT_EQ(mimicBuildError({mimicSpec("a", R), mimicSpec("b", R, MimicSpec{"a", 0.0, 0.0})}),
            "joint 'b' (mimic of 'a'): multiplier 0; expected a finite, non-zero number (0 would weld it: "
            "make it fixed)");
  EXPECT_EQ(
      mimicBuildError({mimicSpec("a", R),
                       mimicSpec("b", R, MimicSpec{"a", 1.0, std::numeric_limits<double>::infinity()})}),
      "joint 'b' (mimic of 'a'): offset inf; expected a finite number");
  JointSpec a = mimicSpec("a", R), b = mimicSpec("b", R, MimicSpec{"a", 1.0, 0.0});
  a.limits.lower = 0.0;
  a.limits.upper = 1.0;
  b.limits.lower = 2.0;
  b.limits.upper = 3.0;
  EXPECT_EQ(
      mimicBuildError({a, b}),
      "joint 'b': its limits [2, 3] at multiplier 1 and offset 0 leave leader 'a' no position within its "
      "own limits");
}

TEST(MimicModel, CopiesAndVariantsKeepTheCoupling) {
  const Model m = gripper(Coupling::All, JointType::Revolute, true);
  const Model g = m.withGravity(Vector3(0.0, 0.0, -1.62));
  EXPECT_EQ(g.independentModel().gravity(), Vector3(0.0, 0.0, -1.62));
  const Model heavy = m.withInertia(3, Inertia::fromCenterOfMass(9.0, Vector3::Zero(), Matrix3::Identity()));
  EXPECT_EQ(heavy.independentModel().inertia(3).mass, 9.0);
  EXPECT_EQ(heavy.totalMass(), heavy.independentModel().totalMass());
  // A copied Data is its own workspace: the copy computes the same, the original unchanged.
  Data data(m);
  std::mt19937 rng(2);
  const VectorX q = randomConfiguration(m, rng);
  crba(m, data, q);
  Data copy = data;
  const MatrixX M = data.M;
  crba(m, copy, randomConfiguration(m, rng));
  EXPECT_EQ(data.M, M);
  EXPECT_NE(&copy.independent.front(), &data.independent.front());
  // A model without mimic is its own independent tree, with the identity map.
  const Model plain = gripper(Coupling::All, JointType::Revolute, false);
  EXPECT_EQ(&plain.independentModel(), &plain);
  EXPECT_EQ(mimicVelocityMap(plain), MatrixX::Identity(plain.nv(), plain.nv()));
}

}  // namespace
}  // namespace freefloat
