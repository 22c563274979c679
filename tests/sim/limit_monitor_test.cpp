// Limit events in the run loop, on cases whose crossing time is exact: a joint coasting into
// its stop (constant speed: the integrators are exact), a sensor spring deflected past its
// overload at the start, a drive held at its rail. Each is reported at the tick it happens,
// names its signal and limit, and stops the run or lets it finish as simulation.on_limit says.
#include <gmock/gmock.h>

#include <cmath>

#include "freefloat/multibody/model_builder.hpp"
#include "freefloat/sim/simulation.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;

Inertia rod(double mass) {
  return Inertia::fromCenterOfMass(mass, Vector3(0.1, 0, 0), 0.01 * Matrix3::Identity());
}

// One revolute joint j1 on a fixed base, limits ±1 rad, no gravity, nothing acting on it.
PlantDescription armOnAStop() {
  ModelBuilder b("arm");
  b.setGravity(Vector3::Zero());
  JointSpec j{.name = "j1", .type = JointType::Revolute};
  j.limits.lower = -1.0;
  j.limits.upper = 1.0;
  b.addBody("link", 0, j, rod(1.0));
  return {.model = b.build()};
}

constexpr double kTick = 1e-4;  // s: control period and RK4 step

RunSpec coasting(double duration, SimulationSpec::OnLimit on_limit) {
  RunSpec spec;
  spec.q0 = VectorX::Constant(1, 0.90005);  // 1 rad/s: past 1 rad from t = 0.09995 s, first at t = 0.1
  spec.v0 = VectorX::Constant(1, 1.0);
  spec.simulation.duration = duration;
  spec.simulation.control_period = kTick;
  spec.simulation.integrator = {.kind = IntegratorKind::RungeKutta4, .step = kTick};
  spec.simulation.on_limit = on_limit;
  return spec;
}

TEST(LimitMonitor, AJointOnItsStopStopsTheRunAtTheTickItCrosses) {
  Simulation sim(armOnAStop(), coasting(1.0, SimulationSpec::OnLimit::Stop));
  try {
    sim.run();
    FAIL() << "no limit event";
  } catch (const LimitError& e) {
    EXPECT_EQ(e.event().kind, LimitEvent::Kind::JointLimit);
    EXPECT_EQ(e.event().signal, "/q/j1");
    EXPECT_NEAR(e.event().time, 0.1, 1e-12);
    EXPECT_NEAR(e.event().value, 1.00005, 1e-12);  // RK4 is exact at constant speed
    EXPECT_EQ(e.event().limit, 1.0);
    EXPECT_THAT(e.what(),
                HasSubstr("at t = 0.1 s: /q/j1 = 1.00005 rad is past its upper limit (an end stop) 1 rad"));
    EXPECT_THAT(e.what(), HasSubstr("simulation.on_limit: stop"));
  }
}

TEST(LimitMonitor, UnderWarnTheRunFinishesAndTheEventSaysHowLongItWasPast) {
  Simulation sim(armOnAStop(), coasting(0.5, SimulationSpec::OnLimit::Warn));
  const RunSummary summary = sim.run();
  ASSERT_EQ(summary.limit_events.size(), 1U);
  const LimitEvent& e = summary.limit_events[0];
  EXPECT_NEAR(e.time, 0.1, 1e-12);
  // The stop (τ, ζ = 1) holds the link for 2τ and lets it go at v0 e⁻² from 2 v0 τ e⁻² deep:
  // 2τ more to come out, 4τ past the limit, counted in ticks (± 1 at each end) and with the
  // integrator's relative 2ωh on the entry (limit_stops_test.cpp); v0 τ/e deep at worst.
  const double tau = LimitStopOptions{}.time_constant, rel = 2.0 * kTick / tau;
  EXPECT_NEAR(e.seconds, 4.0 * tau, 2.0 * kTick + rel * 4.0 * tau);
  EXPECT_NEAR(e.worst - 1.0, tau / std::exp(1.0), rel * tau / std::exp(1.0));
  EXPECT_LT(sim.q()[0], 1.0);  // it came off the stop
  EXPECT_THAT(e.summary(), HasSubstr("s past it in all"));
}

