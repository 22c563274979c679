#pragma once
// Angles read off a rotation (atan2, Euler angles) jump by 2π where they cross ±π; a metric of
// their errors over time needs them continuous. Both campaigns' recorders unwrap with this.
#include <cmath>
#include <numbers>

namespace freefloat {

/// `angle` plus the multiple of 2π that puts it nearest `previous` (the last unwrapped value):
/// continuous as long as the angle moves less than π between two samples.
inline double unwrapped(double previous, double angle) {
  return previous + std::remainder(angle - previous, 2.0 * std::numbers::pi);
}

}  // namespace freefloat
