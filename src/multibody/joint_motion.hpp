#pragma once
// Internal: a joint's velocity v_J = S q̇ and bias c_J = Ṡ q̇, shared by the recursions.
#include "freefloat/multibody/data.hpp"

namespace freefloat::detail {

struct JointMotion {
  Motion vJ;  ///< S q̇, child coordinates
  Motion cJ;  ///< Ṡ q̇ (zero for 1-DOF and free-flyer joints)
};

/// For multi-DOF joints also fills S (6 × nv used).
inline JointMotion jointMotion(const Joint& j, const Eigen::Ref<const VectorX>& q,
                               const Eigen::Ref<const VectorX>& v, Matrix6& S) {
  JointMotion jm;
  if (j.nv == 1) {
    jm.vJ = v[j.idx_v] * jointAxisMotion(j);
    return jm;
  }
  multiDofSubspace(j, q.data() + j.idx_q, S);
  jm.cJ = multiDofBias(j, q.data() + j.idx_q, v.data() + j.idx_v);
  if (j.nv == 3)
    jm.vJ = Motion(Vector6(S.leftCols<3>() * v.segment<3>(j.idx_v)));
  else
    jm.vJ = Motion(Vector6(S * v.segment<6>(j.idx_v)));
  return jm;
}

/// S x for the joint's slice of a velocity-sized vector x.
inline Motion subspaceTimes(const Joint& j, const Matrix6& S, const Eigen::Ref<const VectorX>& x) {
  if (j.nv == 1) return x[j.idx_v] * jointAxisMotion(j);
  if (j.nv == 3) return Motion(Vector6(S.leftCols<3>() * x.segment<3>(j.idx_v)));
  return Motion(Vector6(S * x.segment<6>(j.idx_v)));
}

/// R a for a 1-DOF joint's unit axis a: for an aligned axis, a column of R and no product.
inline Vector3 rotatedAxis(const Joint& j, const Matrix3& R) {
  return j.aligned_axis >= 0 ? Vector3(R.col(j.aligned_axis)) : Vector3(R * j.axis);
}

/// A 1-DOF joint's motion axis in world coordinates, [a; p × a] or [0; a], into out[0..6).
inline void worldJointAxis(const Joint& j, const Transform& X_W, double* out) {
  const Vector3 a = rotatedAxis(j, X_W.rotation);
  const Vector3& p = X_W.translation;
  if (j.type == JointType::Revolute) {
    out[0] = a.x(), out[1] = a.y(), out[2] = a.z();
    out[3] = p.y() * a.z() - p.z() * a.y(), out[4] = p.z() * a.x() - p.x() * a.z();
    out[5] = p.x() * a.y() - p.y() * a.x();
  } else {
    out[0] = out[1] = out[2] = 0.0;
    out[3] = a.x(), out[4] = a.y(), out[5] = a.z();
  }
}

/// Joint i's motion axes in world coordinates into data.J (its nv columns), given
/// data.X_world[i]; shared by CRBA and the Jacobians.
inline void worldJointAxes(const Joint& j, const Eigen::Ref<const VectorX>& q, const Transform& X_W,
                           Matrix6& S, Matrix6X& J) {
  if (j.nv == 1) return worldJointAxis(j, X_W, J.col(j.idx_v).data());
  multiDofSubspace(j, q.data() + j.idx_q, S);
  for (int k = 0; k < j.nv; ++k) J.col(j.idx_v + k) = X_W.act(Motion(Vector6(S.col(k)))).vector();
}

}  // namespace freefloat::detail
