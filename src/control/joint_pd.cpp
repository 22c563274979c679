#include "freefloat/control/joint_pd.hpp"

namespace freefloat {

JointPdController::JointPdController(const ControlContext& context, std::vector<JointTarget> targets,
                                     double kp, double kd)
    : targets_(std::move(targets)), kp_(kp), kd_(kd), period_(context.period) {
  for (const JointTarget& t : targets_) {
    outputs_.push_back(context.input("V:" + t.joint));
    encoders_.push_back(context.encoder(t.joint));
  }
  previous_.assign(targets_.size(), 0.0);
}

void JointPdController::reset() { first_ = true; }

void JointPdController::update(const Measurement& m, std::span<double> command) {
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    const double q = m.joint_positions[encoders_[k]];
    const double rate = first_ ? 0.0 : (q - previous_[k]) / period_;
    previous_[k] = q;
    command[k] = kp_ * (targets_[k].position - q) - kd_ * rate;
  }
  first_ = false;
}

}  // namespace freefloat
