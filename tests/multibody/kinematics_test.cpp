// Jacobians, centre of mass and momentum against finite differences of the kinematics.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/jacobian.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "test_support.hpp"

namespace freefloat {
namespace {

// Central differences on the manifold: truncation error h²/6·|x'''| ~ 1e-11 and rounding
// ε/h ~ 1e-11 at h = 1e-5 for O(1) kinematics; 1e-7 leaves two orders of margin.
constexpr double kStep = 1e-5;
constexpr double kFd = 1e-7;

/// (f(q ⊕ h v) − f(q ⊕ −h v)) / 2h for a configuration-valued function f.
template <class F>
auto centralDifference(const Model& model, const VectorX& q, const VectorX& v, F f) {
  VectorX qp(model.nq()), qm(model.nq());
  integrate(model, q, v, kStep, qp);
  integrate(model, q, v, -kStep, qm);
  return ((f(qp) - f(qm)) / (2.0 * kStep)).eval();
}

class Kinematics : public ::testing::TestWithParam<RandomTreeOptions> {};

TEST_P(Kinematics, FrameJacobiansMatchVelocitiesAndFiniteDifferences) {
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  computeJointJacobians(model, data, q);
  for (int frame = 1; frame < static_cast<int>(model.frames().size()); ++frame) {
    Matrix6X J_world(6, model.nv()), J_aligned(6, model.nv()), J_local(6, model.nv());
    frameJacobian(model, data, frame, ReferenceFrame::World, J_world);
    frameJacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J_aligned);
    frameJacobian(model, data, frame, ReferenceFrame::Local, J_local);
    const Transform X_WF = framePlacement(model, data, frame);

    // The frame's origin moves, and its axes turn, as the finite difference of its placement.
    const VectorX dp = centralDifference(model, q, v, [&](const VectorX& qq) {
      Data d(model);
      forwardKinematics(model, d, qq);
      return VectorX(framePlacement(model, d, frame).translation);
    });
    EXPECT_LT(test::relativeError((J_aligned * v).tail<3>(), dp), kFd) << model.frames()[frame].name;
    const VectorX dR = centralDifference(model, q, v, [&](const VectorX& qq) {
      Data d(model);
      forwardKinematics(model, d, qq);
      const Matrix3 R = framePlacement(model, d, frame).rotation;
      return VectorX(Eigen::Map<const VectorX>(R.data(), 9));
    });
    const Matrix3 Rdot = Eigen::Map<const Matrix3>(dR.data());
    const Matrix3 W = Rdot * X_WF.rotation.transpose();  // [ω]x in world
    const Vector3 w_fd(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT(test::relativeError((J_aligned * v).head<3>(), w_fd), kFd);

    // The three expressions are one velocity seen from three places.
    const Motion V_world(Vector6(J_world * v));
    EXPECT_LT(test::relativeError(J_local * v, X_WF.actInv(V_world).vector()), 1e-12);
  }
  // The joint Jacobian gives each body's velocity, as the velocity recursion does.
  Data d2(model);
  forwardKinematics(model, d2, q, v);
  const Matrix6X J = data.J;
  for (int b = 1; b < model.nbodies(); ++b) {
    const int frame = *model.frameId(model.bodyName(b));
    Matrix6X Jb(6, model.nv());
    frameJacobian(model, data, frame, ReferenceFrame::Local, Jb);
    EXPECT_LT(test::relativeError(Jb * v, d2.v[b].vector()), 1e-12);
  }
}

TEST_P(Kinematics, CenterOfMassJacobianMatchesFiniteDifferences) {
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed + 1);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  const auto Jcom = centerOfMassJacobian(model, data, q);
  const Vector3 com_from_jacobian_pass = data.com;
  EXPECT_LT(test::relativeError(com_from_jacobian_pass, centerOfMass(model, data, q)), 1e-13);
  const VectorX dcom = centralDifference(model, q, v, [&](const VectorX& qq) {
    Data d(model);
    return VectorX(centerOfMass(model, d, qq));
  });
  EXPECT_LT(test::relativeError(Jcom * v, dcom), kFd);
}

TEST_P(Kinematics, LinearMomentumIsMassTimesCenterOfMassVelocity) {
  // IV.1 (corrected): p = Σ m ṙ_cm = M ṙ_com.
  const Model model = randomTree(GetParam());
  Data data(model);
  std::mt19937 rng(GetParam().seed + 2);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  const Force h = momentum(model, data, q, v);
  const VectorX dcom = centralDifference(model, q, v, [&](const VectorX& qq) {
    Data d(model);
    return VectorX(centerOfMass(model, d, qq));
  });
  EXPECT_LT(test::relativeError(h.linear, model.totalMass() * dcom), kFd * 10);
}

TEST_P(Kinematics, MomentumAndEnergiesFromOneKinematicsPassAreTheSame) {
  // The overloads on const Data (what the run loop publishes from one pass) repeat no kinematics
  // and give the very same numbers.
  const Model model = randomTree(GetParam());
  Data data(model), fresh(model);
  std::mt19937 rng(GetParam().seed + 4);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  const Vector3 point(0.3, -0.2, 0.1);
  forwardKinematics(model, data, q, v);
  const Data& kinematics = data;
  EXPECT_EQ(momentum(model, kinematics, v, 1, point).vector(),
            momentum(model, fresh, q, v, 1, point).vector());
  EXPECT_EQ(kineticEnergy(model, kinematics, v), kineticEnergy(model, fresh, q, v));
  EXPECT_EQ(potentialEnergy(model, kinematics, q), potentialEnergy(model, fresh, q));
}

TEST_P(Kinematics, AngularMomentumMatchesPointMassSumsOfDisplacements) {
  // IV.2 from first principles: each body is replaced by point masses at its inertia's
  // equivalent ±principal-axis points (same m, c, I); h = Σ m_k r_k × ṙ_k with ṙ_k by
  // finite differences. Rotors are left out here (their spin has no displacement).
  RandomTreeOptions o = GetParam();
  o.rotors = false;
  const Model model = randomTree(o);
  Data data(model);
  std::mt19937 rng(o.seed + 3);
  const VectorX q = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  const Vector3 point(0.3, -0.2, 0.5);
  const Force h = momentum(model, data, q, v, 0, point);

  // Six point masses m/6 at c ± d_k e_k (principal axes e_k) reproduce m, c and I_c when
  // d_k² = 3 (tr I/2 − I_k) / m... (I_k principal): Σ (m/6)·2 d_j² over j ≠ k = I_k.
  auto points = [&](const VectorX& qq) {
    Data d(model);
    forwardKinematics(model, d, qq);
    VectorX out(Eigen::Index{18} * (model.nbodies() - 1));  // six points of 3 coordinates a body
    int n = 0;
    for (int b = 1; b < model.nbodies(); ++b) {
      const Inertia& I = model.inertia(b);
      const Eigen::SelfAdjointEigenSolver<Matrix3> eig(I.rotationalAboutCenterOfMass());
      const Vector3& Ik = eig.eigenvalues();
      const double half_trace = 0.5 * Ik.sum();
      for (int k = 0; k < 3; ++k) {
        const double dk = std::sqrt(3.0 * (half_trace - Ik[k]) / I.mass);
        for (double s : {-1.0, 1.0}) {
          out.segment<3>(3 * Eigen::Index{n++}) =
              d.X_world[b].point(I.centerOfMass() + s * dk * eig.eigenvectors().col(k));
        }
      }
    }
    return out;
  };
  const VectorX r = points(q);
  const VectorX rdot = centralDifference(model, q, v, points);
  Vector3 L = Vector3::Zero(), p = Vector3::Zero();
  int n = 0;
  for (int b = 1; b < model.nbodies(); ++b)
    for (int k = 0; k < 6; ++k, ++n) {
      const double m = model.inertia(b).mass / 6.0;
      L += m * (r.segment<3>(3 * Eigen::Index{n}) - point).cross(rdot.segment<3>(3 * Eigen::Index{n}));
      p += m * rdot.segment<3>(3 * Eigen::Index{n});
    }
  EXPECT_LT(test::relativeError(h.angular, L), kFd * 10);
  EXPECT_LT(test::relativeError(h.linear, p), kFd * 10);
}

TEST_P(Kinematics, IntegrateAndDifferenceAreInverse) {
  const Model model = randomTree(GetParam());
  std::mt19937 rng(GetParam().seed + 4);
  const VectorX q0 = randomConfiguration(model, rng);
  const VectorX v = test::randomVector(model.nv(), rng);
  VectorX q1(model.nq()), back(model.nv());
  integrate(model, q0, v, 0.7, q1);
  difference(model, q0, q1, back);
  EXPECT_LT(test::relativeError(back, 0.7 * v), 1e-12);
  for (int i = 1; i < model.nbodies(); ++i)
    if (model.joint(i).type == JointType::FreeFlyer)
      EXPECT_NEAR(q1.segment<4>(model.joint(i).idx_q + 3).norm(), 1.0, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(RandomTrees, Kinematics, ::testing::ValuesIn(test::agreementTrees()),
                         [](const auto& info) {
                           return std::string(toString(info.param.root)) + "_seed" +
                                  std::to_string(info.param.seed);
                         });

}  // namespace
}  // namespace freefloat
