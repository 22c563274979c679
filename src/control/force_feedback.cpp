#include "freefloat/control/force_feedback.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace freefloat {

namespace {

std::array<Pid, 3> forcePids(const ControlContext& c, const ForceFeedbackConfig& f,
                             const std::array<int, 3>& out) {
  auto pid = [&](const PidGains& g, int k) {
    return Pid(g, c.period, c.input_min[static_cast<std::size_t>(out[static_cast<std::size_t>(k)])],
               c.input_max[static_cast<std::size_t>(out[static_cast<std::size_t>(k)])]);
  };
  return {pid(f.force, 0), pid(f.force, 1), pid(f.torque, 2)};
}

std::array<int, 3> resolve(const ControlContext& c, const std::array<std::string, 3>& names, bool input) {
  std::array<int, 3> out{};
  for (std::size_t k = 0; k < 3; ++k) out[k] = input ? c.input(names[k]) : c.encoder(names[k]);
  return out;
}

}  // namespace

ForceFeedbackController::ForceFeedbackController(const ControlContext& context, ForceFeedbackConfig config)
    : config_(std::move(config)),
      outputs_(resolve(context, config_.inputs, true)),
      encoders_(resolve(context, config_.encoders, false)),
      force_pid_(forcePids(context, config_, outputs_)),
      period_(context.period) {
  if (!(config_.force_filter >= 0.0) || !(config_.torque_filter >= 0.0))
    throw std::invalid_argument("force feedback: the filters' time constants must be >= 0");
  if (config_.tare_samples < 0) throw std::invalid_argument("force feedback: tare_samples must be >= 0");
  if (!(config_.force_kii >= 0.0) || !(config_.torque_kii >= 0.0))
    throw std::invalid_argument("force feedback: kii must be >= 0");
  kii_ = {config_.force_kii, config_.force_kii, config_.torque_kii};
  for (std::size_t k = 0; k < 3; ++k) {
    min_[k] = context.input_min[static_cast<std::size_t>(outputs_[k])];
    max_[k] = context.input_max[static_cast<std::size_t>(outputs_[k])];
  }
  if (!config_.com) return;
  const ComRegulatorConfig& com = *config_.com;
  if (com.static_model) {
    static_com_.emplace(*com.static_model, com.static_model_joints);
    for (const std::string& j : com.static_model_joints) static_joint_encoders_.push_back(context.encoder(j));
    joint_angles_.resize(com.static_model_joints.size());
  }
  // A voltage correction shares the x and y drives' range with the force loop; a force set
  // point is not limited here.
  const bool volts = com.output == ComRegulatorConfig::Output::Voltage;
  const auto limit = [&](int k, bool upper) {
    const auto i = static_cast<std::size_t>(outputs_[static_cast<std::size_t>(k)]);
    if (!volts)
      return upper ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    return upper ? context.input_max[i] : context.input_min[i];
  };
  com_pid_.emplace(std::array<Pid, 2>{Pid(com.gains, context.period, limit(0, false), limit(0, true)),
                                      Pid(com.gains, context.period, limit(1, false), limit(1, true))});
}

void ForceFeedbackController::addDoubleIntegral(const Vector3& error, std::span<double> command) {
  // Backward Euler twice; frozen while its axis is saturated (the PID's anti-windup rule).
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (kii_[i] == 0.0) continue;
    const double total = command[i] + kii_[i] * double_integral_[k];
    const bool saturated = (total >= max_[i] && error[k] > 0.0) || (total <= min_[i] && error[k] < 0.0);
    if (!saturated) {
      integral_[k] += error[k] * period_;
      double_integral_[k] += integral_[k] * period_;
    }
    command[i] += kii_[i] * double_integral_[k];
  }
}

std::vector<ControllerSignal> ForceFeedbackController::signals() const {
  std::vector<ControllerSignal> s{
      {"ff/force_inertial/x", "N"}, {"ff/force_inertial/y", "N"}, {"ff/torque/z", "N m"}};
  if (com_pid_) {
    for (const char* n : {"com/estimate/x", "com/estimate/y", "com/error/x", "com/error/y"})
      s.push_back({n, "m"});
  }
  return s;
}

