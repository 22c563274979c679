#include "freefloat/integrate/dormand_prince.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace freefloat {

namespace {
// Dormand-Prince 5(4) tableau (Hairer, Nørsett, Wanner, Table II.5.2); b = a7j (FSAL).
constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                 a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                 a65 = -5103.0 / 18656.0;
constexpr double a71 = 35.0 / 384.0, a73 = 500.0 / 1113.0, a74 = 125.0 / 192.0, a75 = -2187.0 / 6784.0,
                 a76 = 11.0 / 84.0;
// b − b̂: the fifth- minus the fourth-order weights, the local error estimate.
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                 e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
}  // namespace

DormandPrince5::DormandPrince5(const IntegratorOptions& options) : Integrator(options) {
  std::ostringstream os;
  if (!(options.rtol >= 0.0) || !(options.atol >= 0.0) || options.rtol + options.atol <= 0.0)
    os << "dopri5: expected rtol >= 0 and atol >= 0, not both 0, got rtol = " << options.rtol
       << ", atol = " << options.atol;
  else if (!(options.hmin >= 0.0) || !(options.hmax > options.hmin))
    os << "dopri5: expected 0 <= hmin < hmax, got hmin = " << options.hmin << " s, hmax = " << options.hmax
       << " s";
  if (!os.str().empty()) throw std::invalid_argument(os.str());
}

void DormandPrince5::reset() {
  h_ = 0.0;
  err_old_ = 1e-4;
}

void DormandPrince5::resize(int nq, int nv) {
  const int n = nq + nv;
  for (VectorX* k : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &xs_, &x_new_, &err_}) k->resize(n);
  reset();  // a new system: its step size is not this one's
}

double DormandPrince5::errorNorm(const VectorX& e, const VectorX& a, const VectorX& b) const {
  const double sum =
      (e.array() / (options_.atol + options_.rtol * a.array().abs().max(b.array().abs()))).square().sum();
  return std::sqrt(sum / static_cast<double>(e.size()));
}

double DormandPrince5::initialStep(SecondOrderSystem& system, double t0, const VectorX& x, double span) {
  // Hairer's HINIT: a step whose explicit Euler error would meet the tolerance, then
  // refined by a second-derivative estimate from one more function evaluation.
  const double d0 = errorNorm(x, x, x), d1 = errorNorm(k1_, x, x);
  double h0 = (d0 < 1e-10 || d1 < 1e-10) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min({h0, options_.hmax, span});
  xs_ = x + h0 * k1_;
  rate(system, t0 + h0, xs_, k2_);
  err_ = (k2_ - k1_) / h0;
  const double d2 = errorNorm(err_, x, x);
  const double dmax = std::max(d1, d2);
  const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 0.2);
  return std::min({100.0 * h0, h1, options_.hmax});
}

void DormandPrince5::integrate(SecondOrderSystem& system, double t0, double t1, VectorX& x) {
  const Model& model = system.model();
  // The inputs the system holds may have changed since the last call: no FSAL across calls.
  rate(system, t0, x, k1_);
  if (const int bad = firstNonFinite(k1_); bad >= 0) {
    std::ostringstream os;
    os << "dopri5: the rate of " << coordinateName(model, bad) << " is non-finite at t = " << t0 << " s";
    throw IntegrationError(os.str(), t0, bad);
  }
  if (h_ <= 0.0) h_ = options_.step > 0.0 ? options_.step : initialStep(system, t0, x, t1 - t0);
  const double expo = 0.2 - 0.75 * kBeta;  // PI controller (Hairer's DOPRI5)
  double t = t0;
  bool last_rejected = false;
  int bad = -1;  // first non-finite coordinate of the last failed try, for the error message
  while (t < t1) {
    const double h_proposed = std::min(h_, options_.hmax);
    const bool last = t + 1.01 * h_proposed >= t1;  // reach t1 without leaving a sliver
    const double h = last ? t1 - t : h_proposed;
    if (h_proposed < options_.hmin || t + h == t) {
      std::ostringstream os;
      os << "dopri5: step size " << h_proposed << " s fell below hmin = " << options_.hmin
         << " s at t = " << t << " s";
      if (bad >= 0) os << " (non-finite " << coordinateName(model, bad) << ")";
      throw IntegrationError(os.str(), t, bad);
    }
    xs_ = x + (h * a21) * k1_;
    rate(system, t + c2 * h, xs_, k2_);
    xs_ = x + h * (a31 * k1_ + a32 * k2_);
    rate(system, t + c3 * h, xs_, k3_);
    xs_ = x + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    rate(system, t + c4 * h, xs_, k4_);
    xs_ = x + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    rate(system, t + c5 * h, xs_, k5_);
    xs_ = x + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    rate(system, t + h, xs_, k6_);
    x_new_ = x + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
    project(model, x_new_);  // before k7, so that k7 is f at the state kept (FSAL stays exact)
    const double t_new = last ? t1 : t + h;
    rate(system, t_new, x_new_, k7_);
    err_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const double err = errorNorm(err_, x, x_new_);

    if (!std::isfinite(err)) {  // a stage left the domain: shrink as much as allowed and retry
      bad = firstNonFinite(x_new_) >= 0 ? firstNonFinite(x_new_) : firstNonFinite(err_);
      ++stats_.rejected_steps;
      h_ = kMaxShrink * h;
      last_rejected = true;
      continue;
    }
    const double fac11 = std::pow(err, expo);
    if (err <= 1.0) {
      double fac = fac11 / std::pow(err_old_, kBeta);
      fac = std::clamp(fac / kSafety, 1.0 / kMaxGrowth, 1.0 / kMaxShrink);
      double h_new = h / fac;
      if (last_rejected) h_new = std::min(h_new, h);            // no growth right after a rejection
      if (h < h_proposed) h_new = std::max(h_new, h_proposed);  // a step cut to reach t1 says little
      err_old_ = std::max(err, 1e-4);
      h_ = std::min(h_new, options_.hmax);
      x.swap(x_new_);
      k1_.swap(k7_);
      t = t_new;
      ++stats_.steps;
      last_rejected = false;
      bad = -1;
      checkFinite(model, t, x);
    } else {
      h_ = h / std::min(1.0 / kMaxShrink, fac11 / kSafety);
      ++stats_.rejected_steps;
      last_rejected = true;
    }
  }
}

}  // namespace freefloat
