// A torque-free tumbling body: its quaternion stays unit to rounding, and its energy and
// momentum are kept to the accuracy that the method's state error at that step implies.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "test_systems.hpp"

namespace freefloat {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(Conservation, QuaternionStaysUnitToRounding) {
  // Normalising after every step leaves |‖quat‖ − 1| at the rounding of one normalisation.
  for (IntegratorKind kind :
       {IntegratorKind::RungeKutta4, IntegratorKind::DormandPrince5, IntegratorKind::Rosenbrock2}) {
    test::MultibodySystem system(test::tumblingBody());
    auto [q, v] = test::tumblingState(system.model());
    auto integrator = test::make(kind, 1e-3, 1e-8, 1e-8);
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i) {  // 10 s in 1 ms control periods
      integrator->advance(system, i * 1e-3, (i + 1) * 1e-3, q, v);
      worst = std::max(worst, std::abs(q.segment<4>(3).norm() - 1.0));
    }
    EXPECT_LE(worst, 4 * kEps) << toString(kind);
  }
}

/// Invariants of the torque-free body: energy, world linear and angular momentum (about 0).
VectorX invariants(const Model& model, Data& data, const VectorX& x) {
  const VectorX q = x.head(model.nq()), v = x.tail(model.nv());
  const Force h = momentum(model, data, q, v);
  VectorX I(7);
  I << kineticEnergy(model, data, q, v), h.linear, h.angular;
  return I;
}

struct Drift {
  double energy, linear, angular;  // |I(T) − I(0)| of each invariant
  double energy_bound, linear_bound, angular_bound;
};

// A smooth invariant moves by at most ‖∂I/∂x‖ ‖Δx‖ (+ O(‖Δx‖²)) when the state is off by Δx:
// with Δx the method's own global error at T, measured against a tight reference, this is
// the accuracy the method and step can promise. 1.5 covers the second-order term.
Drift drift(IntegratorKind kind, double h, double T) {
  test::MultibodySystem system(test::tumblingBody());
  const Model& model = system.model();
  Data data(model);
  const auto [q0, v0] = test::tumblingState(model);
  auto integrator = test::make(kind, h, 1e-8, 1e-8);
  const VectorX x = test::run(*integrator, system, q0, v0, T, 0.1);
  auto tight = test::make(IntegratorKind::DormandPrince5, 0.0, 1e-13, 1e-13);
  const VectorX x_ref = test::run(*tight, system, q0, v0, T, T);
  const VectorX I0 = invariants(model, data, test::stack(q0, v0)), IT = invariants(model, data, x);
  const MatrixX J =
      test::centralDifferenceJacobian([&](const VectorX& x_) { return invariants(model, data, x_); }, x_ref);
  const double dx = (x - x_ref).norm();
  Drift d{};
  d.energy = std::abs(IT[0] - I0[0]);
  d.linear = (IT.segment<3>(1) - I0.segment<3>(1)).norm();
  d.angular = (IT.segment<3>(4) - I0.segment<3>(4)).norm();
  // The reference's own drift (≲ 1e-12) and the rounding of 10⁴ steps are the floor.
  const double floor = 1e-11;
  d.energy_bound = 1.5 * J.row(0).norm() * dx + floor;
  d.linear_bound = 1.5 * J.middleRows(1, 3).norm() * dx + floor;
  d.angular_bound = 1.5 * J.middleRows(4, 3).norm() * dx + floor;
  std::cout << toString(kind) << " h " << h << ": |Δx| " << dx << ", energy " << d.energy << " (≤ "
            << d.energy_bound << "), linear " << d.linear << " (≤ " << d.linear_bound << "), angular "
            << d.angular << " (≤ " << d.angular_bound << ")\n";
  return d;
}

void expectWithinBounds(const Drift& d, const char* what) {
  EXPECT_LE(d.energy, d.energy_bound) << what;
  EXPECT_LE(d.linear, d.linear_bound) << what;
  EXPECT_LE(d.angular, d.angular_bound) << what;
}

TEST(Conservation, EnergyAndMomentumOfATorqueFreeBodyWithRungeKutta4) {
  const Drift coarse = drift(IntegratorKind::RungeKutta4, 0.02, 20.0);
  const Drift fine = drift(IntegratorKind::RungeKutta4, 0.01, 20.0);
  expectWithinBounds(coarse, "rk4 h = 20 ms");
  expectWithinBounds(fine, "rk4 h = 10 ms");
  // Fourth order: halving h divides each drift by ≈ 16; ask for 8 (order 3 would give 8 only
  // with a lucky constant).
  EXPECT_GT(coarse.energy, 8 * fine.energy);
  EXPECT_GT(coarse.angular, 8 * fine.angular);
}

TEST(Conservation, EnergyAndMomentumOfATorqueFreeBodyWithRosenbrock2) {
  const Drift coarse = drift(IntegratorKind::Rosenbrock2, 2e-3, 20.0);
  const Drift fine = drift(IntegratorKind::Rosenbrock2, 1e-3, 20.0);
  expectWithinBounds(coarse, "ros2 h = 2 ms");
  expectWithinBounds(fine, "ros2 h = 1 ms");
  EXPECT_GT(coarse.energy, 3 * fine.energy);  // second order: ≈ 4
  EXPECT_GT(coarse.angular, 3 * fine.angular);
}

TEST(Conservation, EnergyAndMomentumOfATorqueFreeBodyWithDormandPrince) {
  expectWithinBounds(drift(IntegratorKind::DormandPrince5, 1e-3, 20.0), "dopri5 rtol 1e-8");
}

}  // namespace
}  // namespace freefloat
