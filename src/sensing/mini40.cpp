#include "freefloat/sensing/mini40.hpp"

namespace freefloat {

Vector6 toVector6(const std::array<double, 6>& a) {
  Vector6 v;
  v << a[0], a[1], a[2], a[3], a[4], a[5];
  return v;
}

WrenchImperfections typicalWrenchImperfections(const ForceTorqueRating& rating) {
  WrenchImperfections imp;
  imp.channels.noise_sigma = toVector6(rating.resolution);  // σ ≈ 1 count (EST, docs/sensing.md)
  imp.channels.resolution = toVector6(rating.resolution);
  imp.channels.saturation = toVector6(rating.range);
  return imp;
}

GaugeImperfections typicalGaugeImperfections() {
  GaugeImperfections imp;
  imp.channels.noise_sigma.setConstant(kMini40GaugeNoiseVolts);
  imp.channels.resolution.setConstant(kDaqAdcStepVolts);
  imp.channels.saturation.setConstant(kMini40OutputRangeVolts);
  return imp;
}

}  // namespace freefloat
