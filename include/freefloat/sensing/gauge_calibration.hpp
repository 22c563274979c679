#pragma once
// The calibration of a strain-gauge force-torque sensor: the 6×6 matrix C that turns
// unbiased gauge voltages into a wrench (III.48-III.49), and the sensor's unloaded voltages.
#include <string>

#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

/// What checkCalibrationMatrix found. `problem` is empty when the matrix is usable.
struct CalibrationMatrixCheck {
  bool finite = false;
  bool invertible = false;
  double condition_number = 0.0;  ///< σ_max / σ_min of the SVD; +∞ if singular
  std::string problem;
};

/// A matrix is invertible here if its condition number is below this bound.
inline constexpr double kMaxCalibrationCondition = 1e12;

/// Checks a user's calibration matrix: every entry finite, condition number below
/// kMaxCalibrationCondition.
CalibrationMatrixCheck checkCalibrationMatrix(const Matrix6& matrix);

/// The gauge matrix of ATI Mini40 serial FT7928, calibration SI-40-2 (frenchjam/DexSourceCode:
/// FT7928.cal): each <Axis> row of `values` divided by its `scale`, as ATI's DAQ F/T C library
/// does, in N/V and N·m/V, before the file's BasicTransform. Rows Fx..Tz, columns gauges 0..5.
Matrix6 ft7928GaugeMatrix();

/// FT7928.cal's BasicTransform: Dz = 0.0053594 m, no rotation.
Vector3 ft7928BasicTransformOffset();

/// ATI's tool transform for a displacement d and no rotation: [F; T] ↦ [F; T − d × F], the
/// same wrench about the point d from the original one (ATI DAQ F/T C library's TTM).
Matrix6 wrenchShiftMatrix(const Vector3& d);

/// C, its inverse (computed once), the unloaded gauge voltages v0 of the physical sensor,
/// the rated range of each axis and the output range of the gauge amplifiers.
class GaugeCalibration {
 public:
  /// Throws std::invalid_argument with checkCalibrationMatrix's finding if C is unusable,
  /// or if a voltage, range or the output range is not finite or a range is negative.
  GaugeCalibration(const Matrix6& matrix, const Vector6& unloaded_voltage, const Vector6& rated_range,
                   double output_range_volts);

  /// ATI Mini40 FT7928 (SI-40-2): C = wrenchShiftMatrix(Dz) · ft7928GaugeMatrix(), the
  /// working matrix ATI's library computes; rated range 40, 40, 120 N, 2, 2, 2 N·m; output
  /// range 10 V. The unloaded voltages are EST (docs/sensing.md).
  static GaugeCalibration mini40();

  /// v = C⁻¹ w + v0: the gauge voltages the sensor puts out under the wrench w (III.49 inverted).
  [[nodiscard]] Vector6 voltages(const Vector6& wrench) const;

  /// w = C (v − v̂0): III.48 then III.49, with the control side's estimate v̂0 of v0.
  [[nodiscard]] Vector6 wrench(const Vector6& voltages, const Vector6& unloaded_estimate) const;

  [[nodiscard]] const Matrix6& matrix() const { return matrix_; }
  [[nodiscard]] const Matrix6& inverse() const { return inverse_; }
  [[nodiscard]] const Vector6& unloadedVoltage() const { return unloaded_voltage_; }
  [[nodiscard]] const Vector6& ratedRange() const { return rated_range_; }
  [[nodiscard]] double outputRangeVolts() const { return output_range_volts_; }
  [[nodiscard]] double conditionNumber() const { return condition_number_; }

 private:
  Matrix6 matrix_;
  Matrix6 inverse_;
  Vector6 unloaded_voltage_;
  Vector6 rated_range_;
  double output_range_volts_;
  double condition_number_;
};

}  // namespace freefloat
