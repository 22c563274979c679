#include "freefloat/experiment/spatial_campaign.hpp"

#include "freefloat/experiment/unwrap.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "freefloat/control/controller_spec.hpp"
#include "freefloat/control/space_robot_gravity.hpp"
#include "freefloat/multibody/body_scaling.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "freefloat/sim/simulation.hpp"
#include "parallel_sets.hpp"
#include "run_inputs.hpp"

namespace freefloat {

const char* runKey(SpatialRun run) {
  switch (run) {
    case SpatialRun::Free:
      return "FREE";
    case SpatialRun::FfTj:
      return "FF-TJ";
    case SpatialRun::FfOs:
      return "FF-OS";
  }
  return "?";
}

std::array<double, 5> values(const SpatialMetrics& m) {
  return {m.pos_rms, m.euler_rms, m.joint_rms, m.dp_rms, m.dh_rms};
}

SpatialMetrics compare(const SpatialTrajectory& run, const SpatialTrajectory& reference) {
  const Eigen::Index n = std::min(run.position.rows(), reference.position.rows());
  if (n == 0) throw std::invalid_argument("compare: an empty trajectory");
  // √Σ over the columns of each column's RMS error: the norm of the RMS errors.
  const auto norm = [n](const MatrixX& a, const MatrixX& b, Eigen::Index first, Eigen::Index cols) {
    return std::sqrt((a.block(0, first, n, cols) - b.block(0, first, n, cols)).squaredNorm() /
                     static_cast<double>(n));
  };
  SpatialMetrics m;
  m.pos_rms = norm(run.position, reference.position, 0, 3);
  m.euler_rms = norm(run.euler, reference.euler, 0, 3);
  m.joint_rms = norm(run.joints, reference.joints, 0, run.joints.cols());
  m.dp_rms = norm(run.momentum, reference.momentum, 0, 3);
  m.dh_rms = norm(run.momentum, reference.momentum, 3, 3);
  return m;
}

SpatialMetrics motion(const SpatialTrajectory& run) {
  SpatialTrajectory still = run;  // every row its first
  for (MatrixX* m : {&still.position, &still.euler, &still.joints, &still.momentum})
    if (m->rows() > 0) m->rowwise() = m->row(0).eval();
  return compare(run, still);
}

namespace {

int jointQ(const Model& m, const std::string& joint) {
  const auto id = m.jointId(joint);
  if (!id) throw std::invalid_argument("spatial campaign: no joint '" + joint + "' in " + m.name());
  return m.joint(*id).idx_q;
}

int bodyOf(const Model& m, const std::string& body) {
  const auto id = m.bodyId(body);
  if (!id) throw std::invalid_argument("spatial campaign: no body '" + body + "' in " + m.name());
  return *id;
}

// XYZ Euler angles of III.64: R = R_z(ψ) R_y(θ) R_x(φ).
Vector3 eulerXyz(const Matrix3& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

// Reads the SR's base pose, joints and momentum off either plant.
class SpatialRecorder {
 public:
  SpatialRecorder(const SpatialCampaign& c, const Model& model, long samples)
      : model_(model), data_(model_), base_(bodyOf(model_, c.base_body)) {
    for (const std::string& j : c.sr_joints) joint_q_.push_back(jointQ(model_, j));
    const auto n = static_cast<Eigen::Index>(samples);
    out_.t.reserve(static_cast<std::size_t>(samples));
    out_.position.resize(n, 3);
    out_.euler.resize(n, 3);
    out_.joints.resize(n, static_cast<Eigen::Index>(joint_q_.size()));
    out_.momentum.resize(n, 6);
  }

  void record(double t, const VectorX& q, const VectorX& v) {
    const auto k = static_cast<Eigen::Index>(out_.t.size());
    if (k >= out_.position.rows()) return;
    out_.t.push_back(t);
    const Force h = momentum(model_, data_, q, v, base_);  // runs the kinematics
    const Transform& X = data_.X_world[base_];
    if (k == 0) start_ = X.translation;
    Vector3 euler = eulerXyz(X.rotation);
    if (k > 0)  // unwrapped
      for (int a = 0; a < 3; ++a) euler[a] = unwrapped(previous_[a], euler[a]);
    previous_ = euler;
    out_.position.row(k) = (X.translation - start_).transpose();
    out_.euler.row(k) = euler.transpose();
    for (std::size_t j = 0; j < joint_q_.size(); ++j)
      out_.joints(k, static_cast<Eigen::Index>(j)) = q[joint_q_[j]];
    out_.momentum.row(k) << h.linear.transpose(), h.angular.transpose();
  }

  SpatialTrajectory finish() {
    const auto n = static_cast<Eigen::Index>(out_.t.size());
    out_.position.conservativeResize(n, Eigen::NoChange);
    out_.euler.conservativeResize(n, Eigen::NoChange);
    out_.joints.conservativeResize(n, Eigen::NoChange);
    out_.momentum.conservativeResize(n, Eigen::NoChange);
    return std::move(out_);
  }

 private:
  Model model_;
  Data data_;
  int base_;
  std::vector<int> joint_q_;
  Vector3 start_ = Vector3::Zero(), previous_ = Vector3::Zero();
  SpatialTrajectory out_;
};

// The free SR's start: the base where it sits on the testbed at rest, the same arm angles.
VectorX freeStart(const SpatialCampaign& c, const VectorX& testbed_q0) {
  const Model& tb = c.testbed.model;
  Data data(tb);
  forwardKinematics(tb, data, testbed_q0);
  const Transform& X = data.X_world[bodyOf(tb, c.base_body)];
  const Model& sr = c.space_robot.model;
  VectorX q = sr.neutralConfiguration();
  const int base = bodyOf(sr, c.base_body);
  if (sr.joint(base).type != JointType::FreeFlyer)
    throw std::invalid_argument("spatial campaign: the space robot's base is not on a free-flyer root");
  const int i = sr.joint(base).idx_q;
  q.segment<3>(i) = X.translation;
  q.segment<4>(i + 3) = Eigen::Quaterniond(X.rotation).coeffs();  // x y z w
  for (const std::string& j : c.sr_joints) q[jointQ(sr, j)] = testbed_q0[jointQ(tb, j)];
  return q;
}

}  // namespace

VectorX spatialStart(const SpatialCampaign& c) {
  const Model& m = c.testbed.model;
  VectorX q = m.neutralConfiguration();
  for (std::size_t k = 0; k < c.platform_joints.size(); ++k)
    q[jointQ(m, c.platform_joints[k])] = c.platform_start[k];
  for (std::size_t k = 0; k < c.sr_joints.size(); ++k) q[jointQ(m, c.sr_joints[k])] = c.sr_start[k];
  // Each spring holds the gravity force on its coordinate, −k (d − d₀) = g(q); g depends on the
  // deflections only through the SR's tilt, so the fixed point converges in a few steps.
  Data data(m);
  for (int iteration = 0; iteration < 20; ++iteration) {
    const VectorX& g = generalizedGravity(m, data, q);
    double change = 0.0;
    for (const std::string& name : c.testbed.sensor_joints) {
      const Joint& j = m.joint(*m.jointId(name));
      const double d = j.compliance->rest - g[j.idx_v] / j.compliance->stiffness;
      change = std::max(change, std::abs(d - q[j.idx_q]));
      q[j.idx_q] = d;
    }
    if (change < 1e-15) break;
  }
  return q;
}

Vector6 calibrationBias(const SpatialCampaign& c, const PlantDescription& lab) {
  const VectorX q0 = spatialStart(c);
  Plant plant(c.testbed);
  const Wrench6 reading = plant.sensorWrench(q0, VectorX::Zero(plant.model().nv()));
  const Transform e = plant.sensorFrame(q0);
  Vector6 measured;
  measured << e.rotation * reading.head<3>(), e.rotation * reading.tail<3>();
  SpaceRobotGravity model(lab);
  VectorX q = q0;  // the lab sees the encoders and the deflections the reading implies
  model.deflect(reading, q);
  model.update(q);
  return measured - model.expectedWrench();
}

SpatialTrajectory runSpatial(const SpatialCampaign& c, const ExcitationSet& set, SpatialRun run,
                             bool joint_compensation) {
  const bool free = run == SpatialRun::Free;
  const PlantDescription& description = free ? c.space_robot : c.testbed;
  const VectorX q0 = spatialStart(c);
  RunSpec spec;
  spec.inputs = inputSpecs(description, set, true);
  spec.q0 = free ? freeStart(c, q0) : q0;
  spec.v0 = VectorX::Zero(description.model.nv());
  spec.simulation.duration = c.duration;
  spec.simulation.control_period = c.control_period;
  spec.simulation.integrator = c.integrator;
  spec.simulation.on_limit = SimulationSpec::OnLimit::Warn;  // every run completes; the report warns
  Simulation sim(description, spec, idealInstruments(description));
  const ControlContext context = sim.controlContext();
  if (!set.targets.empty())
    sim.addController(makeController(jointServoSpec(set.targets, c.servo_kp, c.servo_kd), context));
  // The lab's model of the testbed: the plant's, or with the mass error the campaign sets.
  PlantDescription lab = c.testbed;
  if (!c.lab_error_bodies.empty())
    lab.model = withScaledBodies(lab.model, c.lab_error_bodies, c.lab_error_scale);
  if (!free && joint_compensation && c.joint_gravity_compensation)
    sim.addController(makeController(jointGravityCompensationSpec(lab, c.sr_joints), context));
  if (!free) {
    SpatialForceFeedbackConfig ff = run == SpatialRun::FfTj ? c.ff_tj : c.ff_os;
    if (c.calibrate_at_rest) ff.bias = calibrationBias(c, lab);
    sim.addController(makeController(spatialForceFeedbackSpec(std::move(lab), std::move(ff)), context));
  }
  const long ticks = std::lround(c.duration / c.control_period) + 1;
  SpatialRecorder recorder(c, description.model, ticks);
  // The platform's joints against their limits (testbed runs): velocity index, drive, limits.
  struct Watched {
    int q, dof, drive;
    JointLimits limits;
  };
  std::vector<Watched> watched;
  if (!free)
    for (const std::string& j : c.platform_joints) {
      const Joint& joint = description.model.joint(*description.model.jointId(j));
      for (int k = 0; k < sim.plant().ndrives(); ++k)
        if (description.drives[static_cast<std::size_t>(k)].joint == j)
          watched.push_back({joint.idx_q, joint.idx_v, k, joint.limits});
    }
  double speed = 0.0, torque = 0.0, position = 0.0;
  const RunSummary summary = sim.run([&](double t) {
    recorder.record(t, sim.q(), sim.v());
    for (const Watched& w : watched) {
      const double middle = 0.5 * (w.limits.upper + w.limits.lower),
                   half = 0.5 * (w.limits.upper - w.limits.lower);
      position = std::max(position, std::abs(sim.q()[w.q] - middle) / half);
      speed = std::max(speed, std::abs(sim.v()[w.dof]) / w.limits.velocity);
      const DriveOutput& out = sim.plant().driveOutputs()[static_cast<std::size_t>(w.drive)];
      torque = std::max(torque, std::abs(out.joint_force) / w.limits.effort);
    }
  });
  SpatialTrajectory out = recorder.finish();
  out.peak_speed_ratio = speed;
  out.peak_torque_ratio = torque;
  out.peak_position_ratio = position;
  out.limit_events = summary.limit_events;
  return out;
}

SpatialOutcome runSpatialCampaign(const SpatialCampaign& campaign, int jobs,
                                  const std::function<void(int, int)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  SpatialOutcome outcome;
  outcome.sets.resize(campaign.sets.size());
  const auto run_set = [&](int i) {
    const ExcitationSet& set = campaign.sets[static_cast<std::size_t>(i)];
    SpatialSetOutcome& o = outcome.sets[static_cast<std::size_t>(i)];
    std::vector<SpatialTrajectory> runs;
    runs.reserve(kSpatialRuns.size());
    for (SpatialRun r : kSpatialRuns) runs.push_back(runSpatial(campaign, set, r));
    for (std::size_t k = 0; k < 2; ++k) {
      o.metrics[k] = compare(runs[k + 1], runs[0]);
      o.peak_speed_ratio[k] = runs[k + 1].peak_speed_ratio;
      o.peak_torque_ratio[k] = runs[k + 1].peak_torque_ratio;
      o.peak_position_ratio[k] = runs[k + 1].peak_position_ratio;
    }
    o.free_motion = motion(runs[0]);
    for (std::size_t k = 0; k < runs.size(); ++k)
      for (const LimitEvent& e : runs[k].limit_events)
        o.warnings.push_back(std::string(runKey(kSpatialRuns[k])) + ": " + e.summary());
    o.simulated = static_cast<double>(runs.size()) * campaign.duration;
    if (set.number == campaign.figure_set) o.runs = std::move(runs);
  };
  const auto set_name = [&](int i) {
    const ExcitationSet& set = campaign.sets[static_cast<std::size_t>(i)];
    return "set " + std::to_string(set.number) + " '" + set.name + "'";
  };
  runSetsInParallel(static_cast<int>(campaign.sets.size()), jobs, run_set, set_name, progress);
  for (const SpatialSetOutcome& s : outcome.sets) outcome.simulated += s.simulated;
  outcome.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace freefloat
