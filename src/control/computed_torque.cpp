#include "freefloat/control/computed_torque.hpp"

#include <algorithm>
#include <stdexcept>

#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"

namespace freefloat {

ComputedTorqueTracker::ComputedTorqueTracker(const ControlContext& context, PlantDescription model,
                                             std::shared_ptr<const ReferenceTrajectory> reference,
                                             ComputedTorqueConfig config)
    : model_(std::move(model)), reference_(std::move(reference)), config_(config), period_(context.period) {
  if (!reference_ || reference_->samples() == 0)
    throw std::invalid_argument("computed-torque tracker: an empty reference trajectory");
  if (config.kp < 0.0 || config.kd < 0.0 || config.velocity_filter < 0.0)
    throw std::invalid_argument("computed-torque tracker: kp, kd and velocity_filter must be >= 0");
  const Model& m = model_.model();
  for (int k = 0; k < model_.ndrives(); ++k) {
    const std::string& joint = model_.description().drives[static_cast<std::size_t>(k)].joint;
    const auto& names = reference_->coordinates;
    const auto column = std::find(names.begin(), names.end(), joint);
    if (column == names.end())
      throw std::invalid_argument("computed-torque tracker: the reference has no coordinate '" + joint + "'");
    outputs_.push_back(context.input("V:" + joint));
    encoders_.push_back(context.encoder(joint));
    dofs_.push_back(model_.driveDof(k));
    q_index_.push_back(m.joint(*m.jointId(joint)).idx_q);
    reference_column_.push_back(static_cast<int>(column - names.begin()));
  }
  q_ = m.neutralConfiguration();  // the sensor undeflected (III.31)
  v_ = VectorX::Zero(m.nv());
  a_ = VectorX::Zero(m.nv());
  previous_ = VectorX::Zero(static_cast<Eigen::Index>(dofs_.size()));
  tau_passive_ = VectorX::Zero(m.nv());
  errors_.assign(dofs_.size(), 0.0);
}

std::vector<ControllerSignal> ComputedTorqueTracker::signals() const {
  std::vector<ControllerSignal> s;
  const Model& m = model_.model();
  for (int dof : dofs_)
    for (int i = 1; i < m.nbodies(); ++i)
      if (m.joint(i).idx_v == dof)
        s.push_back({"hil/error/" + m.joint(i).name, m.joint(i).type == JointType::Prismatic ? "m" : "rad"});
  return s;
}

void ComputedTorqueTracker::reset() {
  v_.setZero();
  first_ = true;
  std::fill(errors_.begin(), errors_.end(), 0.0);
}

void ComputedTorqueTracker::update(const Measurement& m, std::span<double> command) {
  const ReferenceTrajectory& ref = *reference_;
  const int i = ref.sampleAt(m.t);
  // Velocities by backward difference of the encoders, low-passed (the testbed has no tachometers).
  const double alpha = config_.velocity_filter / (config_.velocity_filter + period_);
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const double q = m.joint_positions[encoders_[k]];
    const double raw = first_ ? 0.0 : (q - previous_[static_cast<Eigen::Index>(k)]) / period_;
    previous_[static_cast<Eigen::Index>(k)] = q;
    q_[q_index_[k]] = q;
    v_[dofs_[k]] = alpha * v_[dofs_[k]] + (1.0 - alpha) * raw;
  }
  first_ = false;
  // III.32: the outer loop's acceleration on each tracked coordinate; the sensor's stay zero.
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const int c = reference_column_[k], dof = dofs_[k];
    const double e = ref.q(i, c) - q_[q_index_[k]];
    errors_[k] = e;
    a_[dof] = ref.a(i, c) + config_.kp * e + config_.kd * (ref.v(i, c) - v_[dof]);
  }
  // III.33: Ĥ w + n̂, the passive joint forces (friction) the drives must also overcome, then
  // each drive's voltage for its joint force.
  const VectorX& tau = rnea(model_.model(), model_.data(), q_, v_, a_);
  passiveJointForces(model_.model(), q_, v_, tau_passive_, model_.coulombWidths());
  for (std::size_t k = 0; k < dofs_.size(); ++k) {
    const int dof = dofs_[k];
    const auto& drive = model_.description().drives[k].drive;
    command[k] = driveVoltage(drive, tau[dof] - tau_passive_[dof], v_[dof], model_.coulombWidth(dof));
  }
}

}  // namespace freefloat
