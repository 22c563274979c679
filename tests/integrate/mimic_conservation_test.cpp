// A free-floating gripper whose fingers mimic each other, unforced and frictionless: its
// energy (with the follower's spring) and momentum are kept to the accuracy the integrator's
// own state error implies (the bound of conservation_test.cpp), under RK4 through the mimic
// model's reduced dynamics. A wrong coupling (M_r or h_r off Gᵀ M G, Gᵀ h) would drift by
// orders more.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "multibody/mimic_models.hpp"
#include "multibody/test_support.hpp"
#include "test_systems.hpp"

namespace freefloat {
namespace {

/// Energy, world linear and angular momentum (about 0) of the gripper at x = [q; v].
VectorX gripperInvariants(const Model& model, Data& data, const VectorX& x) {
  const VectorX q = x.head(model.nq()), v = x.tail(model.nv());
  const Force h = momentum(model, data, q, v);
  VectorX I(7);
  I << kineticEnergy(model, data, q, v) + potentialEnergy(model, data, q), h.linear, h.angular;
  return I;
}

TEST(MimicConservation, EnergyAndMomentumOfAFreeFloatingGripperWithRungeKutta4) {
  // No gravity (an external force) and no friction: all three invariants are kept.
  const Model model =
      test::gripper(test::Coupling::All, JointType::FreeFlyer, true, false).withGravity(Vector3::Zero());
  test::MultibodySystem system(model);
  Data data(model);
  std::mt19937 rng(4);
  const VectorX q0 = randomConfiguration(model, rng);
  const VectorX v0 = test::randomVector(model.nv(), rng, 3.0);
  auto tight = test::make(IntegratorKind::DormandPrince5, 0.0, 1e-13, 1e-13);
  const double T = 5.0;
  const VectorX x_ref = test::run(*tight, system, q0, v0, T, T);
  const VectorX I0 = gripperInvariants(model, data, test::stack(q0, v0));
  const MatrixX J = test::centralDifferenceJacobian(
      [&](const VectorX& x_) { return gripperInvariants(model, data, x_); }, x_ref);
  double previous_energy = 0.0;
  for (double h : {2e-2, 1e-2}) {
    auto rk4 = test::make(IntegratorKind::RungeKutta4, h);
    const VectorX x = test::run(*rk4, system, q0, v0, T, 0.04);  // periods of whole steps
    const VectorX IT = gripperInvariants(model, data, x);
    const double dx = (x - x_ref).norm();
    // |ΔI| ≤ ‖∂I/∂x‖ ‖Δx‖ (1.5 for the second-order term), over the reference's own drift
    // and the rounding of a few thousand steps.
    const double floor = 1e-11;
    const double energy = std::abs(IT[0] - I0[0]), linear = (IT.segment<3>(1) - I0.segment<3>(1)).norm();
    const double angular = (IT.segment<3>(4) - I0.segment<3>(4)).norm();
    std::cout << "mimic gripper rk4 h " << h << ": |Δx| " << dx << ", energy " << energy << ", linear "
              << linear << ", angular " << angular << "\n";
    EXPECT_LE(energy, 1.5 * J.row(0).norm() * dx + floor) << h;
    EXPECT_LE(linear, 1.5 * J.middleRows(1, 3).norm() * dx + floor) << h;
    EXPECT_LE(angular, 1.5 * J.middleRows(4, 3).norm() * dx + floor) << h;
    if (previous_energy > 0.0) EXPECT_GT(previous_energy, 8 * energy) << "fourth order";
    previous_energy = energy;
  }
}

}  // namespace
}  // namespace freefloat
