#pragma once
// Internal: how the algorithms take a model with mimic joints. They run on its independent
// tree, in the workspace data.independent, and project the results through v_full = G v:
// generalised forces by Gᵀ, the mass matrix by Gᵀ M G, Jacobians by J G (docs/mimic.md).
#include <span>

#include "freefloat/multibody/data.hpp"

namespace freefloat::detail {

/// Expands q into data.q_independent and returns the independent tree's workspace.
Data& expandConfiguration(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q);

/// The per-body results (placements, velocities, accelerations, forces): the bodies are the
/// same in both trees, so the caller's Data holds what the independent tree computed.
void copyBodies(const Data& from, Data& to);

/// M = Gᵀ M_full G.
void projectMatrix(const Model& model, const MatrixX& M_full, MatrixX& M);

/// J = J_full G, column by column.
void projectColumns(const Model& model, const Matrix6X& J_full, Eigen::Ref<Matrix6X> J);

/// q̈ = M_r⁻¹ (τ − h_r), M_r = Gᵀ M G by CRBA, h_r = Gᵀ h by RNEA at q̈ = 0 (with the external
/// wrenches), a Cholesky solve: ABA's answer for a mimic model. Leaves data.M, data.llt, data.tau
/// (h_r) and the bodies' accelerations in data.a, gravity's offset included as ABA's.
const VectorX& reducedForwardDynamics(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& v,
                                      const Eigen::Ref<const VectorX>& tau, std::span<const Force> external);

}  // namespace freefloat::detail
