#pragma once
// Generalised forces the joints exert by themselves: compliant springs and dampers
// (III.25-III.27) and joint friction (III.4, III.60-III.61).
#include <span>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// τ_passive (nv): −k (q − q₀) − d q̇ on compliant joints, −α q̇ − β sgn(q̇) on every 1-DOF
/// joint with friction. sgn is smoothed to tanh(q̇ / coulomb_velocity) so that an explicit
/// integrator survives the stick; coulomb_velocity = 0 gives the discontinuous sign.
void passiveJointForces(const Model& model, const Eigen::Ref<const VectorX>& q,
                        const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> tau_out,
                        double coulomb_velocity = 0.0);

/// The same with a smoothing width per velocity index (nv): joints of different units and
/// inertias need different widths to stay stable at one step (docs/plant.md).
void passiveJointForces(const Model& model, const Eigen::Ref<const VectorX>& q,
                        const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> tau_out,
                        std::span<const double> coulomb_velocity_per_dof);

}  // namespace freefloat
