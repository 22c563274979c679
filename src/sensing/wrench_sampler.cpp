#include "freefloat/sensing/wrench_sampler.hpp"

#include <cmath>
#include <stdexcept>

#include "freefloat/spatial/transform.hpp"

namespace freefloat {

Vector6 rotateWrenchInto(const Matrix3& R, const Vector6& wrench) {
  Vector6 out;
  out.head<3>() = R.transpose() * wrench.head<3>();
  out.tail<3>() = R.transpose() * wrench.tail<3>();
  return out;
}

WrenchSampler::WrenchSampler(const WrenchImperfections& imperfections, std::uint64_t seed)
    : imperfections_(imperfections),
      misalignment_(rpyRotation(imperfections.misalignment_rpy.x(), imperfections.misalignment_rpy.y(),
                                imperfections.misalignment_rpy.z())),
      chain_(imperfections.channels, seed) {
  if (!imperfections.misalignment_rpy.allFinite())
    throw std::invalid_argument("WrenchImperfections: misalignment_rpy must be finite");
}

Vector6 WrenchSampler::sample(double t, const Vector6& true_wrench) {
  return chain_.process(t, rotateWrenchInto(misalignment_, true_wrench));
}

}  // namespace freefloat
