#pragma once
// Position encoders: a reading quantised to whole counts, rotary (rad) or linear (m), with
// the counts taken on the motor side of a gear where the encoder sits there.
#include <cstdint>

namespace freefloat {

/// counts = round((q + offset) · k), reading = counts / k, with k counts per unit of the
/// joint coordinate q (rad or m). The reading is within half a count of q + offset.
class Encoder {
 public:
  /// Throws std::invalid_argument unless counts_per_unit > 0 and both values are finite.
  Encoder(double counts_per_unit, double offset = 0.0);

  /// Whole counts at joint position q. Throws std::domain_error if q is not finite or the
  /// count does not fit an int64.
  [[nodiscard]] std::int64_t counts(double q) const;
  /// The joint position a count stands for, offset included: counts / k.
  [[nodiscard]] double position(std::int64_t counts) const;
  /// position(counts(q)).
  [[nodiscard]] double reading(double q) const { return position(counts(q)); }

  [[nodiscard]] double countsPerUnit() const { return counts_per_unit_; }
  [[nodiscard]] double resolution() const { return 1.0 / counts_per_unit_; }
  [[nodiscard]] double offset() const { return offset_; }

 private:
  double counts_per_unit_;
  double offset_;
};

/// Counts per revolution of the ROBOTIS MX-28AT(2.0)'s AS5045 absolute encoder, on the
/// output shaft (12 bits, 0.088°: ROBOTIS e-Manual, MX-28AT(2.0); docs/sensing.md).
inline constexpr double kMx28CountsPerRevolution = 4096.0;
/// Lines per revolution of the quadrature encoder on the RE 65 axes' motors: EST.
inline constexpr double kRe65EncoderLines = 500.0;
/// Edges per line a quadrature decoder counts (both edges of channels A and B).
inline constexpr double kQuadratureEdgesPerLine = 4.0;

/// A rotary encoder of counts_per_revolution on a shaft that turns gear_ratio times per joint
/// revolution (1 for an encoder on the joint): k = counts_per_revolution · gear_ratio / 2π per rad.
Encoder rotaryEncoder(double counts_per_revolution, double gear_ratio = 1.0, double offset_rad = 0.0);

/// A linear encoder: k counts per metre.
Encoder linearEncoder(double counts_per_metre, double offset_m = 0.0);

/// An encoder on the motor of a lead-screw axis: gear_ratio motor turns per screw turn,
/// lead_m metres per screw turn, so k = counts_per_revolution · gear_ratio / lead_m per metre.
Encoder leadScrewEncoder(double counts_per_revolution, double gear_ratio, double lead_m,
                         double offset_m = 0.0);

/// The MX-28AT's 4096 counts per output revolution (docs/sensing.md).
Encoder mx28Encoder(double offset_rad = 0.0);

/// The RE 65 motor's quadrature encoder, kRe65EncoderLines × 4 = 2000 counts per motor
/// revolution (EST), read at the joint through a gear of gear_ratio : 1.
Encoder re65JointEncoder(double gear_ratio, double offset_rad = 0.0);

}  // namespace freefloat
