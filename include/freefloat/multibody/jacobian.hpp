#pragma once
// Frame Jacobians (III.84-III.85): the map from q̇ to a frame's spatial velocity.
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// Where a Jacobian's rows are expressed. Rows are [angular (3); linear (3)], like Motion.
enum class ReferenceFrame {
  World,              ///< world axes, linear part of the body point at the world origin
  LocalWorldAligned,  ///< world axes, at the frame's origin: III.84's [J_O; J_P]
  Local,              ///< the frame's own axes, at its origin
};

/// The joints' motion axes in world coordinates, data.J (6 × nv), for configuration q.
const Matrix6X& computeJointJacobians(const Model& model, Data& data, ConstVectorRef q);

/// The Jacobian (6 × nv) of frame `frame` (Model::frames() index). Needs data.J and
/// data.X_world from computeJointJacobians (or crba) at the same q.
void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference,
                   Eigen::Ref<Matrix6X> J);

/// The pose of a frame in the world, after forwardKinematics.
inline Transform framePlacement(const Model& model, const Data& data, int frame) {
  const Frame& f = model.frames()[static_cast<std::size_t>(frame)];
  return data.X_world[f.body] * f.placement;
}

}  // namespace freefloat
