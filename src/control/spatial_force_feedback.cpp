#include "freefloat/control/spatial_force_feedback.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "freefloat/multibody/body_scaling.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/jacobian.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"

namespace freefloat {

namespace {

int sensorParent(const PlantDescription& d) {
  if (d.sensor_joints.empty())
    throw std::invalid_argument("spatial force feedback: the testbed has no sensor");
  return d.model.parent(*d.model.jointId(d.sensor_joints.front()));
}

// The RP alone: the lab's platform model, with the sensor's tool side and the SR massless.
PlantDescription platformOnly(const PlantDescription& testbed) {
  PlantDescription d = testbed;
  const Model& m = testbed.model;
  d.model = withScaledBodies(m, subtreeBodies(m, *m.jointId(testbed.sensor_joints.front())), 0.0);
  return d;
}

// Every 1-DOF joint that is not the sensor's: the platform's and the SR's, all encoded.
std::vector<std::string> encodedJoints(const PlantDescription& d) {
  std::vector<std::string> out;
  for (int i = 1; i < d.model.nbodies(); ++i) {
    const Joint& j = d.model.joint(i);
    if (j.isOneDof() && !j.compliance) out.push_back(j.name);
  }
  return out;
}

}  // namespace

SpatialForceFeedback::SpatialForceFeedback(const ControlContext& context, const PlantDescription& testbed,
                                           SpatialForceFeedbackConfig config)
    : config_(std::move(config)),
      gravity_(testbed),
      platform_(platformOnly(testbed)),
      configuration_(testbed.model, context, encodedJoints(testbed)),
      flange_(sensorParent(testbed)),
      period_(context.period) {
  if (config_.platform_joints.empty())
    throw std::invalid_argument("spatial force feedback: no platform joints");
  if (!(config_.force_filter >= 0.0) || !(config_.torque_filter >= 0.0) ||
      !(config_.velocity_filter >= 0.0) || !(config_.damping >= 0.0) || !(config_.posture_kp >= 0.0) ||
      !(config_.posture_kd >= 0.0) || !(config_.com_kp >= 0.0) || !(config_.com_kd >= 0.0))
    throw std::invalid_argument(
        "spatial force feedback: filters, damping, posture and CoM gains must be >= 0");
  const Model& m = testbed.model;
  for (const std::string& j : config_.platform_joints) {
    const auto drive = std::find_if(testbed.drives.begin(), testbed.drives.end(),
                                    [&j](const DriveSpec& d) { return d.joint == j; });
    if (drive == testbed.drives.end())
      throw std::invalid_argument("spatial force feedback: platform joint '" + j + "' has no drive");
    const Joint& joint = m.joint(*m.jointId(j));
    outputs_.push_back(context.input("V:" + j));
    encoders_.push_back(context.encoder(j));
    dofs_.push_back(joint.idx_v);
    drives_.push_back(drive->drive);
    widths_.push_back(platform_.coulombWidth(joint.idx_v));
    effort_.push_back(joint.limits.effort);
    speed_limit_.push_back(joint.limits.velocity);
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 6; ++k) pids_.emplace_back(k < 3 ? config_.force : config_.torque, period_, -inf, inf);
  const auto n = static_cast<Eigen::Index>(dofs_.size());
  J_ = Matrix6X::Zero(6, n);
  J_pinv_ = MatrixX::Zero(n, 6);
  qp_ = posture_ = previous_ = vp_ = tau_ = qdd_ = VectorX::Zero(n);
  v_ = a_ = passive_ = VectorX::Zero(m.nv());
  values_.assign(12, 0.0);
  inertia_.assign(dofs_.size(), 0.0);
  if (!(config_.speed_margin >= 0.0) || !(config_.speed_brake_time > 0.0))
    throw std::invalid_argument("spatial force feedback: speed_margin must be >= 0 and the brake time > 0");
}

std::vector<ControllerSignal> SpatialForceFeedback::signals() const {
  return {{"ff/error/fx", "N"},    {"ff/error/fy", "N"},      {"ff/error/fz", "N"},
          {"ff/error/tx", "N m"},  {"ff/error/ty", "N m"},    {"ff/error/tz", "N m"},
          {"ff/expected/fz", "N"}, {"ff/expected/tx", "N m"}, {"ff/expected/ty", "N m"},
          {"ff/com_error/x", "m"}, {"ff/com_error/y", "m"},   {"ff/com_error/z", "m"}};
}

void SpatialForceFeedback::reset() {
  for (Pid& p : pids_) p.reset();
  filtered_.setZero();
  vp_.setZero();
  com_rate_.setZero();
  first_ = true;
}

void SpatialForceFeedback::update(const Measurement& m, std::span<double> command) {
  VectorX& q = configuration_.update(m);
  const double beta = config_.velocity_filter / (config_.velocity_filter + period_);
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    qp_[i] = m.joint_positions[encoders_[k]];
    const double raw = first_ ? 0.0 : (qp_[i] - previous_[i]) / period_;
    previous_[i] = qp_[i];
    vp_[i] = beta * vp_[i] + (1.0 - beta) * raw;
    v_[dofs_[k]] = vp_[i];
  }
  const bool first_tick = first_;
  if (first_) {
    posture_ = qp_;  // the null space holds the starting posture
    // Each joint's own inertia (rotor included) at the start: the speed brake's scale.
    const MatrixX& M = crba(platform_.model(), platform_.data(), q);
    for (std::size_t k = 0; k < dofs_.size(); ++k) inertia_[k] = M(dofs_[k], dofs_[k]);
  }
  const auto lowPass = [&](double tau) { return first_ ? 0.0 : tau / (tau + period_); };
  const double af = lowPass(config_.force_filter), at = lowPass(config_.torque_filter);
  filtered_.head<3>() = af * filtered_.head<3>() + (1.0 - af) * m.wrench.head<3>();
  filtered_.tail<3>() = at * filtered_.tail<3>() + (1.0 - at) * m.wrench.tail<3>();
  first_ = false;

