#pragma once
// Forward dynamics by the thesis's route (III.42, III.86-III.87): q̈ = M⁻¹ (τ − n̂), with M
// from CRBA and a Cholesky factorisation. O(n³); the check on ABA, and fine for small trees.
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// Writes data.M, data.nle, data.llt and data.qdd (nv); returns data.qdd.
const VectorX& forwardDynamicsCholesky(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                       ConstVectorRef tau);

}  // namespace freefloat
