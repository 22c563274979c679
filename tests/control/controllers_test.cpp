// The emulation controllers on the planar testbed, each on its own: the CoM estimate from the
// sensor's torques against the static model (III.44-47), the HIL tracker on a known
// trajectory (III.31-33), and force feedback under a constant push (III.34-35).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../plant/plant_support.hpp"
#include "freefloat/control/com_estimate.hpp"
#include "freefloat/control/computed_torque.hpp"
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/sim/simulation.hpp"

namespace freefloat {
namespace {

using test::planarSpaceRobotDescription;
using test::planarTestbedDescription;

InstrumentsDescription exactEncoders(const PlantDescription& d) {
  InstrumentsDescription in;
  for (const DriveSpec& drive : d.drives) in.encoders.push_back({drive.joint, Encoder(1.0), true});
  return in;
}

RunSpec runSpec(const Plant& plant, double duration) {
  RunSpec spec;
  for (const std::string& name : plant.inputNames())
    spec.inputs.push_back({.name = name, .min = -48, .max = 48});
  spec.simulation.duration = duration;
  spec.simulation.integrator = {.kind = IntegratorKind::DormandPrince5, .rtol = 1e-8, .atol = 1e-11};
  return spec;
}

int q(const Model& m, const char* joint) { return m.joint(*m.jointId(joint)).idx_q; }

// At rest the 3-axis sensor's out-of-plane axes carry the SR's weight and its moments: the
// torque estimate is then exact, and Fz gives the mass.
TEST(ComEstimate, StaticReadingGivesTheSrMassAndCentreOfMass) {
  Plant plant(planarTestbedDescription());
  const Model& m = plant.model();
  VectorX q0 = m.neutralConfiguration(), v0 = VectorX::Zero(m.nv()), qdd(m.nv());
  q0[q(m, "rp_psi")] = 0.7;
  q0[q(m, "sr_joint1")] = 0.4;
  q0[q(m, "sr_joint2")] = -1.1;
  q0[q(m, "sr_joint3")] = 0.6;
  plant.setInput(VectorX::Zero(plant.nu()));
  plant.acceleration(0, q0, v0, qdd);
  const Wrench6 w = plant.sensorWrench(q0, v0, qdd);
  const double kG = m.gravity().norm();
  const int base = *m.bodyId("sr_base");
  double mass = 0;
  for (int i = base; i < m.nbodies(); ++i) mass += m.inertia(i).mass;  // the SR's subtree
  EXPECT_NEAR(-w[2] / kG, mass, 1e-9 * mass);
  Data data(m);
  const Vector3 c_world = centerOfMass(m, data, q0, base);
  const Transform X_e = plant.sensorFrame(q0);
  const Vector3 c_e = X_e.rotation.transpose() * (c_world - X_e.translation);
  const Vector2 estimate = comFromTorques(w, mass, kG);
  EXPECT_NEAR(estimate.x(), c_e.x(), 1e-9);
  EXPECT_NEAR(estimate.y(), c_e.y(), 1e-9);
  // III.47 from the static model and the joint angles gives the same point.
  StaticComModel model(loadPlantFile(test::modelPath("planar_space_robot.yaml")).model,
                       {"sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"});
  const std::array<double, 4> angles{0.4, -1.1, 0.6, 0.0};
  EXPECT_NEAR(model.at(angles).x(), c_e.x(), 1e-9);
  EXPECT_NEAR(model.at(angles).y(), c_e.y(), 1e-9);
}

// A slow arm excitation on the testbed (0.1-0.15 Hz): the torque estimate leaves the static
// model's by the moments that in-plane inertial forces make through the bodies' heights
// (III.46's caveat): about z |F|/(m g) with z ≈ 5 cm and the arm's reaction |F| ≲ 0.1 N on
// the braked platform, i.e. ≲ 0.15 mm. The bound, 0.5 mm, is ten times tighter than the 5 mm
// the thesis saw on hardware.
TEST(ComEstimate, TorqueEstimateMatchesStaticModelOnASlowExcitation) {
  PlantDescription d = planarTestbedDescription();
  Plant plant(d);
  RunSpec spec = runSpec(plant, 4.0);
  for (InputSpec& in : spec.inputs) {
    if (in.name == "V:sr_joint1")
      in.excitation = {.kind = Excitation::Kind::Sine, .amplitude = 3, .frequency = 0.1};
    if (in.name == "V:sr_joint2")
      in.excitation = {.kind = Excitation::Kind::Sine, .amplitude = 2, .frequency = 0.15};
  }
  Simulation sim(d, spec, exactEncoders(d));
  Plant probe(d);
  const Model& m = probe.model();
  StaticComModel model(planarSpaceRobotDescription().model,
                       {"sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"});
  const double mass = model.mass(), kG = m.gravity().norm();
  VectorX qdd(m.nv());
  double worst = 0, worst_corrected = 0, moved = 0;
  sim.run([&](double t) {
    probe.setInput(sim.plant().input());
    probe.acceleration(t, sim.q(), sim.v(), qdd);
    const Wrench6 w = probe.sensorWrench(sim.q(), sim.v(), qdd);
    const std::array<double, 4> angles{sim.q()[q(m, "sr_joint1")], sim.q()[q(m, "sr_joint2")],
                                       sim.q()[q(m, "sr_joint3")], sim.q()[q(m, "sr_joint4")]};
    const Vector3 c = model.at(angles);
    moved = std::max(moved, std::abs(angles[0]));
    worst = std::max(worst, (comFromTorques(w, mass, kG) - c.head<2>()).norm());
    worst_corrected = std::max(worst_corrected, (comFromTorques(w, mass, kG, c.z()) - c.head<2>()).norm());
  });
  EXPECT_GT(moved, 0.5);  // the arm did move: the estimate followed a changing CoM
  EXPECT_LT(worst, 5e-4);
  EXPECT_LE(worst_corrected, worst);  // the height term removes part of the difference
  RecordProperty("worst_m", std::to_string(worst));
  RecordProperty("worst_corrected_m", std::to_string(worst_corrected));
}

// A smooth known trajectory of every actuated coordinate, tracked with the plant's own model:
// what is left is the velocity estimate's half-sample lag, e ≈ kd (T/2) q̈ / kp.
TEST(ComputedTorqueTracker, FollowsAKnownTrajectory) {
  PlantDescription d = planarTestbedDescription();
  Plant plant(d);
  RunSpec spec = runSpec(plant, 3.0);
  for (InputSpec& in : spec.inputs) {
    if (in.name.rfind("V:sr_", 0) == 0) in.min = -12, in.max = 12;
    if (in.name == "V:sr_wheel") in.min = -24, in.max = 24;
  }
  Simulation sim(d, spec, exactEncoders(d));
  auto ref = std::make_shared<ReferenceTrajectory>();
  ref->period = 1e-3;
  ref->coordinates = {"rp_x",      "rp_y",      "rp_psi",    "sr_wheel",
                      "sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"};
  const int n = 3001, nc = 8;
  ref->q.resize(n, nc);
  ref->v.resize(n, nc);
  ref->a.resize(n, nc);
  const std::array<double, 8> amplitude{0.01, 0.008, 0.1, 1.0, 0.3, 0.3, 0.2, 0.2};
  double a_max = 0;
  for (int k = 0; k < n; ++k) {
    const double t = k * 1e-3;
    for (int c = 0; c < nc; ++c) {
      const double w = 1.0 + 0.25 * c, A = amplitude[static_cast<std::size_t>(c)];
      // q = A (1 − cos ωt): starts at rest at zero, as the plant does.
      ref->q(k, c) = A * (1 - std::cos(w * t));
      ref->v(k, c) = A * w * std::sin(w * t);
      ref->a(k, c) = A * w * w * std::cos(w * t);
      a_max = std::max(a_max, std::abs(ref->a(k, c)) / A);
    }
  }
  const ComputedTorqueConfig config{.kp = 3947.8, .kd = 125.66};
  sim.addController(std::make_unique<ComputedTorqueTracker>(sim.controlContext(), d, ref, config));
  const Model& m = sim.plant().model();
  double worst = 0, start = 0;
  sim.run([&](double t) {
    const int k = ref->sampleAt(t);
    for (int c = 0; c < nc; ++c) {
      const double e =
          std::abs(sim.q()[q(m, ref->coordinates[static_cast<std::size_t>(c)].c_str())] - ref->q(k, c));
      (t < 0.5 ? start : worst) =
          std::max(t < 0.5 ? start : worst, e / amplitude[static_cast<std::size_t>(c)]);
    }
  });
  // Relative to each amplitude. The smooth part of the error is the velocity estimate's lag,
  // kd (T/2) max|q̈|/(A kp) ≈ 1.2e-4 here; the measured 3.9e-3 comes at the SR joints' velocity
  // reversals: their Coulomb friction (≈ 0.28 N m through 193:1, tanh width 0.01 rad/s) turns
  // over in ~10 ms, and the compensation, from the half-sample-late velocity, misses part of
  // it. Hence 0.5 % after the start, 1 % in the first 0.5 s (the step in the reference's
  // acceleration at t = 0 also rings the SR on the sensor, which the rigid model cannot see).
  const double lag = config.kd * 0.5e-3 * a_max / config.kp;
  EXPECT_GT(worst, lag);  // the lag is part of the error, the friction reversals the rest
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(start, 1e-2);
  RecordProperty("relative_error", std::to_string(worst));
  RecordProperty("relative_error_first_0.5s", std::to_string(start));
}

// The campaign's FF (experiments/planar_campaign.yaml), with a double integral of `kii` on
// the force, under a constant push of `thrust` N along +x (T7 and T8, III.10): the mean
// interface force F_x after 3 s of a 4 s run.
constexpr double kForceKi = 1500;  // the campaign's kᵢ on force, V/(N s)

double lateInterfaceForce(const PlantDescription& d, double thrust, double kii) {
  RunSpec spec = runSpec(Plant(d), 4.0);
  for (InputSpec& in : spec.inputs) {
    if (in.name == "T7" || in.name == "T8") {
      in.min = 0, in.max = 1;
      in.excitation.value = thrust / 2;
    }
  }
  Simulation sim(d, spec, exactEncoders(d));
  ForceFeedbackConfig ff;
  ff.force = {.kp = 0.1, .ki = kForceKi};
  ff.force_filter = 0.02;
  ff.force_kii = kii;
  ff.torque = {.kp = 4, .ki = 1200};
  sim.addController(std::make_unique<ForceFeedbackController>(sim.controlContext(), ff));
  const Property fx = sim.properties().find("/ft/wrench/fx").value();
  double late = 0;
  int samples = 0;
  sim.run([&](double t) {
    if (t > 3.0) late += sim.properties().value(fx), ++samples;
  });
  return late / samples;
}

// A constant push on the SR: FF moves the platform with the SR, but a PID on force against a
// velocity-like drive is type 1 in the platform's velocity: the interface keeps F = a/(g kᵢ),
// the SR seeing an added mass 1/(g kᵢ) (g: the axis's speed per volt).
TEST(ForceFeedback, ConstantPushLeavesTheAddedMassThePidPredicts) {
  const PlantDescription d = planarTestbedDescription();
  const double thrust = 0.05;
  const double late = lateInterfaceForce(d, thrust, 0.0);
  // g from the drive: dF/dV = η N C/R against dF/dq̇ = η N² C²/R + the joint's viscous friction.
  const DcDrive& x = d.drives[0].drive;
  const double eta = x.transmission.efficiency, N = x.transmission.ratio, C = x.motor.torque_constant,
               R = x.motor.resistance;
  const Model& m = d.model;
  const double g =
      (eta * N * C / R) / (eta * N * N * C * C / R + m.joint(*m.jointId("rp_x")).viscous_friction);
  const double added = 1.0 / (g * kForceKi);
  // The spring's far side: the SR and the sensor's own links (the subtree of ft_x's child).
  double carried = 0;
  for (int i = *m.bodyId("ft_link_x"); i < m.nbodies(); ++i) carried += m.inertia(i).mass;
  const double predicted = thrust * added / (carried + added);  // F = m_a a, a = thrust/(m + m_a)
  // 1 %: the sensor's own links ride with the platform, and the y and ψ loops hold the rest.
  EXPECT_NEAR(late, predicted, 0.01 * predicted);
  RecordProperty("interface_force", std::to_string(late));
}

// The same push with a double integral on the force (type 2 in the platform's velocity):
// the interface force goes to zero, the added mass with it.
TEST(ForceFeedback, TypeTwoLoopDrivesAConstantPushsInterfaceForceToZero) {
  const PlantDescription d = planarTestbedDescription();
  const double type1 = lateInterfaceForce(d, 0.05, 0.0), type2 = lateInterfaceForce(d, 0.05, 1e5);
  EXPECT_GT(type1, 1e-3);                    // the PID's 3.1 mN (the test above)
  EXPECT_LT(std::abs(type2), 1e-2 * type1);  // gone to zero, within 1 % of it
  RecordProperty("type2_interface_force", std::to_string(type2));
}

}  // namespace
}  // namespace freefloat
