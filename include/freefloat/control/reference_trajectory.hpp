#pragma once
// A reference trajectory for HIL tracking (III.31): q_D, q̇_D, q̈_D of named coordinates,
// sampled at the control ticks t_k = k T of a free-floating run of a model of the SR.
#include <string>
#include <vector>

#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

struct ReferenceTrajectory {
  double period = 1e-3;                  ///< s between samples
  std::vector<std::string> coordinates;  ///< the testbed joints they are targets for
  MatrixX q, v, a;                       ///< (samples × coordinates)

  [[nodiscard]] int samples() const { return static_cast<int>(q.rows()); }
  /// The sample at or before t (the reference is held past its last sample).
  [[nodiscard]] int sampleAt(double t) const;
};

}  // namespace freefloat
