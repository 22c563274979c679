#pragma once
// Kinetic and potential energy of the tree.
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// ½ q̇ᵀ M q̇: bodies, drive rotors (spin about the joint axis at ω·a + N q̇) and armature.
/// Runs forwardKinematics(q, v).
double kineticEnergy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);
/// The same from the velocities a forwardKinematics at (q, v) left in data (no kinematics run;
/// not for a model with mimic joints).
double kineticEnergy(const Model& model, const Data& data, ConstVectorRef v);

/// −Σ m gᵀ r_cm plus the compliant joints' springs ½ k (q − q₀)². Runs forwardKinematics(q).
double potentialEnergy(const Model& model, Data& data, ConstVectorRef q);
/// The same from the placements a forwardKinematics at q left in data (no kinematics run; not
/// for a model with mimic joints).
double potentialEnergy(const Model& model, const Data& data, ConstVectorRef q);

}  // namespace freefloat
