#pragma once
// Forward dynamics by the articulated-body algorithm (Featherstone §7.3), O(n), with the
// drives' rotors modelled exactly (not as armature): it agrees with RNEA and CRBA.
#include <span>

#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// q̈ = M⁻¹ (τ − n̂) under the model's gravity and optional external wrenches (nbodies, body
/// coordinates), written to data.qdd (nv) and returned. τ is the total generalised force:
/// add passiveJointForces() for springs and friction.
const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   std::span<const Force> external = {});

}  // namespace freefloat
