#include "freefloat/sensing/gauge_sampler.hpp"

#include <stdexcept>

#include "freefloat/sensing/wrench_sampler.hpp"
#include "freefloat/spatial/transform.hpp"

namespace freefloat {

GaugeSampler::GaugeSampler(const GaugeCalibration& calibration, const GaugeImperfections& imperfections,
                           std::uint64_t seed)
    : calibration_(calibration),
      misalignment_(rpyRotation(imperfections.misalignment_rpy.x(), imperfections.misalignment_rpy.y(),
                                imperfections.misalignment_rpy.z())),
      chain_(imperfections.channels, seed) {
  if (!imperfections.misalignment_rpy.allFinite())
    throw std::invalid_argument("GaugeImperfections: misalignment_rpy must be finite");
}

Vector6 GaugeSampler::sample(double t, const Vector6& true_wrench) {
  return chain_.process(t, calibration_.voltages(rotateWrenchInto(misalignment_, true_wrench)));
}

}  // namespace freefloat
