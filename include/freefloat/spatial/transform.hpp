#pragma once
// Rigid transforms X_AB: the pose of frame B in frame A (Drake's notation), and the
// change of coordinates they induce on motion and force vectors.
#include <Eigen/Geometry>

#include "freefloat/spatial/force.hpp"

namespace freefloat {

/// Pose of frame B in frame A: a point with coordinates r_B in B has r_A = R r_B + p in A.
struct Transform {
  Matrix3 rotation = Matrix3::Identity();  ///< R_AB: B's axes in A's coordinates
  Vector3 translation = Vector3::Zero();   ///< p_AB: B's origin in A's coordinates

  Transform() = default;
  Transform(const Matrix3& R, const Vector3& p) : rotation(R), translation(p) {}

  static Transform Identity() { return {}; }

  /// X_AC = X_AB * X_BC.
  friend Transform operator*(const Transform& X_AB, const Transform& X_BC) {
    return {X_AB.rotation * X_BC.rotation, X_AB.translation + X_AB.rotation * X_BC.translation};
  }
  [[nodiscard]] Transform inverse() const {
    const Matrix3 Rt = rotation.transpose();
    return {Rt, -(Rt * translation)};
  }
  /// A point given in B, in A's coordinates.
  [[nodiscard]] Vector3 point(const Vector3& r_B) const { return rotation * r_B + translation; }
  /// A point given in A, in B's coordinates.
  [[nodiscard]] Vector3 pointInv(const Vector3& r_A) const {
    return rotation.transpose() * (r_A - translation);
  }

  /// A motion given in B, expressed in A (Featherstone's ^A X_B m).
  [[nodiscard]] Motion act(const Motion& m_B) const {
    const Vector3 w = rotation * m_B.angular;
    return {w, rotation * m_B.linear + translation.cross(w)};
  }
  /// A motion given in A, expressed in B.
  [[nodiscard]] Motion actInv(const Motion& m_A) const {
    return {rotation.transpose() * m_A.angular,
            rotation.transpose() * (m_A.linear - translation.cross(m_A.angular))};
  }
  /// A force given in B, expressed in A (^A X_B^* f).
  [[nodiscard]] Force act(const Force& f_B) const {
    const Vector3 f = rotation * f_B.linear;
    return {rotation * f_B.angular + translation.cross(f), f};
  }
  /// A force given in A, expressed in B.
  [[nodiscard]] Force actInv(const Force& f_A) const {
    return {rotation.transpose() * (f_A.angular - translation.cross(f_A.linear)),
            rotation.transpose() * f_A.linear};
  }

  /// The 6×6 matrix acting on motion vectors: m_A = X.motionMatrix() m_B.
  [[nodiscard]] Matrix6 motionMatrix() const {
    Matrix6 X = Matrix6::Zero();
    X.topLeftCorner<3, 3>() = rotation;
    X.bottomRightCorner<3, 3>() = rotation;
    X.bottomLeftCorner<3, 3>() = skew(translation) * rotation;
    return X;
  }

  [[nodiscard]] bool isApprox(const Transform& o, double prec = 1e-12) const {
    return rotation.isApprox(o.rotation, prec) &&
           (translation - o.translation).norm() <= prec * (1.0 + translation.norm());
  }
};

/// Rotation about a unit axis by an angle (Rodrigues' formula), given cos and sin.
inline Matrix3 axisRotation(const Vector3& axis, double c, double s) {
  const double t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Matrix3 R;
  R << c + t * x * x, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, c + t * y * y, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, c + t * z * z;
  return R;
}

/// R = R_z(yaw) R_y(pitch) R_x(roll), URDF's rpy convention and the thesis's ᵉT_b (III.70).
inline Matrix3 rpyRotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
          Eigen::AngleAxisd(roll, Vector3::UnitX()))
      .toRotationMatrix();
}

}  // namespace freefloat
