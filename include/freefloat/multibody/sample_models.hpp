#pragma once
// Models built in code for tests and benchmarks (as Pinocchio's buildModels): random trees
// with branches and every joint kind, and random serial chains of any length.
#include <random>

#include "freefloat/multibody/model_builder.hpp"

namespace freefloat {

struct RandomTreeOptions {
  int bodies = 12;                        ///< moving bodies
  JointType root = JointType::FreeFlyer;  ///< root joint (Revolute for a fixed base)
  double branch_probability = 0.35;       ///< chance a body hangs on a random earlier one
  bool rotors = true;                     ///< drive rotors on the 1-DOF joints
  bool compliant = true;                  ///< some passive compliant joints
  double max_stiffness = 1100.0;          ///< their stiffness is uniform in [0.1, 1] × this
  bool planar_joints = true;              ///< a planar joint inside the tree
  bool fixed_bodies = true;               ///< welded bodies merged into their parents
  bool aligned_axes = false;  ///< joint axes ±x, ±y or ±z (URDF's usual case) instead of random
  Vector3 gravity{0.0, 0.0, -9.81};
  unsigned seed = 1;
};

/// A random tree with physically valid inertias.
Model randomTree(const RandomTreeOptions& options);

/// A fixed-base serial chain of `n` revolute joints with random axes and placements.
Model randomChain(int n, unsigned seed = 1, bool rotors = false);

/// A random rigid-body inertia: mass in [0.1, 2] kg, a valid inertia tensor.
Inertia randomInertia(std::mt19937& rng);

}  // namespace freefloat
