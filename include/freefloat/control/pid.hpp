#pragma once
// One discrete PID channel as the force-feedback law (III.35) and the centre-of-mass
// regulator use it: integral with anti-windup, derivative through a first-order filter.
namespace freefloat {

struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
  /// Time constant of the derivative's low-pass filter, s (0: a raw difference).
  double derivative_filter = 0.0;
};

class Pid {
 public:
  /// Output limited to [min, max]: the saturation the loop applies downstream, so that the
  /// integral stops winding up against it. Throws std::invalid_argument for period ≤ 0,
  /// negative gains or min > max.
  Pid(PidGains gains, double period, double min, double max);

  /// u_k = kp e_k + I_k + D_k, clamped. I integrates by backward Euler, except while the
  /// output saturates and e pushes further into the limit (conditional integration). D is
  /// kd ė through 1/(T_f s + 1), discretised by backward Euler; no kick on the first call.
  double update(double error);
  void reset();

  [[nodiscard]] double integral() const { return integral_; }
  [[nodiscard]] double derivative() const { return derivative_; }
  [[nodiscard]] const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  double period_, min_, max_;
  double integral_ = 0.0, derivative_ = 0.0, previous_error_ = 0.0;
  bool first_ = true;
};

}  // namespace freefloat
