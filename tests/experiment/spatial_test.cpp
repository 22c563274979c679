// The spatial testbed (III.62-III.87): its starting state is a static equilibrium; the lab's
// expected wrench equals the full model's reading at rest; the SR joints' gravity compensation
// matters; both force-feedback laws stay within the thesis's 5 s numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "freefloat/control/space_robot_gravity.hpp"
#include "freefloat/control/spatial_force_feedback.hpp"
#include "freefloat/experiment/spatial_campaign.hpp"
#include "freefloat/multibody/body_scaling.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "spatial_support.hpp"

namespace freefloat {
namespace {

std::string experiment(const std::string& file) { return test::experimentPath(file); }
const SpatialCampaign& campaign() { return test::spatialCampaign(); }
using test::comparedSet;

// The testbed with the SR's arm reaching out: its CoM ≈ 0.1 m off the sensor's axis, a weight
// moment of ≈ 18 N m that tilts the SR ≈ 11 mrad on the 1700 N m/rad springs.
const SpatialCampaign& reaching() {
  static const SpatialCampaign c = [] {
    SpatialCampaign r = campaign();
    r.sr_start = {0, 0.5, 1.0, 0, 0.5, 0};
    return r;
  }();
  return c;
}

// The sensor's reading in the inertial frame, as the lab turns it (III.82).
Wrench6 inertial(const Wrench6& w, const Transform& e) {
  Wrench6 out;
  out << e.rotation * w.head<3>(), e.rotation * w.tail<3>();
  return out;
}

// The drives holding the full model's gravity at q0 leave every coordinate at rest: the
// springs carry the SR's weight at their deflections (the fixed point of spatialStart).
TEST(SpatialStart, IsAStaticEquilibrium) {
  const SpatialCampaign& c = reaching();
  const VectorX q0 = spatialStart(c);
  Plant plant(c.testbed);
  const VectorX zero = VectorX::Zero(plant.model().nv());
  Data data(plant.model());
  const VectorX g = generalizedGravity(plant.model(), data, q0);
  VectorX u = VectorX::Zero(plant.nu());
  for (int k = 0; k < plant.ndrives(); ++k)
    u[k] = driveVoltage(c.testbed.drives[static_cast<std::size_t>(k)].drive, g[plant.driveDof(k)], 0.0, 0.01);
  plant.setInput(u);
  VectorX qdd(plant.model().nv());
  plant.acceleration(0.0, q0, zero, qdd);
  // Round-off of O(1e2) N m torques through O(1e-3) kg m² of the lightest bodies.
  EXPECT_LT(qdd.lpNorm<Eigen::Infinity>(), 1e-9);
  const double tilt = q0[plant.model().joint(*plant.model().jointId("ft_ry")).idx_q];
  EXPECT_GT(std::abs(tilt), 1e-3);  // the CoM's moment tilts the SR on the 1700 N m/rad spring
}

// III.72-74 from masses and first moments only equals what the full model's sensor reads at
// rest: exactly at the true deflections, and to the second order in them when the lab takes
// the deflections from the reading (deflect). The rigid sensor of III.70 misses the SR's tilt.
TEST(ExpectedWrench, EqualsTheSensorReadingAtStaticEquilibrium) {
  const SpatialCampaign& c = reaching();
  const VectorX q0 = spatialStart(c);
  Plant plant(c.testbed);
  const Wrench6 reading = plant.sensorWrench(q0, VectorX::Zero(plant.model().nv()));
  const Wrench6 measured = inertial(reading, plant.sensorFrame(q0));
  SpaceRobotGravity lab(c.testbed);
  lab.update(q0);
  const double scale = measured.norm();
  EXPECT_LT((lab.expectedWrench() - measured).norm(), 1e-12 * scale);
  // III.73's form: F = Σm g down, τ the moment of that weight at the CoM, no τ_z. It counts the
  // sensor's own links past e (10 g each) that only some of its springs carry: they bound the gap.
  const Vector3 weight = lab.mass() * plant.model().gravity();
  const Vector3 moment = (lab.centerOfMass() - lab.sensorFrame().translation).cross(weight);
  double links = 0.0;
  for (const std::string& j : c.testbed.sensor_joints)
    links += plant.model().inertia(*plant.model().jointId(j)).mass;
  const double g = plant.model().gravity().norm();
  EXPECT_LT((lab.expectedWrench().head<3>() - weight).norm(), links * g);
  EXPECT_LT((lab.expectedWrench().tail<3>() - moment).norm(), links * g * 0.01);  // within 1 cm of e
  EXPECT_LT(std::abs(lab.expectedWrench()[5]), 1e-12 * scale);
  // From the reading: the deflections' small-angle estimate is off by O(θ²), θ ≈ 1e-2 rad.
  VectorX q = q0;
  for (int d : lab.sensorDofs()) q[d] = 0.0;  // encoders only: the lab does not see them
  lab.update(q);
  const double rigid = (lab.expectedWrench() - measured).norm();
  lab.deflect(reading, q);
  lab.update(q);
  const double deflected = (lab.expectedWrench() - measured).norm();
  std::printf("expected vs reading: rigid sensor %.3g N(m), deflected from the reading %.3g\n", rigid,
              deflected);
  EXPECT_GT(rigid, 0.1);  // m g h θ ≈ 184 N × 0.5 m × 0.011 rad
  const double theta = 0.011;
  EXPECT_LT(deflected, rigid * theta * 10.0);
}

// Weighing at rest: with the right masses the laws' model misses nothing; with two links 10 %
// too heavy in the lab's model the force it misses is their extra weight, Δm g, exactly.
TEST(ExpectedWrench, CalibrationAtRestFindsTheLabsMassError) {
  const SpatialCampaign& c = reaching();
  EXPECT_LT(calibrationBias(c, c.testbed).norm(), 1e-9);
  PlantDescription lab = c.testbed;
  const std::vector<std::string> heavier{"sr_link2", "sr_link3"};
  lab.model = withScaledBodies(lab.model, heavier, 1.1);
  double extra = 0.0;
  for (const std::string& b : heavier)
    extra += 0.1 * c.testbed.model.inertia(*c.testbed.model.bodyId(b)).mass;
  const Vector6 bias = calibrationBias(c, lab);
  const double g = c.testbed.model.gravity().norm();
  EXPECT_NEAR(bias[2], extra * g, 1e-9);  // measured − expected: the lab expects more weight down
  EXPECT_LT(std::abs(bias[0]) + std::abs(bias[1]) + std::abs(bias[5]), 1e-9);
  EXPECT_GT(std::hypot(bias[3], bias[4]), 1e-3);  // and a moment: the links sit off the axis
}

// The lab's model never reads the SR's inertia tensors: changing them changes nothing.
TEST(ExpectedWrench, UsesNoInertiaTensorOfTheSpaceRobot) {
  const SpatialCampaign& c = campaign();
  PlantDescription other = c.testbed;
  const Model& m = other.model;
  for (const char* body : {"sr_base", "sr_link2", "sr_link5"}) {
    const int id = *m.bodyId(body);
    const Inertia& I = m.inertia(id);
    other.model = other.model.withInertia(
        id, Inertia::fromCenterOfMass(I.mass, I.centerOfMass(), 3.0 * I.rotationalAboutCenterOfMass()));
  }
  const VectorX q0 = spatialStart(c);
  SpaceRobotGravity a(c.testbed), b(other);
  a.update(q0);
  b.update(q0);
  EXPECT_EQ(a.expectedWrench(), b.expectedWrench());
  EXPECT_EQ(a.gravityTorques(), b.gravityTorques());
}

// A resting SR on the testbed stays where it is under both laws: the expected wrench, the load
// the platform carries, the SR joints' compensation and the sensor's tilt all agree at rest, so
// nothing moves but round-off.
TEST(SpatialEmulation, ARestingSpaceRobotStaysStill) {
  SpatialCampaign c = reaching();
  c.duration = 1.0;
  ExcitationSet rest;
  rest.name = "rest";
  const SpatialTrajectory free = runSpatial(c, rest, SpatialRun::Free);
  for (SpatialRun run : {SpatialRun::FfTj, SpatialRun::FfOs}) {
    const SpatialMetrics m = compare(runSpatial(c, rest, run), free);
    EXPECT_LT(m.pos_rms, 1e-12) << runKey(run);
    EXPECT_LT(m.euler_rms, 1e-12) << runKey(run);
    EXPECT_LT(m.joint_rms, 1e-12) << runKey(run);
  }
}

// docs/campaign.md's set-1 table ("| pos_rms (m) | FREE | thesis | rigid | FF-TJ | FF-OS |"):
// each row's cells as written, by the metric's name.
std::vector<std::string> documentedRow(const std::string& metric) {
  std::ifstream doc(
      std::string(std::getenv("FREEFLOAT_SOURCE_DIR") ? std::getenv("FREEFLOAT_SOURCE_DIR") : ".") +
      "/docs/campaign.md");
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("| " + metric + " (", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream in(line.substr(line.find('|', 1) + 1));
    for (std::string cell; std::getline(in, cell, '|');)
      if (cell.find_first_not_of(' ') != std::string::npos)
        cells.push_back(cell.substr(cell.find_first_not_of(' ')));
    return cells;
  }
  return {};
}

// A number as the docs print it stands for every value that rounds to it: half a unit of its
// last digit ("0.0153": ±5e-5).
double halfLastDigit(const std::string& printed) {
  const std::string digits = printed.substr(0, printed.find_first_of(" eE"));
  const auto dot = digits.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(digits.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals);
}

// Over the thesis's 5 s, with the set docs/campaign.md compares (the arm's six joints driven
// by sines): what each law's errors are is what the docs print, to the digits they print (the
// run is deterministic: a change in the emulation's quality moves a digit), and the platform
// stays within its limits. The thesis's own numbers are the docs' business: all of ours are
// below them there.
TEST(SpatialEmulation, BothLawsErrAsTheDocsSayOverFiveSeconds) {
  const SpatialCampaign& c = campaign();
  ASSERT_EQ(c.duration, 5.0);
  const SpatialTrajectory free = runSpatial(c, comparedSet(), SpatialRun::Free);
  const SpatialMetrics own = motion(free);
  std::array<SpatialMetrics, 2> metrics;
  for (SpatialRun run : {SpatialRun::FfTj, SpatialRun::FfOs}) {
    const SpatialTrajectory t = runSpatial(c, comparedSet(), run);
    metrics[run == SpatialRun::FfTj ? 0 : 1] = compare(t, free);
    EXPECT_LE(t.peak_speed_ratio, 1.0) << runKey(run);
    EXPECT_LE(t.peak_torque_ratio, 1.0) << runKey(run);
    EXPECT_TRUE(t.limit_events.empty()) << runKey(run) << ": " << t.limit_events.front().summary();
  }
  const std::array<std::pair<const char*, double SpatialMetrics::*>, 5> rows{
      {{"pos_rms", &SpatialMetrics::pos_rms},
       {"euler_rms", &SpatialMetrics::euler_rms},
       {"joint_rms", &SpatialMetrics::joint_rms},
       {"dp_rms", &SpatialMetrics::dp_rms},
       {"dh_rms", &SpatialMetrics::dh_rms}}};
  for (const auto& [name, metric] : rows) {
    const std::vector<std::string> cells = documentedRow(name);
    ASSERT_EQ(cells.size(), 5U) << "docs/campaign.md: the set-1 row of " << name;
    // FREE's momenta are rounding (2e-11): no digit of theirs means anything.
    if (std::string_view(name).starts_with("pos") || std::string_view(name).starts_with("euler") ||
        std::string_view(name).starts_with("joint"))
      EXPECT_NEAR(own.*metric, std::stod(cells[0]), halfLastDigit(cells[0])) << "FREE " << name;
    EXPECT_NEAR(metrics[0].*metric, std::stod(cells[3]), halfLastDigit(cells[3])) << "FF-TJ " << name;
    EXPECT_NEAR(metrics[1].*metric, std::stod(cells[4]), halfLastDigit(cells[4])) << "FF-OS " << name;
  }
  // The operational-space law, which cancels the platform's own inertia, does better on each.
  EXPECT_LT(metrics[1].pos_rms, metrics[0].pos_rms);
  EXPECT_LT(metrics[1].euler_rms, metrics[0].euler_rms);
  EXPECT_LT(metrics[1].joint_rms, metrics[0].joint_rms);
}

// III.75-81 matters: without the SR joints' gravity torques the arm sags under its weight
// (≈ 20 N m on joint 2 against the drive's 33 N m s/rad of back-EMF) and its joint angles
// leave the free-floating ones far past the thesis's 0.051 rad.
TEST(SpatialEmulation, WithoutJointGravityCompensationTheJointsDoNotTrack) {
  const SpatialCampaign& c = campaign();
  const SpatialTrajectory free = runSpatial(c, comparedSet(), SpatialRun::Free);
  const SpatialMetrics on = compare(runSpatial(c, comparedSet(), SpatialRun::FfTj, true), free);
  const SpatialMetrics off = compare(runSpatial(c, comparedSet(), SpatialRun::FfTj, false), free);
  std::printf("joint RMS error norm: compensation on %.4g rad, off %.4g rad\n", on.joint_rms, off.joint_rms);
  EXPECT_LE(on.joint_rms, 0.051);
  EXPECT_GT(off.joint_rms, 0.051);
  EXPECT_GT(off.joint_rms, 5.0 * on.joint_rms);
}

// The speed guard: a platform joint moving past 90 % of its velocity limit gets a torque against
// its motion, M_jj (|q̇| − 0.9 v_max)/T; below the margin the commands are the law's alone.
TEST(SpatialForceFeedback, BrakesAJointPastItsSpeedMargin) {
  const SpatialCampaign& c = campaign();
  const VectorX q0 = spatialStart(c);
  Plant plant(c.testbed);
  ControlContext context;
  context.period = c.control_period;
  context.inputs = plant.inputNames();
  context.input_min.assign(context.inputs.size(), -48.0);
  context.input_max.assign(context.inputs.size(), 48.0);
  for (const DriveSpec& d : c.testbed.drives) context.encoders.push_back(d.joint);
  Measurement m;
  m.wrench = plant.sensorWrench(q0, VectorX::Zero(plant.model().nv()));
  m.joint_positions.resize(static_cast<Eigen::Index>(context.encoders.size()));
  const auto encoderOf = [&](const std::string& joint) {
    return static_cast<Eigen::Index>(std::find(context.encoders.begin(), context.encoders.end(), joint) -
                                     context.encoders.begin());
  };
  for (const std::string& j : context.encoders)
    m.joint_positions[encoderOf(j)] = q0[plant.model().joint(*plant.model().jointId(j)).idx_q];
  const int joint = 3;  // rp_joint4: 1.309 rad/s
  const double limit = plant.model().joint(*plant.model().jointId("rp_joint4")).limits.velocity;
  const auto command = [&](double rate, double margin) {
    SpatialForceFeedbackConfig config = c.ff_os;
    config.force = config.torque = PidGains{};
    config.posture_kp = config.posture_kd = config.com_kp = config.com_kd = 0.0;
    config.velocity_filter = 0.0;
    config.speed_margin = margin;
    SpatialForceFeedback ff(context, c.testbed, config);
    std::vector<double> out(7);
    Measurement later = m;
    ff.update(m, out);
    later.t = context.period;
    later.joint_positions[encoderOf("rp_joint4")] += rate * context.period;
    ff.update(later, out);
    return out[static_cast<std::size_t>(joint)];
  };
  const double fast = 1.2 * limit, slow = 0.5 * limit;
  EXPECT_LT(command(fast, 0.9), command(fast, 0.0) - 1e-3);  // braked: less voltage in the motion's sense
  EXPECT_DOUBLE_EQ(command(slow, 0.9), command(slow, 0.0));  // within the margin: untouched
}

TEST(SpatialCampaignFile, ABadLawNamesItsKey) {
  const std::vector<std::string> bad{"ff_os.law=transpose_jacobian"};
  try {
    (void)loadSpatialCampaign(experiment("spatial_campaign.yaml"), bad);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("ff_os.law"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace freefloat
