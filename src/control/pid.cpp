#include "freefloat/control/pid.hpp"

#include <algorithm>
#include <stdexcept>

namespace freefloat {

Pid::Pid(PidGains gains, double period, double min, double max)
    : gains_(gains), period_(period), min_(min), max_(max) {
  if (!(period > 0.0)) throw std::invalid_argument("PID: the period must be > 0");
  if (gains.kp < 0.0 || gains.ki < 0.0 || gains.kd < 0.0 || gains.derivative_filter < 0.0)
    throw std::invalid_argument("PID: gains and the derivative filter must be >= 0");
  if (min > max) throw std::invalid_argument("PID: output min > max");
}

double Pid::update(double error) {
  if (first_) {
    previous_error_ = error;
    first_ = false;
  }
  const double T = period_, Tf = gains_.derivative_filter;
  derivative_ = (Tf * derivative_ + gains_.kd * (error - previous_error_)) / (Tf + T);
  previous_error_ = error;
  const double candidate = integral_ + gains_.ki * error * T;
  const double u = gains_.kp * error + candidate + derivative_;
  // Integrate unless the output is saturated and the error would push it further in.
  if ((u < max_ || error < 0.0) && (u > min_ || error > 0.0)) integral_ = candidate;
  return std::clamp(gains_.kp * error + integral_ + derivative_, min_, max_);
}

void Pid::reset() {
  integral_ = derivative_ = previous_error_ = 0.0;
  first_ = true;
}

}  // namespace freefloat
