#include "freefloat/control/reference_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace freefloat {

int ReferenceTrajectory::sampleAt(double t) const {
  // Ticks are counted (t = k T), so rounding finds k exactly.
  const long k = std::lround(t / period);
  return static_cast<int>(std::clamp<long>(k, 0, samples() - 1));
}

}  // namespace freefloat
