#pragma once
// Joint kinds of a kinematic tree and their kinematics ("jcalc", Featherstone §4.4).
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "freefloat/spatial/transform.hpp"

namespace freefloat {

enum class JointType : std::uint8_t {
  Revolute,   ///< 1 DOF: rotation about `axis` (rad)
  Prismatic,  ///< 1 DOF: translation along `axis` (m)
  Planar,     ///< 3 DOF: q = [x y ψ] in the parent frame, v = q̇ (the thesis's base, III.1)
  FreeFlyer,  ///< 6 DOF: q = [x y z qx qy qz qw], v = [linear; angular] in the child frame
};

std::string_view toString(JointType t);

/// Passive spring-damper across a 1-DOF joint: τ = −k (q − q₀) − d q̇ (III.25-III.27).
struct JointCompliance {
  double stiffness = 0.0;  ///< k, N/m or N·m/rad, > 0
  double damping = 0.0;    ///< d, N·s/m or N·m·s/rad, >= 0
  double rest = 0.0;       ///< q₀, m or rad
};

/// Position, velocity and effort limits of a 1-DOF joint, as a URDF gives them.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity(), effort = std::numeric_limits<double>::infinity();
};

/// A mimic joint's coupling to its leader (URDF <mimic>): q = multiplier · q_leader + offset,
/// so q̇ = multiplier · q̇_leader. The follower has no coordinate of its own (docs/mimic.md).
struct JointMimic {
  int leader = 0;  ///< joint index of the leader, an independent 1-DOF joint (chains resolved)
  double multiplier = 1.0;
  double offset = 0.0;  ///< rad, or m for a prismatic joint
};

/// A joint connecting a parent body to its child body. Joint i moves body i.
struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  int parent = 0;                   ///< parent body index (0 = world)
  Transform placement;              ///< X_PJ: the joint frame in the parent body, fixed
  Vector3 axis = Vector3::UnitZ();  ///< unit axis in the joint frame (revolute, prismatic)
  /// 0, 1, 2 when `axis` is +x, +y or +z exactly (URDF's usual case), else −1: the rotation
  /// then needs no Rodrigues formula.
  int aligned_axis = -1;
  int idx_q = 0, idx_v = 0, nq = 1, nv = 1;

  double armature = 0.0;                      ///< reflected rotor inertia J·N² on q̈ only (approximation)
  double viscous_friction = 0.0;              ///< α of III.4/III.60, N·m·s/rad or N·s/m
  double coulomb_friction = 0.0;              ///< β of III.4/III.60, N·m or N
  double rotor_inertia = 0.0;                 ///< J_m of the drive's rotor on the parent body (III.57)
  double gear_ratio = 1.0;                    ///< N: rotor rate / joint rate (rad/m for a prismatic drive)
  std::optional<JointCompliance> compliance;  ///< set for the sensor's passive joints
  JointLimits limits;
  /// Set for a mimic joint, whose nq = nv = 0: it moves with its leader.
  std::optional<JointMimic> mimic;

  [[nodiscard]] bool hasRotor() const { return rotor_inertia != 0.0; }
  [[nodiscard]] bool isMimic() const { return mimic.has_value(); }
  [[nodiscard]] bool isOneDof() const { return nv == 1; }
};

namespace detail {
/// sin and cos together: one libm call (sincos) instead of two, a fifth of CRBA's time.
inline void sinCos(double x, double& s, double& c) {
#if defined(__GLIBC__)
  ::sincos(x, &s, &c);
#else
  s = std::sin(x);
  c = std::cos(x);
#endif
}

inline void quaternionToRotation(const double* q, Matrix3& R) {
  // q = [qx qy qz qw], assumed unit.
  const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
  R = quat.toRotationMatrix();
}
}  // namespace detail

/// Offset in the joint's q of the angle whose sine and cosine its placement needs, or −1.
inline int jointAngleOffset(const Joint& j) {
  return j.type == JointType::Revolute ? 0 : j.type == JointType::Planar ? 2 : -1;
}

