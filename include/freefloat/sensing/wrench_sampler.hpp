#pragma once
// The wrench path: a sensor whose control station receives N and N·m directly (as from
// an ATI Net F/T box). True wrench in, the reading a control station would see out.
#include <cstdint>

#include "freefloat/sensing/channel_chain.hpp"
#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

/// Imperfections of the wrench path, each off by default. `channels` is in N (Fx Fy Fz)
/// and N·m (Tx Ty Tz), ATI order.
struct WrenchImperfections {
  ChannelImperfections channels;
  /// Roll, pitch, yaw (rad) of the actual sensor frame relative to the nominal frame e,
  /// R = R_z(yaw) R_y(pitch) R_x(roll): the sensor reads F' = Rᵀ F, T' = Rᵀ T.
  Vector3 misalignment_rpy = Vector3::Zero();
};

/// Misalignment first, then the channel chain (ChannelImperfections gives its order).
class WrenchSampler {
 public:
  WrenchSampler(const WrenchImperfections& imperfections, std::uint64_t seed);

  /// The reading at sample time t (s) of the true wrench (ATI order, nominal frame e).
  Vector6 sample(double t, const Vector6& true_wrench);
  void reset() { chain_.reset(); }

  [[nodiscard]] const Matrix3& misalignment() const { return misalignment_; }
  [[nodiscard]] const WrenchImperfections& imperfections() const { return imperfections_; }

 private:
  WrenchImperfections imperfections_;
  Matrix3 misalignment_;
  ChannelChain chain_;
};

/// A wrench (ATI order) expressed in a frame rotated by R from its own: [Rᵀ F; Rᵀ T].
Vector6 rotateWrenchInto(const Matrix3& R, const Vector6& wrench);

}  // namespace freefloat
