#pragma once
// Centre of mass of the tree or a subtree, and the centre-of-mass Jacobian.
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// Centre of mass (world) of the subtree rooted at `root` (1 = the whole tree for a single
/// root; 0 = every body), after forwardKinematics. Also data.com for root 0.
Vector3 centerOfMass(const Model& model, Data& data, ConstVectorRef q, int root = 0);
/// The same from the placements data.X_world a forwardKinematics at q left (no kinematics run).
Vector3 centerOfMass(const Model& model, const Data& data, int root);

/// Mass of the subtree rooted at `root` (0 = every body).
double subtreeMass(const Model& model, int root = 0);

/// d(com)/dq̇ (3 × nv) of the whole tree, to data.Jcom. Also updates data.J, data.com.
const Eigen::Matrix<double, 3, Eigen::Dynamic>& centerOfMassJacobian(const Model& model, Data& data,
                                                                     ConstVectorRef q);

}  // namespace freefloat