TEST(LimitMonitor, TheSensorPastItsOverloadIsAnEventOnItsAxis) {
  // A 3-axis sensor (dx, dy, dψ springs) carrying a body, deflected at the start past its
  // 50 N overload along x (+60 N) and along y (−70 N).
  ModelBuilder b("sensor");
  b.setGravity(Vector3::Zero());
  int parent = 0;
  for (const auto& [name, type, axis] : {std::tuple{"ft_x", JointType::Prismatic, Vector3::UnitX()},
                                         std::tuple{"ft_y", JointType::Prismatic, Vector3::UnitY()},
                                         std::tuple{"ft_rz", JointType::Revolute, Vector3::UnitZ()}}) {
    JointSpec j{.name = name, .type = type, .axis = axis};
    j.compliance = JointCompliance{.stiffness = 1e4, .damping = 0.0};
    j.limits.effort = type == JointType::Prismatic ? 50.0 : 5.0;
    parent = b.addBody(std::string(name) + "_link", parent, j, rod(name == std::string("ft_rz") ? 1.0 : 0.0));
  }
  PlantDescription d{.model = b.build(), .sensor_joints = {"ft_x", "ft_y", "ft_rz"}};
  RunSpec spec;
  spec.q0 = Vector3(60.0 / 1e4, -70.0 / 1e4, 0.0);
  spec.simulation.duration = 0.01;
  spec.simulation.integrator = {.kind = IntegratorKind::RungeKutta4, .step = 1e-4};
  spec.simulation.on_limit = SimulationSpec::OnLimit::Warn;
  Simulation sim(d, spec);
  const RunSummary summary = sim.run();
  ASSERT_GE(summary.limit_events.size(), 2U);
  const LimitEvent& x = summary.limit_events[0];
  const LimitEvent& y = summary.limit_events[1];
  EXPECT_EQ(x.kind, LimitEvent::Kind::SensorOverload);
  EXPECT_EQ(x.signal, "/ft/wrench/fx");
  EXPECT_EQ(x.time, 0.0);
  EXPECT_NEAR(x.value, 60.0, 1e-9);
  EXPECT_EQ(x.limit, 50.0);
  EXPECT_EQ(y.signal, "/ft/wrench/fy");
  EXPECT_NEAR(y.value, -70.0, 1e-9);
  EXPECT_EQ(y.limit, -50.0);
  EXPECT_THAT(x.message(),
              HasSubstr("/ft/wrench/fx = 60 N is past its overload (sensor joint ft_x's effort) 50 N"));
}

TEST(LimitMonitor, ADriveHeldAtItsRailForTheSaturationTimeIsAnEvent) {
  RunSpec spec;
  spec.inputs = {{.name = "V:j1", .min = -5.0, .max = 5.0, .excitation = {.value = 10.0}}};
  spec.simulation.duration = 0.2;
  spec.simulation.saturation_time = 0.05;
  spec.simulation.on_limit = SimulationSpec::OnLimit::Warn;
  PlantDescription d = armOnAStop();
  d.drives = {{"j1", {.motor = {.torque_constant = 0.05, .resistance = 1.0}}}};
  d.limit_stops.enabled = false;  // the link may spin: only the drive is watched here
  Simulation held(d, spec);
  const RunSummary summary = held.run();
  ASSERT_EQ(summary.limit_events.size(), 1U);
  const LimitEvent& e = summary.limit_events[0];
  EXPECT_EQ(e.kind, LimitEvent::Kind::DriveSaturation);
  EXPECT_EQ(e.signal, "/u/voltage/j1");
  EXPECT_NEAR(e.time, 0.05, 1e-12);
  EXPECT_EQ(e.value, 10.0);
  EXPECT_NEAR(e.seconds, 0.2, 1e-9);  // held from t = 0 to the last tick
  EXPECT_THAT(e.message(), HasSubstr("/u/voltage/j1 was held at its maximum 5 V for 0.05 s (since t = 0 s"));
  // 10 V peaks at 10 Hz: past 5 V for a third of each 50 ms half-period, 17 ms at a time.
  spec.inputs[0].excitation = {.kind = Excitation::Kind::Sine, .amplitude = 10.0, .frequency = 10.0};
  Simulation swinging(d, spec);
  EXPECT_TRUE(swinging.run().limit_events.empty());
  // A one-sided input at its zero is off, not saturated (a thruster's min is 0 N).
  spec.inputs[0] = {.name = "V:j1", .min = 0.0, .max = 5.0, .excitation = {.value = 0.0}};
  Simulation idle(d, spec);
  EXPECT_TRUE(idle.run().limit_events.empty());
  spec.inputs[0].excitation.value = -1.0;  // but commanded past it, it is
  Simulation pushed(d, spec);
  EXPECT_EQ(pushed.run().limit_events.size(), 1U);
}

}  // namespace
}  // namespace freefloat
