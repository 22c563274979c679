// End stops against their closed forms: a stop is a critically damped oscillator of natural
// frequency 1/τ on the joint's effective inertia (the reduced mass when the rest of the tree
// is free), it pushes and never pulls, and joints whose <limit> is not a stop get none.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "freefloat/integrate/integrator.hpp"
#include "freefloat/multibody/model_builder.hpp"
#include "freefloat/plant/plant.hpp"

namespace freefloat {
namespace {

Inertia block(double mass) {
  return Inertia::fromCenterOfMass(mass, Vector3::Zero(), 0.01 * Matrix3::Identity());
}

JointSpec slide(const std::string& name, double lower, double upper) {
  JointSpec j{.name = name, .type = JointType::Prismatic, .axis = Vector3::UnitX()};
  j.limits.lower = lower;
  j.limits.upper = upper;
  return j;
}

// A carriage of mass M on a free rail carrying a slider of mass m with its stops; no gravity.
PlantDescription carriageAndSlider(double M, double m, double lower, double upper) {
  ModelBuilder b("stops");
  b.setGravity(Vector3::Zero());
  const int carriage = b.addBody(
      "carriage", 0,
      slide("rail", -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()),
      block(M));
  b.addBody("slider", carriage, slide("slide", lower, upper), block(m));
  return {.model = b.build()};
}

TEST(LimitStops, StiffnessAndDampingComeFromTheReducedMass) {
  // M = [[M+m, m], [m, m]]: (M⁻¹)₂₂ = (M+m)/(M m), so m_eff = M m/(M+m), the reduced mass.
  const double M = 3.0, m = 1.0, tau = LimitStopOptions{}.time_constant;
  const Plant plant(carriageAndSlider(M, m, -0.1, 0.1));
  ASSERT_EQ(plant.limitStops().size(), 1U);  // the rail has no finite limits
  const LimitStop& s = plant.limitStops()[0];
  const double m_eff = M * m / (M + m);
  EXPECT_EQ(s.joint, "slide");
  EXPECT_NEAR(s.stiffness, m_eff / (tau * tau), 1e-12 * s.stiffness);
  EXPECT_NEAR(s.damping, 2.0 * m_eff / tau, 1e-12 * s.damping);
}

TEST(LimitStops, AHitIsTheCriticallyDampedClosedForm) {
  // The slider alone (an infinitely heavy carriage would be the same), at v0 toward its stop.
  // Critically damped from (x, ẋ) = (0, v0): x = v0 t e^{−ωt}, deepest v0/(ω e) at t = 1/ω; at
  // t = 2/ω its force −m(ω² x + 2ω ẋ) would turn to a pull, so the stop lets go there, at
  // ẋ = −v0 e^{−2}. The damping's force jumps to −2mωv0 at contact: the step that spans it
  // errs by up to that jump times the step, a relative 2ωh on the speed and so on both results.
  ModelBuilder b("slider");
  b.setGravity(Vector3::Zero());
  b.addBody("slider", 0, slide("slide", -0.1, 0.1), block(2.0));
  Plant plant({.model = b.build()});
  const double omega = 1.0 / LimitStopOptions{}.time_constant, v0 = 0.5, h = 1e-5;
  auto integrator = makeIntegrator({.kind = IntegratorKind::RungeKutta4, .step = h});
  VectorX q = VectorX::Constant(1, 0.1), v = VectorX::Constant(1, v0);
  double deepest = 0.0;
  for (int n = 0; n < static_cast<int>(std::lround(3.0 / omega / h)); ++n) {
    integrator->advance(plant, n * h, (n + 1) * h, q, v);
    deepest = std::max(deepest, q[0] - 0.1);
  }
  const double tol = 2.0 * omega * h;
  EXPECT_NEAR(deepest, v0 / (omega * std::numbers::e), tol * v0 / omega);
  EXPECT_NEAR(v[0], -v0 * std::exp(-2.0), tol * v0);
}

TEST(LimitStops, AStopPushesAndNeverPulls) {
  Plant plant(carriageAndSlider(3.0, 1.0, -0.1, 0.1));
  const LimitStop& s = plant.limitStops()[0];
  VectorX tau = VectorX::Zero(2), q(2), v(2);
  q << 0.0, 0.11;   // 1 cm past the upper stop ...
  v << 0.0, -10.0;  // ... leaving it fast: the spring and the damper disagree, and no pull
  addLimitStopForces(plant.limitStops(), q, v, tau);
  EXPECT_EQ(tau[1], 0.0);
  v[1] = 0.0;
  addLimitStopForces(plant.limitStops(), q, v, tau);
  EXPECT_NEAR(tau[1], -s.stiffness * 0.01, 1e-12 * s.stiffness);
  tau.setZero();
  q[1] = -0.12;
  v[1] = -1.0;  // past the lower one and going on
  addLimitStopForces(plant.limitStops(), q, v, tau);
  EXPECT_NEAR(tau[1], s.stiffness * 0.02 + s.damping * 1.0, 1e-12 * s.stiffness);
  // Within the limits: nothing, and nothing for a linearly implicit method either.
  tau.setZero();
  q[1] = 0.05;
  addLimitStopForces(plant.limitStops(), q, v, tau);
  EXPECT_EQ(tau[1], 0.0);
  VectorX k = VectorX::Zero(2), d = VectorX::Zero(2);
  MatrixX M(2, 2);
  plant.stiffApproximation(q, v, M, k, d);
  EXPECT_EQ(k[1], 0.0);
  q[1] = 0.2;
  plant.stiffApproximation(q, v, M, k, d);
  EXPECT_EQ(k[1], s.stiffness);
  EXPECT_EQ(d[1], s.damping);
}

TEST(LimitStops, OnlyFiniteDistinctBoundsOfRigidJointsAreStops) {
  // URDF's <limit> without lower/upper reads 0/0: no limit. A compliant joint's bounds are the
  // sensor's overload, not a stop. And stops can be switched off.
  EXPECT_TRUE(Plant(carriageAndSlider(3.0, 1.0, 0.0, 0.0)).limitStops().empty());
  ModelBuilder b("sensor");
  JointSpec spring = slide("ft_x", -0.001, 0.001);
  spring.compliance = JointCompliance{.stiffness = 8.2e6, .damping = 10.0};
  b.addBody("tip", 0, spring, block(1.0));
  EXPECT_TRUE(Plant({.model = b.build()}).limitStops().empty());
  PlantDescription off = carriageAndSlider(3.0, 1.0, -0.1, 0.1);
  off.limit_stops.enabled = false;
  EXPECT_TRUE(Plant(off).limitStops().empty());
  PlantDescription bad = carriageAndSlider(3.0, 1.0, -0.1, 0.1);
  bad.limit_stops.time_constant = 0.0;
  EXPECT_THROW(Plant{bad}, PlantError);
}

}  // namespace
}  // namespace freefloat
