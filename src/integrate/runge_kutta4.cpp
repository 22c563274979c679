#include "freefloat/integrate/runge_kutta4.hpp"

#include <cmath>
#include <string>

namespace freefloat {

RungeKutta4::RungeKutta4(const IntegratorOptions& options) : FixedStepIntegrator(options) {
  if (!(options.step > 0.0) || !std::isfinite(options.step))
    throw std::invalid_argument("rk4: expected step > 0 s, got " + std::to_string(options.step));
}

void RungeKutta4::resize(int nq, int nv) {
  const int n = nq + nv;
  k1_.resize(n);
  k2_.resize(n);
  k3_.resize(n);
  k4_.resize(n);
  xs_.resize(n);
}

void RungeKutta4::step(SecondOrderSystem& system, double t, double h, VectorX& x) {
  rate(system, t, x, k1_);  // III.36
  xs_ = x + (0.5 * h) * k1_;
  rate(system, t + 0.5 * h, xs_, k2_);  // III.37
  xs_ = x + (0.5 * h) * k2_;
  rate(system, t + 0.5 * h, xs_, k3_);  // III.38
  xs_ = x + h * k3_;
  rate(system, t + h, xs_, k4_);                         // III.39
  x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);  // III.40
}

}  // namespace freefloat
