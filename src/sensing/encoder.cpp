#include "freefloat/sensing/encoder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace freefloat {

Encoder::Encoder(double counts_per_unit, double offset) : counts_per_unit_(counts_per_unit), offset_(offset) {
  if (!std::isfinite(counts_per_unit) || counts_per_unit <= 0.0)
    throw std::invalid_argument("Encoder: counts per unit = " + std::to_string(counts_per_unit) +
                                ", expected a finite value > 0");
  if (!std::isfinite(offset)) throw std::invalid_argument("Encoder: offset must be finite");
}

std::int64_t Encoder::counts(double q) const {
  const double c = std::round((q + offset_) * counts_per_unit_);
  // Refuse beyond ≈ 2^62 counts, safely inside int64 and beyond any real encoder.
  if (!std::isfinite(c) || std::abs(c) > 4.6e18)
    throw std::domain_error("Encoder: position " + std::to_string(q) + " gives no representable count");
  return static_cast<std::int64_t>(c);
}

double Encoder::position(std::int64_t counts) const { return static_cast<double>(counts) / counts_per_unit_; }

Encoder rotaryEncoder(double counts_per_revolution, double gear_ratio, double offset_rad) {
  if (!(gear_ratio > 0.0)) throw std::invalid_argument("rotaryEncoder: gear ratio must be > 0");
  return {counts_per_revolution * gear_ratio / (2.0 * std::numbers::pi), offset_rad};
}

Encoder linearEncoder(double counts_per_metre, double offset_m) { return {counts_per_metre, offset_m}; }

Encoder leadScrewEncoder(double counts_per_revolution, double gear_ratio, double lead_m, double offset_m) {
  if (!(gear_ratio > 0.0) || !(lead_m > 0.0))
    throw std::invalid_argument("leadScrewEncoder: gear ratio and lead must be > 0");
  return {counts_per_revolution * gear_ratio / lead_m, offset_m};
}

Encoder mx28Encoder(double offset_rad) { return rotaryEncoder(kMx28CountsPerRevolution, 1.0, offset_rad); }

Encoder re65JointEncoder(double gear_ratio, double offset_rad) {
  return rotaryEncoder(kRe65EncoderLines * kQuadratureEdgesPerLine, gear_ratio, offset_rad);
}

}  // namespace freefloat
