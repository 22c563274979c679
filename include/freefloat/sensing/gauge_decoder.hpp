#pragma once
// The gauge path, control side: remove the tared bias voltages and apply the calibration
// matrix (III.48-III.49).
#include <span>

#include "freefloat/sensing/gauge_calibration.hpp"

namespace freefloat {

/// Holds the control station's copy of the calibration and its estimate v̂0 of the unloaded
/// voltages. Until tared, v̂0 = 0 (the readings then carry C v0 as an offset).
class GaugeDecoder {
 public:
  explicit GaugeDecoder(const GaugeCalibration& calibration);

  /// v̂0 = the mean voltage over unloaded samples, measured elsewhere.
  void tare(const Vector6& mean_unloaded_voltage);

  /// v̂0 = the mean of these unloaded samples. Throws std::invalid_argument if empty.
  void tare(std::span<const Vector6> unloaded_samples);

  /// ᵉξ = C (v − v̂0) (III.48, III.49), ATI order, N and N·m.
  [[nodiscard]] Vector6 wrench(const Vector6& voltages) const;

  [[nodiscard]] const Vector6& unloadedEstimate() const { return unloaded_estimate_; }
  [[nodiscard]] const GaugeCalibration& calibration() const { return calibration_; }

 private:
  GaugeCalibration calibration_;
  Vector6 unloaded_estimate_ = Vector6::Zero();
};

}  // namespace freefloat