/// X_PC = X_PJ · X_J(q) given s = sin and c = cos of the joint's angle q[jointAngleOffset(j)]
/// (unused for the other joints), so that a caller can compute them for all joints at once.
inline void jointPlacement(const Joint& j, const double* q, double s, double c, Transform& X_PC) {
  switch (j.type) {
    case JointType::Revolute: {
      const Matrix3& R = j.placement.rotation;
      if (j.aligned_axis >= 0) {  // R · R_axis(q) touches only the two other columns
        const int a = j.aligned_axis, b = (a + 1) % 3, d = (a + 2) % 3;
        X_PC.rotation.col(a) = R.col(a);
        X_PC.rotation.col(b) = c * R.col(b) + s * R.col(d);
        X_PC.rotation.col(d) = c * R.col(d) - s * R.col(b);
      } else {
        X_PC.rotation.noalias() = R * axisRotation(j.axis, c, s);
      }
      X_PC.translation = j.placement.translation;
      break;
    }
    case JointType::Prismatic:
      X_PC.rotation = j.placement.rotation;
      X_PC.translation.noalias() = j.placement.translation + j.placement.rotation * (q[0] * j.axis);
      break;
    case JointType::Planar: {
      Matrix3 Rz;
      Rz << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
      X_PC.rotation.noalias() = j.placement.rotation * Rz;
      X_PC.translation.noalias() = j.placement.translation + j.placement.rotation * Vector3(q[0], q[1], 0.0);
      break;
    }
    case JointType::FreeFlyer: {
      Matrix3 R;
      detail::quaternionToRotation(q + 3, R);
      X_PC.rotation.noalias() = j.placement.rotation * R;
      X_PC.translation.noalias() = j.placement.translation + j.placement.rotation * Vector3(q[0], q[1], q[2]);
      break;
    }
  }
}

/// X_PC = X_PJ · X_J(q): the child body's pose in its parent for joint configuration q.
inline void jointPlacement(const Joint& j, const double* q, Transform& X_PC) {
  double s = 0.0, c = 1.0;
  if (const int a = jointAngleOffset(j); a >= 0) detail::sinCos(q[a], s, c);
  jointPlacement(j, q, s, c, X_PC);
}

/// Motion subspace S (6 × nv) of a multi-DOF joint in child coordinates (Featherstone
/// §4.4). 1-DOF joints have the constant S of `jointAxisMotion`.
inline void multiDofSubspace(const Joint& j, const double* q, Matrix6& S) {
  if (j.type == JointType::Planar) {
    // v = [ẋ ẏ ψ̇] in the parent frame: the child sees R_z(ψ)ᵀ [ẋ ẏ 0] and ψ̇ about z.
    const double c = std::cos(q[2]), s = std::sin(q[2]);
    S.leftCols<3>().setZero();
    S(2, 2) = 1.0;
    S(3, 0) = c;
    S(3, 1) = s;
    S(4, 0) = -s;
    S(4, 1) = c;
  } else {  // FreeFlyer: v = [linear; angular] in the child frame, S a permutation.
    S.setZero();
    S.block<3, 3>(3, 0).setIdentity();
    S.block<3, 3>(0, 3).setIdentity();
  }
}

/// The bias c_J = Ṡ q̇ of a multi-DOF joint (zero but for the planar joint's rotating axes).
inline Motion multiDofBias(const Joint& j, const double* q, const double* v) {
  if (j.type != JointType::Planar) return Motion::Zero();
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  const double w = v[2];
  return {Vector3::Zero(), Vector3(w * (-s * v[0] + c * v[1]), -w * (c * v[0] + s * v[1]), 0.0)};
}

/// S of a 1-DOF joint in child coordinates (equal to the joint frame's for these joints).
inline Motion jointAxisMotion(const Joint& j) {
  return j.type == JointType::Revolute ? Motion(j.axis, Vector3::Zero()) : Motion(Vector3::Zero(), j.axis);
}

}  // namespace freefloat
