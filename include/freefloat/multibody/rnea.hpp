#pragma once
// Recursive Newton-Euler inverse dynamics: the thesis's NE0 (III.53-III.61), with the
// drives' rotors (III.57, III.59), gravity, external wrenches and a given base motion.
#include <optional>
#include <span>

#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

struct RneaOptions {
  /// Gravity in world coordinates; the model's when unset. Zero for NE0's mass-matrix columns.
  std::optional<Vector3> gravity;
  /// External wrench on each body (nbodies), in body coordinates about the body origin.
  std::span<const Force> external;
  /// Motion of the world/root frame (body 0): NE0's base angular velocity and base angular and
  /// linear acceleration, for a tree whose root is carried by something moving.
  Motion base_velocity;
  Motion base_acceleration;
};

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) − Σ Jᵀ f_ext, written to data.tau (nv) and returned.
/// Joint friction and springs are not included (see passive_forces.hpp).
const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                    const RneaOptions& options = {});

/// n̂ = NE0(q, q̇, 0, g) (III.87), written to data.nle.
const VectorX& nonLinearEffects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// The generalised gravity vector g(q) = NE0(q, 0, 0, g) (III.75), written to data.g.
const VectorX& generalizedGravity(const Model& model, Data& data, ConstVectorRef q);

}  // namespace freefloat
