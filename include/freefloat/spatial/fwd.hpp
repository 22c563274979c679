#pragma once
// Eigen types used across freefloat. Spatial vectors are ordered [angular; linear]
// (Featherstone, "Rigid Body Dynamics Algorithms", 2008): a motion is [ω; v], a force [n; f].
#include <Eigen/Core>

namespace freefloat {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// The skew-symmetric matrix [a]x with [a]x b = a × b.
inline Matrix3 skew(const Vector3& a) {
  Matrix3 s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

}  // namespace freefloat
