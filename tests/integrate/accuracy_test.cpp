// Accuracy as the theory predicts it: the observed order of convergence on smooth nonlinear
// systems, the error against a closed form, and DOPRI5 meeting the tolerance it is given.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "freefloat/integrate/dormand_prince.hpp"
#include "freefloat/integrate/rosenbrock.hpp"
#include "test_systems.hpp"

namespace freefloat {
namespace {

using test::MultibodySystem;

/// (q, v) at T by DOPRI5 at rtol = atol = 1e-13: its global error (≲ 1e-11 here, checked
/// against rtol = 1e-12 below) is far below the finest fixed-step error we measure (≳ 1e-9).
VectorX reference(SecondOrderSystem& system, const VectorX& q, const VectorX& v, double T) {
  auto dopri = test::make(IntegratorKind::DormandPrince5, 0.0, 1e-13, 1e-13);
  return test::run(*dopri, system, q, v, T, T);
}

/// log₂ of the error ratio for h and h/2, over three halvings from h0.
std::vector<double> observedOrders(IntegratorKind kind, SecondOrderSystem& system, const VectorX& q,
                                   const VectorX& v, double T, double h0, const VectorX& x_ref) {
  std::vector<double> errors, orders;
  for (int level = 0; level < 4; ++level) {
    auto integrator = test::make(kind, h0 / std::pow(2.0, level));
    errors.push_back((test::run(*integrator, system, q, v, T, T) - x_ref).norm());
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) orders.push_back(std::log2(errors[i] / errors[i + 1]));
  std::cout << toString(kind) << " on " << system.model().name() << ": errors";
  for (double e : errors) std::cout << ' ' << e;
  std::cout << ", orders";
  for (double p : orders) std::cout << ' ' << p;
  std::cout << '\n';
  return orders;
}

// The error is C hᵖ (1 + c h + …): between h and h/2 the observed order is p + log₂((1 + c h) /
// (1 + c h/2)). A band of ±0.3 admits a next term up to ~20 % of the leading one at the coarse
// step (2^0.3 = 1.23) and rejects the neighbouring orders p ± 1 by a wide margin.
constexpr double kOrderBand = 0.3;

struct Case {
  Model model;
  VectorX q, v;
  double T;
  double h_rk4, h_ros2;  // coarsest steps, inside the asymptotic range (the pendulum's is narrow)
};

std::vector<Case> smoothCases() {
  std::vector<Case> cases;
  {
    Model m = test::doublePendulum();
    VectorX q(2), v(2);
    q << 0.8, -0.5;
    v << 0.3, 1.0;
    cases.push_back({std::move(m), q, v, 2.0, 0.0025, 0.00125});
  }
  {
    Model m = test::tumblingBody();
    auto [q, v] = test::tumblingState(m);
    cases.push_back({std::move(m), q, v, 4.0, 0.02, 0.005});
  }
  {
    Model m = test::springPendulum();
    VectorX q(2), v(2);
    q << 0.05, -0.7;
    v << 0.0, 0.5;
    cases.push_back({std::move(m), q, v, 2.0, 0.02, 0.005});
  }
  return cases;
}

TEST(Accuracy, TheReferenceIsConverged) {
  for (Case& c : smoothCases()) {
    MultibodySystem system(c.model);
    auto dopri12 = test::make(IntegratorKind::DormandPrince5, 0.0, 1e-12, 1e-12);
    const VectorX x12 = test::run(*dopri12, system, c.q, c.v, c.T, c.T);
    const double gap = (x12 - reference(system, c.q, c.v, c.T)).norm();
    std::cout << c.model.name() << ": |x(rtol 1e-12) − x(rtol 1e-13)| = " << gap << '\n';
    EXPECT_LT(gap, 1e-10) << c.model.name();
  }
}

TEST(Accuracy, RungeKutta4IsFourthOrder) {
  for (Case& c : smoothCases()) {
    MultibodySystem system(c.model);
    const VectorX x_ref = reference(system, c.q, c.v, c.T);
    for (double p : observedOrders(IntegratorKind::RungeKutta4, system, c.q, c.v, c.T, c.h_rk4, x_ref))
      EXPECT_NEAR(p, 4.0, kOrderBand) << c.model.name();
  }
}

TEST(Accuracy, Rosenbrock2IsSecondOrderWithAnApproximateJacobian) {
  // J sees only M, the springs and dampers: not gravity, Coriolis or the body's gyroscopic
  // terms, and nothing at all on the pendulum and the free body. A W-method keeps its order.
  for (Case& c : smoothCases()) {
    MultibodySystem system(c.model);
    const VectorX x_ref = reference(system, c.q, c.v, c.T);
    for (double p : observedOrders(IntegratorKind::Rosenbrock2, system, c.q, c.v, c.T, c.h_ros2, x_ref))
      EXPECT_NEAR(p, 2.0, kOrderBand) << c.model.name();
  }
}

// A mass on a spring with light damping: ω = 5 rad/s, ζ = 0.1, against the closed form.
constexpr double kMass = 2.0, kOmega = 5.0, kZeta = 0.1;
constexpr double kStiffness = kMass * kOmega * kOmega, kDamping = 2.0 * kZeta * kOmega * kMass;

struct OscillatorError {
  double error;  // max over the run of |x − x_exact| + |ẋ − ẋ_exact| / ω
  double amplitude;
};

OscillatorError oscillatorError(Integrator& integrator, double T, double period) {
  MultibodySystem system(test::springMass(kMass, kStiffness, kDamping));
  VectorX q(1), v(1);
  q << 0.3;
  v << -0.4;
  const double amplitude = std::hypot(q[0], v[0] / kOmega);
  double worst = 0.0;
  const long n = std::lround(T / period);
  for (long i = 0; i < n; ++i) {
    const double t0 = static_cast<double>(i) * period, t1 = static_cast<double>(i + 1) * period;
    integrator.advance(system, t0, t1, q, v);
    const auto [x, xd] = test::dampedOscillator(kOmega, kZeta, 0.3, -0.4, t1);
    worst = std::max(worst, std::abs(q[0] - x) + std::abs(v[0] - xd) / kOmega);
  }
  return {worst, amplitude};
}

TEST(Accuracy, HarmonicOscillatorAgainstTheClosedForm) {
  // For ẋ = λx a step multiplies by R(hλ), and R(z) − eᶻ is −z⁵/120 for RK4 and (1/3 − γ) z³ for
  // ROS2 (exact Jacobian here: the system is linear). The per-step errors add up in phase, each
  // then damped as the motion is: at t the error is t e^(−ζωt) |λ|ᵖ⁺¹ hᵖ |C| · amplitude, at most
  // 1/(ζω e) times that at t = 1/(ζω), |λ| = ω. √2 for the metric (|Δx| + |Δẋ|/ω), 1.5 for the
  // next term of R.
  const double h = 1e-3, t_worst = 1.0 / (kZeta * kOmega * std::exp(1.0));
  auto rk4 = test::make(IntegratorKind::RungeKutta4, h);
  const OscillatorError e4 = oscillatorError(*rk4, 5.0, 0.01);
  const double bound4 =
      1.5 * std::sqrt(2.0) * t_worst * std::pow(kOmega, 5) * std::pow(h, 4) / 120.0 * e4.amplitude;
  auto ros2 = test::make(IntegratorKind::Rosenbrock2, h);
  const OscillatorError e2 = oscillatorError(*ros2, 5.0, 0.01);
  const double bound2 = 1.5 * std::sqrt(2.0) * t_worst * std::pow(kOmega, 3) * h * h *
                        (Rosenbrock2::kGamma - 1.0 / 3.0) * e2.amplitude;
  std::cout << "oscillator: rk4 " << e4.error << " (bound " << bound4 << "), ros2 " << e2.error << " (bound "
            << bound2 << ")\n";
  EXPECT_LT(e4.error, bound4);
  EXPECT_LT(e2.error, bound2);
  // The prediction is the error, not only a bound on it: both within 3× of it.
  EXPECT_GT(e4.error, bound4 / 3.0);
  EXPECT_GT(e2.error, bound2 / 3.0);
}

TEST(Accuracy, DormandPrinceMeetsItsTolerance) {
  // Local error per step ≤ tol (on the embedded 4th-order solution; the 5th-order one kept is
  // better), and on this damped oscillator errors do not grow: the global error stays within a
  // small multiple of rtol · amplitude. It also falls with the tolerance.
  // Its step follows h ∝ tol^(1/5) (the estimate is the 4th-order solution's O(h⁵) local
  // error): 100× tighter, 100^(1/5) = 2.51× the steps, ±20 % for the controller's transients.
  double previous = 1.0;
  long previous_steps = 0;
  for (double rtol : {1e-5, 1e-7, 1e-9, 1e-11}) {
    auto dopri = test::make(IntegratorKind::DormandPrince5, 1e-3, rtol, rtol);
    const OscillatorError e = oscillatorError(*dopri, 5.0, 0.25);  // periods longer than its steps
    std::cout << "dopri5 rtol " << rtol << ": error " << e.error << " (" << e.error / (rtol * e.amplitude)
              << " rtol·amplitude), steps " << dopri->stats().steps << ", rejected "
              << dopri->stats().rejected_steps << '\n';
    EXPECT_LT(e.error, 10.0 * rtol * e.amplitude) << "rtol " << rtol;
    EXPECT_LT(e.error, previous) << "rtol " << rtol;
    previous = e.error;
    if (previous_steps > 0) {
      const double ratio = static_cast<double>(dopri->stats().steps) / static_cast<double>(previous_steps);
      EXPECT_GT(ratio, 0.8 * std::pow(100.0, 0.2)) << "rtol " << rtol;
      EXPECT_LT(ratio, 1.2 * std::pow(100.0, 0.2)) << "rtol " << rtol;
    }
    previous_steps = dopri->stats().steps;
  }
}

}  // namespace
}  // namespace freefloat
