// DOPRI5's step-size control: it rejects a step that is too long and counts it, grows its step
// on a smooth problem, and keeps the step between calls so that a control period costs one step.
#include <gtest/gtest.h>

#include <cmath>

#include "freefloat/integrate/dormand_prince.hpp"
#include "test_systems.hpp"

namespace freefloat {
namespace {

constexpr double kSpringMassOmega = 5.0;  // rad/s: a 2 kg mass on a 50 N/m spring

test::MultibodySystem oscillator() { return test::MultibodySystem(test::springMass(2.0, 50.0, 0.0)); }

TEST(DormandPrince, RejectsAndCountsATooLongFirstStep) {
  test::MultibodySystem system = oscillator();
  VectorX q(1), v(1);
  q << 0.3;
  v << 0.0;
  DormandPrince5 dopri({.kind = IntegratorKind::DormandPrince5, .step = 1.0, .rtol = 1e-8, .atol = 1e-8});
  dopri.advance(system, 0.0, 2.0, q, v);
  // ωh = 5 is far outside what rtol 1e-8 allows: the first tries fail, each shrinking h ≥ 5×.
  EXPECT_GE(dopri.stats().rejected_steps, 1);
  // Cost: 6 evaluations per try (stages 2-7), k1 once per call, FSAL inside the call.
  const IntegratorStats& s = dopri.stats();
  EXPECT_EQ(s.function_evaluations, 6 * (s.steps + s.rejected_steps) + 1);
  const auto [x, xd] = test::dampedOscillator(kSpringMassOmega, 0.0, 0.3, 0.0, 2.0);
  EXPECT_LT(std::abs(q[0] - x), 10 * 1e-8 * 0.3);  // rejections do not spoil the accuracy
}

TEST(DormandPrince, StepGrowsOnASmoothProblem) {
  test::MultibodySystem system = oscillator();
  VectorX q(1), v(1);
  q << 0.3;
  v << 0.0;
  const double h0 = 1e-7;
  DormandPrince5 dopri({.kind = IntegratorKind::DormandPrince5, .step = h0, .rtol = 1e-6, .atol = 1e-6});
  dopri.advance(system, 0.0, 1.0, q, v);
  // The tolerance allows h ≈ (rtol)^(1/5) / ω ≈ 0.016 s: from 1e-7 s that is a factor 10⁵, reached
  // in a handful of steps at ≤ 10× each, not in the 10⁷ steps the first one would take.
  EXPECT_GT(dopri.stepSize(), 1e4 * h0);
  EXPECT_LT(dopri.stats().steps, 200);
  EXPECT_EQ(dopri.stats().rejected_steps, 0);
}

TEST(DormandPrince, AutomaticFirstStepSuitsTheProblem) {
  test::MultibodySystem system = oscillator();
  VectorX q(1), v(1);
  q << 0.3;
  v << 0.0;
  DormandPrince5 dopri({.kind = IntegratorKind::DormandPrince5, .step = 0.0, .rtol = 1e-6, .atol = 1e-6});
  dopri.advance(system, 0.0, 1.0, q, v);
  EXPECT_LE(dopri.stats().rejected_steps, 1);
  EXPECT_LT(dopri.stats().steps, 200);
  const IntegratorStats& s = dopri.stats();
  EXPECT_EQ(s.function_evaluations, 6 * (s.steps + s.rejected_steps) + 2);  // + Hairer's initial-step probe
}

TEST(DormandPrince, KeepsItsStepBetweenControlPeriods) {
  test::MultibodySystem system = oscillator();
  VectorX q(1), v(1);
  q << 0.3;
  v << 0.0;
  DormandPrince5 dopri({.kind = IntegratorKind::DormandPrince5, .step = 1e-3, .rtol = 1e-6, .atol = 1e-6});
  const double period = 1e-3;
  for (int i = 0; i < 100; ++i) dopri.advance(system, i * period, (i + 1) * period, q, v);  // warm up
  EXPECT_GT(dopri.stepSize(), period);
  dopri.resetStats();
  for (int i = 100; i < 1100; ++i) dopri.advance(system, i * period, (i + 1) * period, q, v);
  // Its step exceeds the period, so each period is one step of 7 evaluations (k1 anew: the
  // system's held inputs may change between periods), never a ramp up from a small step.
  EXPECT_EQ(dopri.stats().steps, 1000);
  EXPECT_EQ(dopri.stats().rejected_steps, 0);
  EXPECT_EQ(dopri.stats().function_evaluations, 7000);
  const auto [x, xd] = test::dampedOscillator(kSpringMassOmega, 0.0, 0.3, 0.0, 1.1);
  EXPECT_NEAR(q[0], x, 10 * 1e-6 * 0.3);
  EXPECT_GT(dopri.stepSize(), period);
  dopri.reset();
  EXPECT_EQ(dopri.stepSize(), 0.0);
}

TEST(DormandPrince, RespectsHmax) {
  test::MultibodySystem system = oscillator();
  VectorX q(1), v(1);
  q << 0.3;
  v << 0.0;
  DormandPrince5 dopri(
      {.kind = IntegratorKind::DormandPrince5, .step = 1e-3, .rtol = 1e-3, .atol = 1e-3, .hmax = 2e-3});
  dopri.advance(system, 0.0, 1.0, q, v);
  EXPECT_GE(dopri.stats().steps, 500);  // 1 s in steps of at most 2 ms
  EXPECT_LE(dopri.stepSize(), 2e-3);
}

}  // namespace
}  // namespace freefloat
