#include "freefloat/sensing/gauge_calibration.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "freefloat/sensing/mini40.hpp"

namespace freefloat {

CalibrationMatrixCheck checkCalibrationMatrix(const Matrix6& matrix) {
  CalibrationMatrixCheck check;
  check.finite = matrix.allFinite();
  if (!check.finite) {
    check.condition_number = std::numeric_limits<double>::infinity();
    check.problem = "calibration matrix has a non-finite entry";
    return check;
  }
  const Vector6 s = Eigen::JacobiSVD<Matrix6>(matrix).singularValues();
  check.condition_number = s[5] > 0.0 ? s[0] / s[5] : std::numeric_limits<double>::infinity();
  check.invertible = check.condition_number < kMaxCalibrationCondition;
  if (!check.invertible)
    check.problem = "calibration matrix is singular or nearly so: condition number " +
                    std::to_string(check.condition_number) + ", expected < " +
                    std::to_string(kMaxCalibrationCondition);
  return check;
}

Matrix6 ft7928GaugeMatrix() {
  // frenchjam/DexSourceCode:FT7928.cal (Mini40, SI-40-2, 9/12/2007): <Axis> `values` rows.
  Matrix6 values;
  values << -0.25250, -0.98695, -0.39376, -72.07557, 2.08778, 69.61770,  //
      1.58288, 81.49472, -2.42521, -42.18415, -0.86529, -39.33795,       //
      -41.58092, 1.59780, -43.49871, 1.40716, -41.42857, 0.54901,        //
      0.09293, 0.15220, -74.60757, 1.39744, 75.29368, -0.42615,          //
      84.92873, -2.91008, -44.40764, 1.44533, -42.34695, -0.05572,       //
      -0.01737, 40.72244, 0.81815, 39.87583, 1.44457, 38.73269;
  // The same file's `scale` per axis: ATI's library divides each row by it to get N/V, N·m/V.
  Vector6 scale;
  scale << 6.10060103362181, 6.10060103362181, 2.09459278308425, 261.233947464091, 261.233947464091,
      249.766888041799;
  return scale.cwiseInverse().asDiagonal() * values;
}

Vector3 ft7928BasicTransformOffset() { return {0.0, 0.0, 0.0053594}; }

Matrix6 wrenchShiftMatrix(const Vector3& d) {
  Matrix6 T = Matrix6::Identity();
  T.block<3, 3>(3, 0) = -skew(d);  // moment about the new point: T − d × F
  return T;
}

GaugeCalibration::GaugeCalibration(const Matrix6& matrix, const Vector6& unloaded_voltage,
                                   const Vector6& rated_range, double output_range_volts)
    : matrix_(matrix),
      unloaded_voltage_(unloaded_voltage),
      rated_range_(rated_range),
      output_range_volts_(output_range_volts) {
  const CalibrationMatrixCheck check = checkCalibrationMatrix(matrix);
  if (!check.problem.empty()) throw std::invalid_argument("GaugeCalibration: " + check.problem);
  if (!unloaded_voltage.allFinite())
    throw std::invalid_argument("GaugeCalibration: unloaded voltage not finite");
  if (!rated_range.allFinite() || (rated_range.array() < 0.0).any())
    throw std::invalid_argument("GaugeCalibration: rated range must be finite and >= 0");
  if (!std::isfinite(output_range_volts) || output_range_volts < 0.0)
    throw std::invalid_argument("GaugeCalibration: output range must be finite and >= 0");
  condition_number_ = check.condition_number;
  inverse_ = matrix.fullPivLu().inverse();  // once, so voltages() is a product per sample
}

GaugeCalibration GaugeCalibration::mini40() {
  Vector6 unloaded;  // EST: offsets of a few hundred mV, typical of a bridge never zeroed in hardware
  unloaded << 0.12, -0.31, 0.05, 0.22, -0.18, 0.09;
  return {wrenchShiftMatrix(ft7928BasicTransformOffset()) * ft7928GaugeMatrix(), unloaded,
          toVector6(kMini40SI40_2.range), kMini40OutputRangeVolts};
}

Vector6 GaugeCalibration::voltages(const Vector6& wrench) const {
  return inverse_ * wrench + unloaded_voltage_;  // III.49 inverted, III.48
}

Vector6 GaugeCalibration::wrench(const Vector6& voltages, const Vector6& unloaded_estimate) const {
  return matrix_ * (voltages - unloaded_estimate);  // III.48, III.49
}

}  // namespace freefloat
