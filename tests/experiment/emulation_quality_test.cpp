// The planar campaign's emulation-quality metrics (docs/campaign.md, "Emulation quality") on
// trajectories whose answers are known in closed form, the non-uniform model error (msr2), and
// one physics check: FF-ASR's identified added mass is the PID's 1/(g kᵢ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

#include "freefloat/experiment/body_errors.hpp"
#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/io/scenario.hpp"

namespace freefloat {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::string sourceDir() {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return dir ? dir : ".";
}

// n samples of t = k h with k < n, zero everywhere; `wrench` rows when a testbed run.
SrTrajectory qualityTrajectory(Eigen::Index n, double h, bool wrench) {
  SrTrajectory s;
  s.pose = MatrixX::Zero(n, 3);
  s.joints = MatrixX::Zero(n, 2);
  s.momentum = MatrixX::Zero(n, 3);
  if (wrench) s.wrench = MatrixX::Zero(n, 3);
  s.mass = 3.0;
  for (Eigen::Index k = 0; k < n; ++k) s.t.push_back(static_cast<double>(k) * h);
  return s;
}

// Four whole periods of 1000 samples: Σ sin² = n / 2 exactly (to rounding).
constexpr Eigen::Index kSamples = 4000;
constexpr double kStep = 1e-3, kOmega = kTwoPi;  // 1 Hz, 1 ms

TEST(EmulationQuality, ErrorsAreFractionsOfTheReferencesOwnExcursion) {
  SrTrajectory ref = qualityTrajectory(kSamples, kStep, false), run = ref;
  for (Eigen::Index k = 0; k < kSamples; ++k) {
    const double s = std::sin(kOmega * ref.t[static_cast<std::size_t>(k)]);
    ref.pose.row(k) << 0.2 + 0.03 * s, -0.1 + 0.04 * s, 1.0 + 0.5 * s;  // from its start: 0.05 s m
    ref.joints.row(k) << 0.3 * s, 0.4 * s;                              // 0.5 s rad
    run.pose.row(k) = ref.pose.row(k) + Eigen::RowVector3d(0.003, -0.004, 0.01);
    run.joints.row(k) = ref.joints.row(k) + Eigen::RowVector2d(0.06, 0.08);
  }
  const EmulationQuality q = emulationQuality(run, ref);
  // Δr = 0.005 m against RMS |r − r(0)| = 0.05/√2; Δψ 0.01 against 0.5/√2; Δθ 0.1 against 0.5/√2.
  ASSERT_TRUE(q.dr_frac && q.dpsi_frac && q.dtheta_frac);
  EXPECT_NEAR(*q.dr_frac, 0.005 / (0.05 / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(*q.dpsi_frac, 0.01 / (0.5 / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(*q.dtheta_frac, 0.1 / (0.5 / std::sqrt(2.0)), 1e-12);
  // A free run has no interface: no energy, no added mass.
  EXPECT_FALSE(q.energy_net || q.energy_abs || q.added_mass || q.added_mass_frac);
}

TEST(EmulationQuality, AReferenceThatDoesNotMoveLeavesTheFractionUndefined) {
  SrTrajectory ref = qualityTrajectory(100, kStep, false), run = ref;
  ref.pose.col(0).setConstant(0.5);  // still, off the origin: its excursion is zero
  ref.joints.col(1).setConstant(0.7);
  run.pose.col(0).setConstant(0.51);
  run.pose.col(2).setConstant(0.02);
  run.joints.col(0).setConstant(0.1);
  const EmulationQuality q = emulationQuality(run, ref);
  EXPECT_FALSE(q.dr_frac);
  EXPECT_FALSE(q.dpsi_frac);
  EXPECT_FALSE(q.dtheta_frac);
}

TEST(EmulationQuality, TheInterfaceEnergyOfADamperAndASpring) {
  // x = A sin ωt; the SR pushes the sensor with c ẋ along the world's x (a damper: the platform
  // takes c ∫ẋ² = c A² ω² T / 2 from it over whole periods) or k x (a spring: nothing net, and
  // ∫|k x ẋ| = 2 k A² a period), read in e, turned by ψ (about π/2: the world's x is e's −y).
  // τ = d ψ̇ on a turning base takes d ∫ψ̇².
  // 4001 samples: t from 0 to 4 s, whole periods end to end.
  const Eigen::Index n = kSamples + 1;
  const double A = 0.02, c = 3.0, k = 50.0, d = 0.4, B = 0.1, T = kSamples * kStep;
  const auto expect = [&](double turn, bool spring) {
    SrTrajectory ref = qualityTrajectory(n, kStep, false), run = qualityTrajectory(n, kStep, true);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double t = run.t[static_cast<std::size_t>(i)], s = std::sin(kOmega * t);
      const double xd = A * kOmega * std::cos(kOmega * t), pd = B * kOmega * std::cos(kOmega * t);
      const double psi = turn + (spring ? 0.0 : B * s);
      run.pose.row(i) << A * s, 0.0, psi;
      const double fx = spring ? k * A * s : c * xd;  // in the world; in e, turned back by ψ
      run.wrench.row(i) << std::cos(psi) * fx, -std::sin(psi) * fx, spring ? 0.0 : d * pd;
    }
    const EmulationQuality q = emulationQuality(run, ref);
    ASSERT_TRUE(q.energy_net && q.energy_abs);
    // Central differences scale ẋ by sinc(ωh) = 1 − 6.6e-6; the trapezoid is exact on whole periods.
    if (spring) {
      EXPECT_NEAR(*q.energy_net, 0.0, 1e-6) << turn;
      // |P| kinks at its 16 zeros, where the trapezoid errs by O(h²) each: 5e-5.
      EXPECT_NEAR(*q.energy_abs, 4 * 2 * k * A * A, 5e-5 * 8 * k * A * A) << turn;
    } else {
      const double taken = (c * A * A + d * B * B) * kOmega * kOmega * T / 2;
      EXPECT_NEAR(*q.energy_net, -taken, 1e-5 * taken) << turn;
      EXPECT_NEAR(*q.energy_abs, taken, 1e-5 * taken) << turn;
    }
  };
  expect(0.0, false);
  expect(std::numbers::pi / 2, false);
  expect(0.0, true);
  expect(std::numbers::pi / 2, true);
}

TEST(EmulationQuality, TheAddedMassIsTheInterfaceForcePerAcceleration) {
  // The SR's CoM at x = A sin ωt, y = A/2 cos ωt under a thrust (the reference's momentum
  // changes); the platform pushes it back with m_a a, so the sensor reads w = m_a a. On top,
  // the sensor's mode rings at Ω = 1400 rad/s: there the spring accelerates the SR, F = m a,
  // from rest, with a velocity 1e-3 of the excitation's (its acceleration Ω/ω = 223 times
  // that, 0.2 of the excitation's): a fit on a = ṗ would be off by tens of percent, the
  // integrated one is not.
  const double A = 0.05, m_a = 0.22, Omega = 1400.0, ring = 1e-3 * A * kOmega / Omega;
  SrTrajectory ref = qualityTrajectory(kSamples, kStep, false),
               run = qualityTrajectory(kSamples, kStep, true);
  const double m = run.mass;
  for (Eigen::Index i = 0; i < kSamples; ++i) {
    const double t = run.t[static_cast<std::size_t>(i)], s = std::sin(kOmega * t), co = std::cos(kOmega * t);
    const double w2 = kOmega * kOmega, rs = std::sin(Omega * t), rc = std::cos(Omega * t);  // v_r ∝ sin
    ref.momentum.row(i) << m * A * kOmega * co, -m * A / 2 * kOmega * s, 0.0;
    run.momentum.row(i) = ref.momentum.row(i);
    run.momentum(i, 0) += m * ring * Omega * rs;
    // The sensor reads the SR's push: m_a a of the excitation, −m a of the ringing.
    run.wrench.row(i) << -m_a * A * w2 * s - m * ring * Omega * Omega * rc, -m_a * A / 2 * w2 * co, 0.0;
  }
  const EmulationQuality q = emulationQuality(run, ref);
  ASSERT_TRUE(q.added_mass && q.added_mass_frac);
  // The trapezoid's error on ∫F: (ωh)²/12 = 3e-6 on the excitation, and on the ringing (Ωh =
  // 1.4) a fifth of a term already 1e-6 of the fit: 1e-4 holds both.
  EXPECT_NEAR(*q.added_mass, m_a, 1e-4 * m_a);
  EXPECT_NEAR(*q.added_mass_frac, m_a / m, 1e-4 * m_a / m);
  // With no force but the interface's (an arm set: the reference's momentum constant) the fit
  // would return −m whatever the emulation: undefined; and in HIL, which fires no thrusters.
  EXPECT_FALSE(emulationQuality(run, ref, false).added_mass);
  ref.momentum.setConstant(1e-13);
  const EmulationQuality arm = emulationQuality(run, ref);
  EXPECT_FALSE(arm.added_mass || arm.added_mass_frac);
  EXPECT_TRUE(arm.energy_net);
}

// The physics check of the added-mass metric: III.35's PID on force against a drive of velocity
// gain g (m/s per V) is type 1 in the platform's velocity, F = a/(g kᵢ) (docs/campaign.md), so
// on a thruster set FF-ASR's identified m_a is 1/(g kᵢ) = 0.22 kg, and FF2-ASR's (type 2) is
// near zero. At ω = 1 rad/s the loop's other terms are in quadrature with a (the fit does not
// see them) or of relative size kp ω/kᵢ = 7e-5, ω² τ τ_m = 7e-5 (the 20 ms input filter, the
// drive's 3.6 ms lag). What 1/(g kᵢ) leaves out is the rail's Coulomb friction (20 N, smoothed
// at low speed), which stiffens the axis where the SR moves slowly: this 2 s run gives +1.7 %,
// the 10 s run +1.0 %, thrust-fx-w4 (a quarter of the speed) +3.7 %. Hence 3 % on this set.
TEST(EmulationQuality, FfAsrsAddedMassOnAThrusterSetIsThePidsOneOverGKi) {
  const std::vector<std::string> overrides{"duration=2"};
  const PlanarCampaign c = loadPlanarCampaign(sourceDir() + "/experiments/planar_campaign.yaml", overrides);
  double g = 0.0;  // dF/dV = η N C/R against dF/dq̇ = η N² C²/R + the joint's viscous friction
  for (const DriveSpec& spec : c.testbed.drives)
    if (spec.joint == "rp_x") {
      const DcDrive& x = spec.drive;
      const double eta = x.transmission.efficiency, N = x.transmission.ratio, C = x.motor.torque_constant,
                   R = x.motor.resistance;
      g = (eta * N * C / R) / (eta * N * N * C * C / R +
                               c.testbed.model.joint(*c.testbed.model.jointId("rp_x")).viscous_friction);
    }
  ASSERT_GT(g, 0.0);
  const double predicted = 1.0 / (g * c.ff.force.ki);
  EXPECT_NEAR(predicted, 0.22, 0.005);         // docs/campaign.md's number
  for (const char* name : {"thrust-fx-w1"}) {  // F_x alone: thrust-fy's also turn the SR (below)
    const auto set =
        std::find_if(c.sets.begin(), c.sets.end(), [&](const ExcitationSet& s) { return s.name == name; });
    ASSERT_NE(set, c.sets.end()) << name;
    const SrTrajectory at = runPlanar(c, *set, PlanarRun::AT);
    const EmulationQuality ff = emulationQuality(runPlanar(c, *set, PlanarRun::Ff), at);
    const EmulationQuality ff2 = emulationQuality(runPlanar(c, *set, PlanarRun::Ff2), at);
    ASSERT_TRUE(ff.added_mass && ff2.added_mass) << name;
    EXPECT_NEAR(*ff.added_mass, predicted, 0.03 * predicted) << name;
    EXPECT_LT(std::abs(*ff2.added_mass), 0.1 * predicted) << name;
    RecordProperty(std::string(name) + "_ff_added_mass", std::to_string(*ff.added_mass));
    RecordProperty(std::string(name) + "_ff2_added_mass", std::to_string(*ff2.added_mass));
  }
}

TEST(BodyErrors, EachBodysMassCentreOfMassAndInertiaAreOffByItsOwnAmount) {
  const PlantDescription d = loadPlantFile(sourceDir() + "/models/planar_space_robot.yaml");
  const Model& m = d.model;
  const int base = *m.bodyId("sr_base"), link = *m.bodyId("sr_link1");
  const std::vector<BodyError> errors{{"sr_base", 1.03, Vector3(0.003, -0.002, 0.0), 1.15},
                                      {"sr_link1", 0.96, Vector3::Zero(), 0.85}};
  const Model e = withBodyErrors(m, errors);
  EXPECT_NEAR(e.inertia(base).mass, 1.03 * m.inertia(base).mass, 1e-15);
  EXPECT_LT(
      (e.inertia(base).centerOfMass() - m.inertia(base).centerOfMass() - Vector3(0.003, -0.002, 0.0)).norm(),
      1e-15);
  EXPECT_LT(
      (e.inertia(base).rotationalAboutCenterOfMass() - 1.15 * m.inertia(base).rotationalAboutCenterOfMass())
          .norm(),
      1e-14);
  EXPECT_NEAR(e.inertia(link).mass, 0.96 * m.inertia(link).mass, 1e-15);
  EXPECT_LT((e.inertia(link).centerOfMass() - m.inertia(link).centerOfMass()).norm(), 1e-15);
  const int other = *m.bodyId("sr_link2");  // untouched
  EXPECT_EQ(e.inertia(other).mass, m.inertia(other).mass);
  EXPECT_THROW((void)withBodyErrors(m, std::vector<BodyError>{{"nope", 1.0, Vector3::Zero(), 1.0}}),
               std::invalid_argument);
  EXPECT_THROW((void)withBodyErrors(m, std::vector<BodyError>{{"sr_base", 0.0, Vector3::Zero(), 1.0}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace freefloat
