#pragma once
// Mimic joints (URDF <mimic>): a follower moves as q_f = m q_L + c with its leader and has no
// coordinate of its own. The model's q, v are the independent coordinates; its independent
// tree (Model::independentModel) has one for every joint, v_full = G v. docs/mimic.md.
#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// The independent tree's configuration (independentModel().nq()) from the model's q.
void expandConfiguration(const Model& model, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> q_full);

/// The independent tree's velocity G v (or acceleration G a, the map being constant).
void expandVelocity(const Model& model, const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> v_full);

/// Gᵀ τ_full: the generalised force on the model's coordinates of forces on the independent
/// tree's (virtual work: a follower's τ reaches its leader times the multiplier).
void projectForce(const Model& model, const Eigen::Ref<const VectorX>& tau_full, Eigen::Ref<VectorX> tau);

/// G itself (independentModel().nv() × nv), dense: the identity for a model without mimic.
[[nodiscard]] MatrixX mimicVelocityMap(const Model& model);

/// The limits of joint `joint` with its followers' folded in: each follower's position range
/// through q_L = (q_f − c)/m and velocity limit through |q̇_L| <= v_max,f / |m|. Efforts
/// are the joint's own (a follower carries no drive). The joint's own limits without followers.
[[nodiscard]] JointLimits coupledLimits(const Model& model, int joint);

}  // namespace freefloat
