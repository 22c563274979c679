#pragma once
// Spatial inertia of a rigid body, and the congruence that carries a 6×6 (articulated)
// inertia from a child frame to its parent.
#include "freefloat/spatial/transform.hpp"

namespace freefloat {

namespace detail {
/// R S Rᵀ for a symmetric S: T = R S, then the six distinct entries of T Rᵀ (45 FMAs;
/// Eigen's generic 3×3 products take about twice the instructions here).
inline Matrix3 rotateSymmetric(const Matrix3& R, const Matrix3& S) {
  double T[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T[i][j] = R(i, 0) * S(0, j) + R(i, 1) * S(1, j) + R(i, 2) * S(2, j);
  Matrix3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      out(j, i) = out(i, j) = T[i][0] * R(j, 0) + T[i][1] * R(j, 1) + T[i][2] * R(j, 2);
  return out;
}
/// M [p]x, row by row: row_i(M) [p]x = (row_i(M) × p)ᵀ.
inline Matrix3 timesSkew(const Matrix3& M, const Vector3& p) {
  Matrix3 out;
  for (int i = 0; i < 3; ++i) out.row(i) = M.row(i).cross(p.transpose());
  return out;
}
}  // namespace detail

/// Rigid-body spatial inertia about a frame's origin, in that frame's coordinates:
/// mass m, first mass moment h = m c, rotational inertia Ī about the origin. Composite
/// inertias of several bodies add in this form (CRBA).
struct Inertia {
  double mass = 0.0;                       ///< kg
  Vector3 first_moment = Vector3::Zero();  ///< h = m c, kg·m
  Matrix3 rotational = Matrix3::Zero();    ///< Ī about the origin, kg·m²

  Inertia() = default;
  Inertia(double m, const Vector3& h, const Matrix3& I) : mass(m), first_moment(h), rotational(I) {}

  /// From mass, centre of mass c and rotational inertia about the centre of mass.
  static Inertia fromCenterOfMass(double m, const Vector3& c, const Matrix3& I_c) {
    return {m, m * c, I_c + m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose())};
  }
  /// A massless rotor of inertia J about a unit axis through the origin (III.57).
  static Inertia rotor(double J, const Vector3& axis) {
    return {0.0, Vector3::Zero(), J * axis * axis.transpose()};
  }
  static Inertia Zero() { return {}; }

  [[nodiscard]] Vector3 centerOfMass() const {
    return mass > 0.0 ? Vector3(first_moment / mass) : Vector3::Zero();
  }
  /// Rotational inertia about the centre of mass.
  [[nodiscard]] Matrix3 rotationalAboutCenterOfMass() const {
    const Vector3 c = centerOfMass();
    return rotational - mass * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  }

  /// Momentum I v of a body moving with v.
  [[nodiscard]] Force operator*(const Motion& v) const {
    return {rotational * v.angular + first_moment.cross(v.linear),
            mass * v.linear - first_moment.cross(v.angular)};
  }
  Inertia& operator+=(const Inertia& o) {
    mass += o.mass;
    first_moment += o.first_moment;
    rotational += o.rotational;
    return *this;
  }
  friend Inertia operator+(Inertia a, const Inertia& b) { return a += b; }

  /// This inertia (given in B) expressed in A, for X_AB the pose of B in A.
  [[nodiscard]] Inertia expressedIn(const Transform& X_AB) const {
    const Vector3& p = X_AB.translation;
    const Vector3 h = X_AB.rotation * first_moment;
    Inertia out;
    out.mass = mass;
    out.first_moment = h + mass * p;
    out.rotational = detail::rotateSymmetric(X_AB.rotation, rotational);
    // Parallel axis with a first moment: (m|p|² + 2 p·h) 1 − m p pᵀ − p hᵀ − h pᵀ, entry by entry
    // (Eigen's outer-product temporaries cost more than the arithmetic here).
    const double d = mass * p.squaredNorm() + 2.0 * p.dot(h);
    for (int c = 0; c < 3; ++c)
      for (int r = c; r < 3; ++r) {
        const double e = (r == c ? d : 0.0) - mass * p[r] * p[c] - p[r] * h[c] - h[r] * p[c];
        out.rotational(r, c) += e;
        if (r != c) out.rotational(c, r) += e;
      }
    return out;
  }

  [[nodiscard]] double kineticEnergy(const Motion& v) const { return 0.5 * v.dot(*this * v); }

  /// The 6×6 matrix [[Ī, [h]x], [[h]xᵀ, m 1]].
  [[nodiscard]] Matrix6 matrix() const {
    Matrix6 M;
    const Matrix3 H = skew(first_moment);
    M.topLeftCorner<3, 3>() = rotational;
    M.topRightCorner<3, 3>() = H;
    M.bottomLeftCorner<3, 3>() = H.transpose();
    M.bottomRightCorner<3, 3>() = mass * Matrix3::Identity();
    return M;
  }
};

/// Xᵀ I X: a symmetric 6×6 inertia given in child frame C, expressed in parent frame P, for
/// X_PC the pose of C in P. Block form, far cheaper than two 6×6 products (ABA's inbound
/// pass): rotate the blocks, then shift them by p (Featherstone eq. 2.66 in block form).
inline Matrix6 inertiaInParent(const Transform& X_PC, const Matrix6& I_C) {
  const Matrix3& R = X_PC.rotation;
  const Vector3& p = X_PC.translation;
  const Matrix3 A = detail::rotateSymmetric(R, I_C.topLeftCorner<3, 3>());
  const Matrix3 B = R * I_C.topRightCorner<3, 3>() * R.transpose();
  const Matrix3 C = detail::rotateSymmetric(R, I_C.bottomRightCorner<3, 3>());
  Matrix3 PC;  // [p]x C, column by column
  for (int k = 0; k < 3; ++k) PC.col(k) = p.cross(C.col(k));
  const Matrix3 BP = detail::timesSkew(B, p);
  const Matrix3 PCP = detail::timesSkew(PC, p);
  Matrix6 out;
  out.topLeftCorner<3, 3>() = A - BP - BP.transpose() - PCP;
  out.topRightCorner<3, 3>() = B + PC;
  out.bottomLeftCorner<3, 3>() = (B + PC).transpose();
  out.bottomRightCorner<3, 3>() = C;
  return out;
}

/// A 6×6 inertia times a motion vector.
inline Force operator*(const Matrix6& I, const Motion& v) { return Force(Vector6(I * v.vector())); }

}  // namespace freefloat
