#include "freefloat/experiment/distribution.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace freefloat {

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double normalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("normalQuantile: p must be in (0, 1)");
  // Acklam's rational approximations (relative error 1.2e-9) in the centre and the tails.
  static constexpr std::array<double, 6> a{-3.969683028665376e+01, 2.209460984245205e+02,
                                           -2.759285104469687e+02, 1.383577518672690e+02,
                                           -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr std::array<double, 5> b{-5.447609879822406e+01, 1.615858368580409e+02,
                                           -1.556989798598866e+02, 6.680131188771972e+01,
                                           -1.328068155288572e+01};
  static constexpr std::array<double, 6> c{-7.784894002430293e-03, -3.223964580411365e-01,
                                           -2.400758277161838e+00, -2.549732539343734e+00,
                                           4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr std::array<double, 4> d{7.784695709041462e-03, 3.224671290700398e-01,
                                           2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  const auto tail = [&](double q) {
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  };
  double x = 0.0;
  if (p < p_low) {
    x = tail(std::sqrt(-2.0 * std::log(p)));
  } else if (p > 1.0 - p_low) {
    x = -tail(std::sqrt(-2.0 * std::log1p(-p)));
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  // One Halley step on Φ(x) = p: the cubic convergence takes 1e-9 to rounding. Above the
  // median Φ(x) − p is taken as (1 − p) − (1 − Φ(x)), which erfc gives without cancellation.
  const double e = p > 0.5 ? (1.0 - p) - 0.5 * std::erfc(x / std::numbers::sqrt2) : normalCdf(x) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double studentQuantile(double p, double dof) {
  if (!(dof >= 1.0)) throw std::invalid_argument("studentQuantile: needs at least one degree of freedom");
  const double z = normalQuantile(p), z2 = z * z, n = dof;
  const double g1 = (z2 + 1.0) * z / 4.0;
  const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
  const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
  const double g4 = ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) * z / 92160.0;
  return z + g1 / n + g2 / (n * n) + g3 / (n * n * n) + g4 / (n * n * n * n);
}

namespace {

// The untruncated CDF and its inverse, in the variable whose distribution is standard normal or
// uniform: x for normal and uniform, ln x for the log-normal.
double standardCdf(const Distribution& d, double x) {
  switch (d.kind) {
    case Distribution::Kind::Normal:
      return normalCdf((x - d.a) / d.b);
    case Distribution::Kind::Uniform:
      return std::clamp((x - d.a) / (d.b - d.a), 0.0, 1.0);
    case Distribution::Kind::LogNormal:
      return x <= 0.0 ? 0.0 : normalCdf((std::log(x) - std::log(d.a)) / d.b);
  }
  return 0.0;
}

double standardQuantile(const Distribution& d, double u) {
  switch (d.kind) {
    case Distribution::Kind::Normal:
      return d.a + d.b * normalQuantile(u);
    case Distribution::Kind::Uniform:
      return d.a + (d.b - d.a) * u;
    case Distribution::Kind::LogNormal:
      return d.a * std::exp(d.b * normalQuantile(u));
  }
  return 0.0;
}

}  // namespace

double Distribution::quantile(double u) const {
  const double lo = std::isfinite(lower) ? standardCdf(*this, lower) : 0.0;
  const double hi = std::isfinite(upper) ? standardCdf(*this, upper) : 1.0;
  // Inside the truncation's CDF range, never on its ends (the quantile of 0 or 1 is infinite).
  const double p = lo + (hi - lo) * u;
  return std::clamp(standardQuantile(*this, std::clamp(p, 1e-300, 1.0 - 1e-16)), lower, upper);
}

double Distribution::mass() const {
  const double lo = std::isfinite(lower) ? standardCdf(*this, lower) : 0.0;
  const double hi = std::isfinite(upper) ? standardCdf(*this, upper) : 1.0;
  return hi - lo;
}

std::string Distribution::describe() const {
  std::ostringstream s;
  switch (kind) {
    case Kind::Normal:
      s << "normal(mean " << a << ", std " << b << ")";
      break;
    case Kind::Uniform:
      s << "uniform(" << a << ", " << b << ")";
      break;
    case Kind::LogNormal:
      s << "lognormal(median " << a << ", sigma " << b << ")";
      break;
  }
  if (std::isfinite(lower) || std::isfinite(upper)) s << " in [" << lower << ", " << upper << "]";
  return s.str();
}

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27U)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31U);
}

std::uint64_t nameHash(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char ch : name) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001b3ULL;
  return h;
}

std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t run, std::uint64_t stream) {
  return mix64(mix64(mix64(seed) ^ run) ^ stream);
}

double uniformOpen(std::uint64_t stream_seed) {
  return (static_cast<double>(mix64(stream_seed) >> 11U) + 0.5) * 0x1.0p-53;
}

}  // namespace freefloat
