#pragma once
// The configuration manifold: q ⊕ v dt (SE(3) exponential for a free-flyer), its inverse,
// normalisation and random samples.
#include <random>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// q_out = q ⊕ v·dt. Free-flyer: X ← X · exp(ξ dt), ξ = [v; ω] in the base frame.
void integrate(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v,
               double dt, Eigen::Ref<VectorX> q_out);

/// The velocity v with q0 ⊕ v = q1 (SE(3) logarithm for a free-flyer).
void difference(const Model& model, const Eigen::Ref<const VectorX>& q0, const Eigen::Ref<const VectorX>& q1,
                Eigen::Ref<VectorX> v_out);

/// q̇ (nq) from v (nv): ṗ = R v and q̇_quat = ½ q ⊗ (ω, 0) for a free-flyer, q̇ = v otherwise.
/// For integrating in the ambient coordinates (then `normalize`).
void configurationRate(const Model& model, const Eigen::Ref<const VectorX>& q,
                       const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> qdot);

/// Makes every free-flyer quaternion unit.
void normalize(const Model& model, Eigen::Ref<VectorX> q);

/// A random configuration: 1-DOF joints uniform in their limits (or [−π, π] / [−1, 1] m when
/// unlimited), planar and free-flyer positions in [−1, 1] m, orientations uniform.
VectorX randomConfiguration(const Model& model, std::mt19937& rng);

}  // namespace freefloat