void ForceFeedbackController::reset() {
  for (Pid& p : force_pid_) p.reset();
  if (com_pid_)
    for (Pid& p : *com_pid_) p.reset();
  first_ = true;
  values_.fill(0.0);
  tare_.setZero();
  ticks_ = 0;
  integral_.setZero();
  double_integral_.setZero();
}

void ForceFeedbackController::update(const Measurement& m, std::span<double> command) {
  if (ticks_ < config_.tare_samples) {  // hold still and learn the in-plane offsets
    tare_ += Vector3(m.wrench[0], m.wrench[1], m.wrench[5]) / config_.tare_samples;
    ++ticks_;
    for (double& c : command) c = 0.0;
    return;
  }
  const auto enc = [&](int k) { return m.joint_positions[encoders_[static_cast<std::size_t>(k)]]; };
  const double x = enc(0), y = enc(1), psi = enc(2);
  // The wrench through 1/(T_f s + 1), by backward Euler; started at the first reading.
  const double a_force = config_.force_filter / (config_.force_filter + period_);
  const double a_torque = config_.torque_filter / (config_.torque_filter + period_);
  Wrench6 reading = m.wrench;
  reading[0] -= tare_[0];
  reading[1] -= tare_[1];
  reading[5] -= tare_[2];
  if (first_) filtered_ = reading;
  for (int k = 0; k < 6; ++k) {
    const double a = k == 5 ? a_torque : a_force;
    filtered_[k] = a * filtered_[k] + (1.0 - a) * reading[k];
  }
  const Wrench6& w = filtered_;
  // III.34: the reading's in-plane force into the inertial frame (ψ_RP from the encoder).
  const double c = std::cos(psi), s = std::sin(psi);
  const double fx = c * w[0] - s * w[1], fy = s * w[0] + c * w[1];
  const double tz = w[5];
  values_[0] = fx;
  values_[1] = fy;
  values_[2] = tz;
  // III.35: drive the interface wrench to zero (or to the CoM cascade's set point).
  command[2] = force_pid_[2].update(tz);
  if (!com_pid_) {
    command[0] = force_pid_[0].update(fx);
    command[1] = force_pid_[1].update(fy);
    addDoubleIntegral({fx, fy, tz}, command);
    first_ = false;
    return;
  }
  const ComRegulatorConfig& com = *config_.com;
  if (first_) mass_ = com.mass > 0.0 ? com.mass : -w[2] / com.gravity;
  Vector2 c_e;
  if (static_com_) {
    for (std::size_t k = 0; k < joint_angles_.size(); ++k)
      joint_angles_[k] = m.joint_positions[static_joint_encoders_[k]];
    c_e = static_com_->at(joint_angles_).head<2>();  // III.47
  } else {
    c_e = comFromTorques(w, mass_, com.gravity, com.height);  // III.44-45
  }
  const Vector2 r = inInertialFrame(x, y, psi, c_e);  // III.46
  if (first_) com_target_ = r;  // momentum zero: the centre of mass stays where it starts
  first_ = false;
  const Vector2 error = com_target_ - r;
  const double ux = (*com_pid_)[0].update(error.x()), uy = (*com_pid_)[1].update(error.y());
  if (com.output == ComRegulatorConfig::Output::Voltage) {
    command[0] = force_pid_[0].update(fx) + ux;
    command[1] = force_pid_[1].update(fy) + uy;
    addDoubleIntegral({fx, fy, tz}, command);
  } else {
    // The force the SR should feel is (ux, uy) on it, so the sensor should read its opposite.
    command[0] = force_pid_[0].update(fx + ux);
    command[1] = force_pid_[1].update(fy + uy);
    addDoubleIntegral({fx + ux, fy + uy, tz}, command);
  }
  values_[3] = r.x();
  values_[4] = r.y();
  values_[5] = error.x();
  values_[6] = error.y();
}

}  // namespace freefloat
