// The stiff sensor spring: where RK4's stability region ends (ω h > 2.8) it blows up, while
// ROS2 (L-stable) stays bounded and damps; and ROS2's eliminated W solve equals the dense 2n one.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <iostream>

#include "freefloat/integrate/rosenbrock.hpp"
#include "test_systems.hpp"

namespace freefloat {
namespace {

// 1 kg on 10⁶ N/m, ζ = 0.05: ω = 1000 rad/s. At h = 10 ms, ω h = 10.
constexpr double kStiffMass = 1.0, kStiffSpring = 1e6, kStiffOmega = 1000.0, kStiffZeta = 0.05;
constexpr double kStiffDamping = 2.0 * kStiffZeta * kStiffOmega * kStiffMass, kStep = 0.01;

double springEnergy(const VectorX& q, const VectorX& v) {
  return 0.5 * kStiffMass * v[0] * v[0] + 0.5 * kStiffSpring * q[0] * q[0];
}

TEST(Stiff, RungeKutta4DivergesBeyondItsStabilityLimit) {
  // |R(hλ)| ≈ |hλ|⁴/24 ≈ 400 per step at hλ = 10 e^(±i 93°): the energy grows ~10⁵ per step.
  test::MultibodySystem system(test::springMass(kStiffMass, kStiffSpring, kStiffDamping));
  VectorX q(1), v(1);
  q << 1e-3;
  v << 0.0;
  const double E0 = springEnergy(q, v);
  auto rk4 = test::make(IntegratorKind::RungeKutta4, kStep);
  bool diverged = false;
  try {
    for (int i = 0; i < 200 && !diverged; ++i) {
      rk4->advance(system, i * kStep, (i + 1) * kStep, q, v);
      diverged = springEnergy(q, v) > 1e12 * E0;
      if (diverged)
        std::cout << "rk4: energy ×" << springEnergy(q, v) / E0 << " after " << i + 1 << " steps\n";
    }
  } catch (const IntegrationError& e) {
    std::cout << e.what() << '\n';
    diverged = true;
  }
  EXPECT_TRUE(diverged);
}

TEST(Stiff, Rosenbrock2StaysBoundedAndDecays) {
  test::MultibodySystem system(test::springMass(kStiffMass, kStiffSpring, kStiffDamping));
  VectorX q(1), v(1);
  q << 1e-3;
  v << 0.0;
  const double E0 = springEnergy(q, v);
  auto ros2 = test::make(IntegratorKind::Rosenbrock2, kStep);
  double worst = 0.0;
  const int n = 100;  // 1 s
  for (int i = 0; i < n; ++i) {
    ros2->advance(system, i * kStep, (i + 1) * kStep, q, v);
    worst = std::max(worst, springEnergy(q, v));
  }
  // |R(z)| = |1 − (2γ − 1) z| / |1 − γ z|² ≈ 0.08 < 1 at z = hλ: never any growth, and more
  // damping than the physics' own e^(−ζωh) = 0.61 per step, so the energy falls at least as
  // fast as the true e^(−2ζωt).
  std::cout << "ros2: max energy / E0 " << worst / E0 << ", final " << springEnergy(q, v) / E0 << '\n';
  EXPECT_LE(worst, E0);
  EXPECT_LE(springEnergy(q, v), E0 * std::exp(-2.0 * kStiffZeta * kStiffOmega * n * kStep));
}

/// ẋ = f(x) for the system, as the integrators see it.
VectorX rate(SecondOrderSystem& system, const VectorX& x) {
  const Model& model = system.model();
  const int nq = model.nq(), nv = model.nv();
  VectorX xdot(nq + nv), qdd(nv);
  configurationRate(model, x.head(nq), x.tail(nv), xdot.head(nq));
  system.acceleration(0.0, x.head(nq), x.tail(nv), qdd);
  xdot.tail(nv) = qdd;
  return xdot;
}

/// J = [[0, E], [−M⁻¹ K_q, −M⁻¹ D]] assembled densely from stiffApproximation at x: E by its
/// columns configurationRate(q, eᵢ), K_q putting k[i] on the q index of velocity index i.
MatrixX denseJacobian(SecondOrderSystem& system, const VectorX& x) {
  const Model& model = system.model();
  const int nq = model.nq(), nv = model.nv();
  MatrixX M(nv, nv), E(nq, nv), Kq = MatrixX::Zero(nv, nq);
  VectorX k(nv), d(nv);
  system.stiffApproximation(x.head(nq), x.tail(nv), M, k, d);
  for (int i = 0; i < nv; ++i) configurationRate(model, x.head(nq), VectorX::Unit(nv, i), E.col(i));
  for (int b = 1; b < model.nbodies(); ++b) {
    const Joint& j = model.joint(b);
    if (j.nq == j.nv)
      for (int c = 0; c < j.nv; ++c) Kq(j.idx_v + c, j.idx_q + c) = k[j.idx_v + c];
  }
  MatrixX J = MatrixX::Zero(nq + nv, nq + nv);
  J.topRightCorner(nq, nv) = E;
  const Eigen::PartialPivLU<MatrixX> lu(M);
  J.bottomLeftCorner(nv, nq) = -lu.solve(Kq);
  J.bottomRightCorner(nv, nv) = -lu.solve(MatrixX(d.asDiagonal()));
  return J;
}

/// One ROS2 step with W = I − γ h J solved as a dense 2n system.
VectorX denseRos2Step(SecondOrderSystem& system, const VectorX& x0, double h) {
  const int n = static_cast<int>(x0.size());
  const MatrixX W = MatrixX::Identity(n, n) - Rosenbrock2::kGamma * h * denseJacobian(system, x0);
  const Eigen::FullPivLU<MatrixX> lu(W);
  const VectorX k1 = lu.solve(rate(system, x0));
  const VectorX k2 = lu.solve(rate(system, x0 + h * k1) - 2.0 * k1);
  VectorX x1 = x0 + 1.5 * h * k1 + 0.5 * h * k2;
  normalize(system.model(), x1.head(system.model().nq()));
  return x1;
}

VectorX integratorStep(SecondOrderSystem& system, VectorX q, VectorX v, double h) {
  auto ros2 = test::make(IntegratorKind::Rosenbrock2, h);
  ros2->advance(system, 0.0, h, q, v);
  return test::stack(q, v);
}

TEST(Stiff, EliminatedWSolveEqualsTheDenseOneOnALinearSystem) {
  test::MultibodySystem system(test::prismaticChain());
  VectorX q(3), v(3);
  q << 0.01, -0.02, 0.015;
  v << 0.3, 0.1, -0.2;
  const VectorX x0 = test::stack(q, v);
  // The system is linear (constant M, springs and dampers only): J is its exact Jacobian.
  const MatrixX J = denseJacobian(system, x0);
  MatrixX J_fd(6, 6);
  for (int i = 0; i < 6; ++i) {
    const double d = 1e-6;
    J_fd.col(i) =
        (rate(system, x0 + d * VectorX::Unit(6, i)) - rate(system, x0 - d * VectorX::Unit(6, i))) / (2 * d);
  }
  EXPECT_LT((J - J_fd).norm(), 1e-6 * J.norm());  // central differences of a linear map: rounding only
  for (double h : {1e-4, 1e-2, 1.0}) {            // from non-stiff to γ²h²k/m ≈ 10⁴
    const VectorX dense = denseRos2Step(system, x0, h), eliminated = integratorStep(system, q, v, h);
    std::cout << "linear chain, h " << h << ": |eliminated − dense| " << (eliminated - dense).norm() << '\n';
    EXPECT_LT((eliminated - dense).norm(), 1e-12 * std::max(1.0, dense.norm())) << "h = " << h;
  }
}

TEST(Stiff, EliminatedWSolveEqualsTheDenseOneOnAFloatingTree) {
  // Free-flyer (E has R and the quaternion rate), planar and sprung 1-DOF joints: J is only an
  // approximation here, but both solves must use the same one.
  for (unsigned seed : {1u, 2u, 3u}) {
    test::MultibodySystem system(test::floatingTree(seed));
    std::mt19937 rng(seed);
    const VectorX q = randomConfiguration(system.model(), rng);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    VectorX v(system.model().nv());
    for (auto& e : v) e = u(rng);
    for (double h : {1e-3, 0.1}) {
      const VectorX dense = denseRos2Step(system, test::stack(q, v), h),
                    eliminated = integratorStep(system, q, v, h);
      std::cout << "tree " << seed << ", h " << h << ": |eliminated − dense| " << (eliminated - dense).norm()
                << '\n';
      EXPECT_LT((eliminated - dense).norm(), 1e-10 * std::max(1.0, dense.norm()))
          << "seed " << seed << ", h " << h;
    }
  }
}

}  // namespace
}  // namespace freefloat
