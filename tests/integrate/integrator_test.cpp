// The integrators' common contract: names, the factory, fixed-step counts, bad options, and
// the error a diverging state raises (when and where).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "freefloat/integrate/dormand_prince.hpp"
#include "freefloat/integrate/rosenbrock.hpp"
#include "freefloat/integrate/runge_kutta4.hpp"
#include "test_systems.hpp"

namespace freefloat {
namespace {

constexpr IntegratorKind kAllKinds[] = {IntegratorKind::RungeKutta4, IntegratorKind::DormandPrince5,
                                        IntegratorKind::Rosenbrock2};

TEST(Integrator, ParsesTheNamesScenarioFilesUse) {
  EXPECT_EQ(parseIntegratorKind("rk4"), IntegratorKind::RungeKutta4);
  EXPECT_EQ(parseIntegratorKind("dopri5"), IntegratorKind::DormandPrince5);
  EXPECT_EQ(parseIntegratorKind("rosenbrock2"), IntegratorKind::Rosenbrock2);
  EXPECT_EQ(parseIntegratorKind("ros2"), IntegratorKind::Rosenbrock2);  // its first name, still read
  EXPECT_EQ(toString(IntegratorKind::Rosenbrock2), "rosenbrock2");
  for (IntegratorKind kind : kAllKinds) EXPECT_EQ(parseIntegratorKind(toString(kind)), kind);
}

TEST(Integrator, AnUnknownNameListsTheValidOnes) {
  try {
    (void)parseIntegratorKind("euler");
    FAIL() << "no exception for 'euler'";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown integrator 'euler': expected one of rk4, dopri5, rosenbrock2 (or ros2)");
  }
  EXPECT_THROW((void)parseIntegratorKind("RK4"), std::invalid_argument);  // names are exact
}

TEST(Integrator, FactoryMakesEachKind) {
  for (IntegratorKind kind : kAllKinds) EXPECT_EQ(test::make(kind, 1e-3)->kind(), kind);
  EXPECT_NE(dynamic_cast<RungeKutta4*>(test::make(IntegratorKind::RungeKutta4, 1e-3).get()), nullptr);
  EXPECT_NE(dynamic_cast<DormandPrince5*>(test::make(IntegratorKind::DormandPrince5, 1e-3).get()), nullptr);
  EXPECT_NE(dynamic_cast<Rosenbrock2*>(test::make(IntegratorKind::Rosenbrock2, 1e-3).get()), nullptr);
}

TEST(Integrator, RejectsOptionsThatCannotWork) {
  EXPECT_THROW(test::make(IntegratorKind::RungeKutta4, 0.0), std::invalid_argument);
  EXPECT_THROW(test::make(IntegratorKind::Rosenbrock2, -1e-3), std::invalid_argument);
  EXPECT_THROW(test::make(IntegratorKind::DormandPrince5, 1e-3, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(makeIntegrator({.kind = IntegratorKind::DormandPrince5, .hmin = 1e-3, .hmax = 1e-4}),
               std::invalid_argument);
}

TEST(Integrator, FixedStepsCoverTheIntervalWithoutRoundingUp) {
  EXPECT_EQ(FixedStepIntegrator::stepCount(0.0, 0.001, 0.001), 1);
  EXPECT_EQ(FixedStepIntegrator::stepCount(0.002, 0.003, 0.001), 1);  // 0.001000…02 / 0.001
  EXPECT_EQ(FixedStepIntegrator::stepCount(0.0, 0.01, 0.001), 10);
  EXPECT_EQ(FixedStepIntegrator::stepCount(0.0, 0.0025, 0.001), 3);  // h = 0.000833… ≤ step
  EXPECT_EQ(FixedStepIntegrator::stepCount(0.0, 1e-4, 0.001), 1);    // a short period: one short step
  // A control loop's periods: t = k · 1 ms accumulates rounding, never an extra step.
  for (int k = 0; k < 2000; ++k)
    EXPECT_EQ(FixedStepIntegrator::stepCount(k * 0.001, (k + 1) * 0.001, 0.001), 1) << "period " << k;
}

TEST(Integrator, StatsCountStepsAndEvaluations) {
  test::MultibodySystem system(test::springMass(1.0, 100.0, 0.0));
  VectorX q(1), v(1);
  q << 0.1;
  v << 0.0;
  auto rk4 = test::make(IntegratorKind::RungeKutta4, 1e-3);
  rk4->advance(system, 0.0, 0.01, q, v);
  EXPECT_EQ(rk4->stats().steps, 10);
  EXPECT_EQ(rk4->stats().function_evaluations, 40);  // four stages
  auto ros2 = test::make(IntegratorKind::Rosenbrock2, 1e-3);
  ros2->advance(system, 0.0, 0.01, q, v);
  EXPECT_EQ(ros2->stats().function_evaluations, 20);  // two stages
  EXPECT_EQ(ros2->stats().jacobian_evaluations, 10);  // one W per step
  ros2->resetStats();
  EXPECT_EQ(ros2->stats().steps, 0);
  ros2->advance(system, 0.01, 0.01, q, v);  // an empty interval does nothing
  EXPECT_EQ(ros2->stats().function_evaluations, 0);
}

TEST(Integrator, RejectsStatesOfTheWrongSize) {
  test::MultibodySystem system(test::doublePendulum());
  VectorX q(3), v(2);
  q.setZero();
  v.setZero();
  EXPECT_THROW(test::make(IntegratorKind::RungeKutta4, 1e-3)->advance(system, 0, 1e-3, q, v),
               std::invalid_argument);
}

/// x'' = −x until t = 0.503 s, then the acceleration is NaN: a model that left its domain.
class NanAfterWall : public SecondOrderSystem {
 public:
  [[nodiscard]] const Model& model() const override { return model_; }
  void acceleration(double t, ConstVectorRef q, ConstVectorRef, Eigen::Ref<VectorX> qdd) override {
    qdd[0] = t > 0.503 ? std::numeric_limits<double>::quiet_NaN() : -q[0];
  }
  void stiffApproximation(ConstVectorRef, ConstVectorRef, Eigen::Ref<MatrixX> M, Eigen::Ref<VectorX> k,
                          Eigen::Ref<VectorX> d) override {
    M(0, 0) = 1.0;
    k[0] = 1.0;
    d[0] = 0.0;
  }

 private:
  Model model_ = test::springMass(1.0, 1.0, 0.0);
};

TEST(Integrator, ANonFiniteStateSaysWhenAndWhere) {
  for (IntegratorKind kind : {IntegratorKind::RungeKutta4, IntegratorKind::Rosenbrock2}) {
    NanAfterWall system;
    VectorX q(1), v(1);
    q << 1.0;
    v << 0.0;
    auto integrator = test::make(kind, 0.01);
    try {
      integrator->advance(system, 0.0, 1.0, q, v);
      FAIL() << toString(kind) << ": no IntegrationError";
    } catch (const IntegrationError& e) {
      // The step [0.50, 0.51] has a stage past the wall (RK4's at 0.505, ROS2's at 0.51); the
      // NaN reaches q through the later stages (RK4) or the W solve (ROS2).
      EXPECT_NEAR(e.time(), 0.51, 1e-12) << e.what();
      EXPECT_EQ(e.coordinate(), 0) << e.what();
      EXPECT_NE(std::string(e.what()).find("t = 0.51 s: q[0] (joint 'slider') = nan"), std::string::npos)
          << e.what();
    }
  }
}

TEST(Integrator, DormandPrinceStepUnderflowIsAnIntegrationError) {
  NanAfterWall system;
  VectorX q(1), v(1);
  q << 1.0;
  v << 0.0;
  auto dopri = test::make(IntegratorKind::DormandPrince5, 0.01);
  try {
    dopri->advance(system, 0.0, 1.0, q, v);
    FAIL() << "no IntegrationError";
  } catch (const IntegrationError& e) {
    // It creeps up to the wall with ever smaller steps, then gives up below hmin.
    EXPECT_NEAR(e.time(), 0.503, 1e-9) << e.what();
    EXPECT_GE(e.coordinate(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find("below hmin"), std::string::npos) << e.what();
    EXPECT_GT(dopri->stats().rejected_steps, 0);
  }
}

}  // namespace
}  // namespace freefloat