  if (config_.sensor_deflection) gravity_.deflect(filtered_, q);
  gravity_.update(q);
  const Matrix3& R = gravity_.sensorFrame().rotation;
  Vector6 measured;  // III.82: [F; τ] in the inertial frame, about e's origin
  measured << R * filtered_.head<3>(), R * filtered_.tail<3>();
  const Vector6 raw = measured - gravity_.expectedWrench();  // III.83's goal: error → 0
  const Vector6 error = raw - config_.bias;
  Vector6 pid;
  for (int k = 0; k < 6; ++k) pid[k] = pids_[static_cast<std::size_t>(k)].update(error[k]);
  const Vector3& com = gravity_.centerOfMass();
  if (first_tick) com_start_ = com_previous_ = com;
  com_rate_ = beta * com_rate_ + (1.0 - beta) * (com - com_previous_) / period_;
  com_previous_ = com;
  pid.head<3>() += config_.com_kp * (com_start_ - com) - config_.com_kd * com_rate_;

  jacobian(q);
  if (config_.law == SpatialForceFeedbackConfig::Law::TransposeJacobian)
    transposeJacobian(pid, command);
  else
    operationalSpace(pid, measured, command);

  for (int k = 0; k < 6; ++k) values_[static_cast<std::size_t>(k)] = error[k];
  values_[6] = gravity_.expectedWrench()[2];
  values_[7] = gravity_.expectedWrench()[3];
  values_[8] = gravity_.expectedWrench()[4];
  for (std::size_t k = 0; k < 3; ++k)
    values_[9 + k] = com_start_[static_cast<Eigen::Index>(k)] - com[static_cast<Eigen::Index>(k)];
}

// III.84-85: the columns of the RP's joints at e's origin, world axes; and the damped J⁺.
void SpatialForceFeedback::jacobian(const VectorX& q) {
  const Model& m = platform_.model();
  const Matrix6X& axes = computeJointJacobians(m, platform_.data(), q);  // world axes, about the origin
  const Vector3& p = gravity_.sensorFrame().translation;
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const auto s = axes.col(dofs_[k]);
    J_.col(c).head<3>() = s.head<3>();
    J_.col(c).tail<3>() = s.tail<3>() + s.head<3>().cross(p);  // v_e = v_O + ω × p_e
  }
  Matrix6 JJt = J_ * J_.transpose();
  JJt.diagonal().array() += config_.damping * config_.damping;
  J_pinv_.noalias() = J_.transpose() * JJt.ldlt().solve(Matrix6::Identity());
}

