#pragma once
// Shared helpers for the multibody tests: random states and relative comparisons.
#include <gtest/gtest.h>

#include <random>

#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/sample_models.hpp"

namespace freefloat::test {

inline VectorX randomVector(int n, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorX x(n);
  for (auto& e : x) e = u(rng);
  return x;
}

/// ‖a − b‖ / max(1, ‖b‖): relative where b is large, absolute where it is small.
inline double relativeError(const Eigen::Ref<const MatrixX>& a, const Eigen::Ref<const MatrixX>& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

/// The trees every agreement test runs on: branched, all joint kinds, rotors, welds.
inline std::vector<RandomTreeOptions> agreementTrees() {
  std::vector<RandomTreeOptions> trees;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    RandomTreeOptions o;
    o.seed = seed;
    o.bodies = 6 + static_cast<int>(seed) * 3;
    o.root = seed % 3 == 0 ? JointType::Revolute : (seed % 3 == 1 ? JointType::FreeFlyer : JointType::Planar);
    o.aligned_axes = seed > 3;  // the specialised rotations of ±x/y/z axes, as URDFs have
    trees.push_back(o);
  }
  return trees;
}

}  // namespace freefloat::test
