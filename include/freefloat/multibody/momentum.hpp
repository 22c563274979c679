#pragma once
// Linear and angular momentum of the tree or of a subtree about any point (IV.1, IV.2).
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// Momentum in world coordinates: `linear` = Σ m ṙ_cm (IV.1 as corrected), `angular` about
/// `point` (IV.2). Bodies of the subtree rooted at `root` (0 = all) and the drive rotors
/// mounted on them are counted. Runs forwardKinematics(q, v).
Force momentum(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, int root = 0,
               const Vector3& point = Vector3::Zero());
/// The same from the placements and velocities a forwardKinematics at (q, v) left in data (no
/// kinematics run; not for a model with mimic joints).
Force momentum(const Model& model, const Data& data, ConstVectorRef v, int root = 0,
               const Vector3& point = Vector3::Zero());

}  // namespace freefloat