// (I − J⁺J) applied to the posture servo's −k_p (q − q₀) − k_d q̇.
void SpatialForceFeedback::nullSpace(Eigen::Ref<VectorX> out) const {
  out = -config_.posture_kp * (qp_ - posture_) - config_.posture_kd * vp_;
  const Vector6 task = J_ * out;
  out.noalias() -= J_pinv_ * task;
}

void SpatialForceFeedback::transposeJacobian(const Vector6& pid, std::span<double> command) {
  // τ = ĝ(q) + Jᵀ W: ĝ holds the platform and the SR's expected weight; W = [τ; F], Motion order.
  Vector6 W;
  W << pid.tail<3>(), pid.head<3>();
  // The posture servo's torque through N = I − J⁺J, which is symmetric (= I − JᵀJ⁺ᵀ): it
  // exerts no wrench at e.
  nullSpace(tau_);
  tau_.noalias() += J_.transpose() * W;
  const VectorX& g = gravity_.gravityTorques();
  for (std::size_t k = 0; k < dofs_.size(); ++k) tau_[static_cast<Eigen::Index>(k)] += g[dofs_[k]];
  drive(command);
}

// The platform's limits, then volts: past `speed_margin` of a joint's velocity limit a brake
// M_jj (|q̇| − margin v_max) / T takes the excess out in T; every torque within its effort.
void SpatialForceFeedback::drive(std::span<double> command) {
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const double allowed = config_.speed_margin * speed_limit_[k];
    const double excess = std::abs(vp_[i]) - allowed;
    if (config_.speed_margin > 0.0 && excess > 0.0)
      tau_[i] -= std::copysign(inertia_[k] * excess / config_.speed_brake_time, vp_[i]);
    command[k] = driveVoltage(drives_[k], std::clamp(tau_[i], -effort_[k], effort_[k]), vp_[i], widths_[k]);
  }
}

void SpatialForceFeedback::operationalSpace(const Vector6& pid, const Vector6& measured,
                                            std::span<double> command) {
  const Model& m = platform_.model();
  Data& data = platform_.data();
  // J̇q̇: e's classical acceleration at q̈ = 0 (the flange's spatial acceleration, shifted to e).
  a_.setZero();
  forwardKinematics(m, data, configuration_.q(), v_, a_);
  const Transform& X = data.X_world[flange_];
  const Vector3 r = X.rotation.transpose() * (gravity_.sensorFrame().translation - X.translation);
  const Motion& vb = data.v[flange_];
  const Motion& ab = data.a[flange_];
  const Vector3 alpha = ab.angular;
  const Vector3 lin = ab.linear + alpha.cross(r) + vb.angular.cross(vb.linear + vb.angular.cross(r));
  Vector6 drift;
  drift << X.rotation * alpha, X.rotation * lin;
  Vector6 desired;  // [angular; linear] accelerations of e
  desired << pid.tail<3>(), pid.head<3>();
  nullSpace(qdd_);  // q̈₀ projected
  qdd_.noalias() += J_pinv_ * (desired - drift);
  for (std::size_t k = 0; k < dofs_.size(); ++k) a_[dofs_[k]] = qdd_[static_cast<Eigen::Index>(k)];
  // τ = M q̈ + n − τ_passive − Jᵀ w, by RNEA of the platform alone.
  const VectorX& inverse = rnea(m, data, configuration_.q(), v_, a_);
  passiveJointForces(m, configuration_.q(), v_, passive_, platform_.coulombWidths());
  // The load on e: the tool side's weight (III.73) and what the SR does beyond it (the error);
  // not the reading itself, whose axes each miss a few of the sensor's own links.
  const Vector6 carried = gravity_.weightWrench() + (measured - gravity_.expectedWrench());
  Vector6 load;
  load << carried.tail<3>(), carried.head<3>();
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    tau_[i] = inverse[dofs_[k]] - passive_[dofs_[k]] - J_.col(i).dot(load);
  }
  drive(command);
}

}  // namespace freefloat
