#pragma once
// The sign function of Coulomb friction (III.4), and its smoothed form.
#include <cmath>

namespace freefloat {

/// sgn(x) smoothed to tanh(x / width): a force that reverses over |x| ≲ width instead of
/// jumping, so that explicit integrators survive the stick. width = 0 gives sgn itself.
inline double coulombSign(double x, double width) {
  if (width > 0.0) {
    const double r = x / width;
    // tanh(r) rounds to ±1 in double precision beyond |r| ≈ 19.1: skip libm there.
    if (r > 19.5) return 1.0;
    if (r < -19.5) return -1.0;
    return std::tanh(r);
  }
  return static_cast<double>((x > 0.0) - (x < 0.0));
}

}  // namespace freefloat
