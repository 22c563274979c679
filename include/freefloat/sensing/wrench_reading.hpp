#pragma once
// The reading of a six-axis force-torque sensor: ATI's channel order [Fx Fy Fz Tx Ty Tz]
// (III.49), N and N·m in the sensor frame, and the planar controller's selection (III.50).
#include <Eigen/Core>

#include "freefloat/spatial/force.hpp"
#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

/// Index of each channel in a reading, in ATI order.
enum WrenchChannel : int { kFx = 0, kFy = 1, kFz = 2, kTx = 3, kTy = 4, kTz = 5 };

using Matrix36 = Eigen::Matrix<double, 3, 6>;

/// A spatial force [n; f] (the engine's order) as a reading [f; n] (ATI order).
Vector6 atiWrench(const Force& f);

/// A reading [f; n] (ATI order) as a spatial force [n; f] about the sensor frame's origin.
Force forceFromAtiWrench(const Vector6& reading);

/// The selection of III.50: χ = S ξ with rows picking Fx, Fy and Tz.
Matrix36 planarSelectionMatrix();

/// χ = [Fx Fy Tz] of a reading, the three axes the planar FF controller closes on (III.50).
Vector3 planarWrench(const Vector6& reading);

}  // namespace freefloat
