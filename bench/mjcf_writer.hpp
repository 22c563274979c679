#pragma once
// A freefloat Model written as MuJoCo MJCF text, so that MuJoCo simulates the same tree.
#include <string>

#include "freefloat/multibody/model.hpp"

namespace freefloat::bench {

/// MJCF for `model`, body i of the Model becoming MuJoCo body i (same depth-first order, so
/// qpos/qvel addresses match freefloat's idx_q/idx_v). Per body: pos/quat = the joint
/// placement X_PJ, an explicit <inertial> (no geoms, nothing inferred), and its joint:
/// revolute → hinge, prismatic → slide, free-flyer → <freejoint/>, planar → slide x, slide y,
/// hinge z (MuJoCo applies a body's joints in order, which is freefloat's "translate in the
/// parent frame, then rotate"). Compliance → stiffness/springref, viscous friction and
/// compliance damping → damping, armature + N²·J_m → armature: MuJoCo has no rotor model, so
/// the rotor's gyroscopic and ancestor-coupling terms are lost. Coulomb friction and limits
/// are left out: MuJoCo makes constraints of them, and constraints and contacts are disabled.
/// Throws std::invalid_argument for a free-flyer below the root (MuJoCo allows none).
std::string writeMjcf(const Model& model);

}  // namespace freefloat::bench
