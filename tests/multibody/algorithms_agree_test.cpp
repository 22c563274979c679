// Independent algorithms must agree: CRBA, NE0 columns (III.86), ABA, CRBA + Cholesky,
// RNEA, on random branched trees with a free-flyer, planar or fixed root and rotors on.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/forward_dynamics.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "test_support.hpp"

namespace freefloat {
namespace {

// Double rounding through ~10² flops per entry on trees of ≤ 25 bodies with condition
// numbers ≲ 10⁴: errors stay near 1e-13; the bar is 1e-10 relative.
constexpr double kAgree = 1e-10;

class AlgorithmsAgree : public ::testing::TestWithParam<RandomTreeOptions> {};

TEST_P(AlgorithmsAgree, CrbaEqualsNe0ColumnsAndIsSymmetricPositiveDefinite) {
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = randomConfiguration(model, rng);
    const MatrixX M_crba = crba(model, data, q);
    const MatrixX M_ne0 = massMatrixByNe0Columns(model, data, q);
    EXPECT_LT(test::relativeError(M_crba, M_ne0), kAgree);
    EXPECT_LT(test::relativeError(M_crba, M_crba.transpose()), 1e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixX>(M_crba).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(AlgorithmsAgree, AbaEqualsCrbaCholeskyAndRneaInvertsIt) {
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed + 100);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = test::randomVector(model.nv(), rng, 2.0);
    const VectorX tau = test::randomVector(model.nv(), rng, 5.0);
    const VectorX qdd_aba = aba(model, data, q, v, tau);
    const VectorX qdd_chol = forwardDynamicsCholesky(model, data, q, v, tau);
    EXPECT_LT(test::relativeError(qdd_aba, qdd_chol), kAgree);
    const VectorX tau_back = rnea(model, data, q, v, qdd_aba);
    EXPECT_LT(test::relativeError(tau_back, tau), kAgree);
  }
}

TEST_P(AlgorithmsAgree, NonlinearEffectsAndGravityAreRneaSlices) {
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed + 200);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng, 2.0);
  const VectorX a = test::randomVector(model.nv(), rng, 2.0);
  const VectorX tau = rnea(model, data, q, v, a);
  const MatrixX Mfull = crba(model, data, q);
  const VectorX nle = nonLinearEffects(model, data, q, v);
  EXPECT_LT(test::relativeError(Mfull * a + nle, tau), kAgree);
  const VectorX g = generalizedGravity(model, data, q);
  const VectorX c = rnea(model, data, q, v, VectorX::Zero(model.nv()), {.gravity = Vector3::Zero()});
  EXPECT_LT(test::relativeError(c + g, nle), kAgree);
}

TEST_P(AlgorithmsAgree, KineticEnergyIsHalfVMV) {
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed + 300);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng, 2.0);
  const double T = kineticEnergy(model, data, q, v);
  const MatrixX M = crba(model, data, q);
  EXPECT_NEAR(T, 0.5 * v.dot(M * v), kAgree * std::max(1.0, T));
}

TEST_P(AlgorithmsAgree, ExternalWrenchesEnterAsJacobianTranspose) {
  // RNEA with a wrench f on body b equals RNEA without it minus J_bᵀ f (virtual work).
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed + 400);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng, 1.0);
  const VectorX a = test::randomVector(model.nv(), rng, 1.0);
  std::vector<Force> fext(static_cast<std::size_t>(model.nbodies()));
  const int b = model.nbodies() - 1;
  fext[static_cast<std::size_t>(b)] = Force(test::randomVector(6, rng, 3.0).head<6>());
  const VectorX tau_free = rnea(model, data, q, v, a);
  const VectorX tau_ext = rnea(model, data, q, v, a, {.external = fext});
  // The body's spatial velocity is J_local v: power balance fᵀ(J v) for every v.
  crba(model, data, q);  // fills data.J (world) and data.X_world
  Matrix6X J = Matrix6X::Zero(6, model.nv());
  for (int k = 0; k < model.nv(); ++k) {
    bool ancestor = false;
    for (int i = b; i > 0; i = model.parent(i))
      ancestor = ancestor || (k >= model.joint(i).idx_v && k < model.joint(i).idx_v + model.joint(i).nv);
    if (ancestor) J.col(k) = data.X_world[b].actInv(Motion(Vector6(data.J.col(k)))).vector();
  }
  const VectorX expected = tau_free - J.transpose() * fext[static_cast<std::size_t>(b)].vector();
  EXPECT_LT(test::relativeError(tau_ext, expected), kAgree);
  // ABA with the same wrench inverts it.
  const VectorX qdd = aba(model, data, q, v, tau_ext, fext);
  EXPECT_LT(test::relativeError(qdd, a), kAgree * 10);
}

INSTANTIATE_TEST_SUITE_P(RandomTrees, AlgorithmsAgree, ::testing::ValuesIn(test::agreementTrees()),
                         [](const auto& info) {
                           return std::string(toString(info.param.root)) + "_seed" +
                                  std::to_string(info.param.seed);
                         });

TEST(AlgorithmsAgree, RnaWithBaseMotionEqualsAFloatingBaseWithThatMotion) {
  // NE0's base motion input: a fixed-base tree carried by a moving base behaves as the same
  // tree on a free-flyer root whose velocity and acceleration are those of the base.
  RandomTreeOptions o;
  o.root = JointType::FreeFlyer;
  o.seed = 11;
  o.planar_joints = false;
  const Model floating = randomTree(o);
  Data df(floating);
  std::mt19937 rng(5);
  VectorX q = randomConfiguration(floating, rng);
  q.head<7>() << 0, 0, 0, 0, 0, 0, 1;  // base frame at the world origin
  const VectorX v = test::randomVector(floating.nv(), rng);
  const VectorX a = test::randomVector(floating.nv(), rng);
  const VectorX tau_f = rnea(floating, df, q, v, a);
  // The same tree with the root welded: rebuild by hand from the floating model.
  ModelBuilder b("welded");
  b.setGravity(floating.gravity());
  std::vector<int> id(static_cast<std::size_t>(floating.nbodies()), 0);
  id[1] = b.addFixedBody(floating.bodyName(1), 0, floating.joint(1).placement, Inertia::Zero());
  for (int i = 2; i < floating.nbodies(); ++i) {
    const Joint& j = floating.joint(i);
    JointSpec s{j.name, j.type,          j.placement,  j.axis,       j.armature, 0,
                0,      j.rotor_inertia, j.gear_ratio, j.compliance, j.limits,   {}};
    id[static_cast<std::size_t>(i)] =
        b.addBody(floating.bodyName(i), id[static_cast<std::size_t>(j.parent)], s, floating.inertia(i));
  }
  const Model fixed = b.build();
  Data dx(fixed);
  ASSERT_EQ(fixed.nv(), floating.nv() - 6);
  // Base velocity [v; ω] in the base frame, as the free-flyer's; spatial order [ω; v].
  // Body 1 sits at the root joint's placement; the base motion is given in world coordinates.
  const Transform& X_W1 = floating.joint(1).placement;
  const Motion v0 = X_W1.act(Motion(v.segment<3>(3), v.head<3>()));
  const Motion a0 = X_W1.act(Motion(a.segment<3>(3), a.head<3>()));
  const VectorX tau_x = rnea(fixed, dx, q.tail(fixed.nq()), v.tail(fixed.nv()), a.tail(fixed.nv()),
                             {.base_velocity = v0, .base_acceleration = a0});
  EXPECT_LT(test::relativeError(tau_x, tau_f.tail(fixed.nv())), kAgree);
}

}  // namespace
}  // namespace freefloat
