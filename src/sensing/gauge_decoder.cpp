#include "freefloat/sensing/gauge_decoder.hpp"

#include <stdexcept>

namespace freefloat {

GaugeDecoder::GaugeDecoder(const GaugeCalibration& calibration) : calibration_(calibration) {}

void GaugeDecoder::tare(const Vector6& mean_unloaded_voltage) {
  if (!mean_unloaded_voltage.allFinite())
    throw std::invalid_argument("GaugeDecoder::tare: voltage not finite");
  unloaded_estimate_ = mean_unloaded_voltage;
}

void GaugeDecoder::tare(std::span<const Vector6> unloaded_samples) {
  if (unloaded_samples.empty()) throw std::invalid_argument("GaugeDecoder::tare: no unloaded samples");
  Vector6 sum = Vector6::Zero();
  for (const Vector6& v : unloaded_samples) sum += v;
  tare(Vector6(sum / static_cast<double>(unloaded_samples.size())));
}

Vector6 GaugeDecoder::wrench(const Vector6& voltages) const {
  return calibration_.wrench(voltages, unloaded_estimate_);  // III.48, III.49
}

}  // namespace freefloat
