#pragma once
// The gauge path, hardware side: a true wrench becomes the six strain-gauge voltages a data
// acquisition card would sample (the thesis's testbed, III.48-III.49).
#include <cstdint>

#include "freefloat/sensing/channel_chain.hpp"
#include "freefloat/sensing/gauge_calibration.hpp"

namespace freefloat {

/// Imperfections of the gauge path, each off by default. `channels` is in volts: noise σ (V),
/// bias (V), drift (V/s), saturation (V, the amplifier's output range), ADC resolution (V).
struct GaugeImperfections {
  ChannelImperfections channels;
  /// Roll, pitch, yaw (rad) of the actual sensor frame relative to e, as in WrenchImperfections.
  Vector3 misalignment_rpy = Vector3::Zero();
};

/// Misalignment, then v = C⁻¹ w' + v0, then the channel chain on the voltages.
class GaugeSampler {
 public:
  GaugeSampler(const GaugeCalibration& calibration, const GaugeImperfections& imperfections,
               std::uint64_t seed);

  /// The gauge voltages at sample time t (s) under the true wrench (ATI order, frame e).
  Vector6 sample(double t, const Vector6& true_wrench);
  void reset() { chain_.reset(); }

  [[nodiscard]] const GaugeCalibration& calibration() const { return calibration_; }
  [[nodiscard]] const Matrix3& misalignment() const { return misalignment_; }

 private:
  GaugeCalibration calibration_;
  Matrix3 misalignment_;
  ChannelChain chain_;
};

}  // namespace freefloat
