#include "freefloat/multibody/crba.hpp"

#include <algorithm>

#include "freefloat/multibody/rnea.hpp"

#include "joint_motion.hpp"
#include "mimic_projection.hpp"
#include "sin_cos.hpp"

namespace freefloat {

namespace {

using RowMajor6X = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>;

/// Rows [r, r + W) of M's column k, M_rk = F_rᵀ S_k as six axpys over F's contiguous rows, and
/// by symmetry the same entries of row k (M's upper triangle), stored from the registers.
template <int W>
inline void massMatrixRows(const RowMajor6X& F, const double* S_k, Eigen::Index k, Eigen::Index r,
                           MatrixX& M) {
  using Block = Eigen::Array<double, W, 1>;
  const Eigen::Index nv = F.cols();
  const double* f = F.data() + r;
  Block m = S_k[0] * Eigen::Map<const Block>(f);
  for (int c = 1; c < 6; ++c) m += S_k[c] * Eigen::Map<const Block>(f + c * nv);
  Eigen::Map<Block>(M.col(k).data() + r) = m;
  for (int l = 0; l < W; ++l) M(k, r + l) = m[l];
}

/// M's column k and row k from the diagonal to index end − 1, four entries at a time (the last
/// four again, overlapping, rather than a scalar tail).
inline void massMatrixColumn(const RowMajor6X& F, const double* S_k, int k, int end, MatrixX& M) {
  if (end - k >= 4) {
    Eigen::Index r = k;
    for (; r + 4 <= end; r += 4) massMatrixRows<4>(F, S_k, k, r, M);
    if (r < end) massMatrixRows<4>(F, S_k, k, end - 4, M);
  } else {
    for (Eigen::Index r = k; r < end; ++r) massMatrixRows<1>(F, S_k, k, r, M);
  }
}

/// F_k = I S_k (momentum per unit q̇_k) into column k of F, from the 6 entries of S_k.
inline void compositeTimesAxis(const Inertia& I, const double* S, RowMajor6X& F, int k) {
  const Eigen::Index nv = F.cols();
  double* f = F.data() + k;
  const Matrix3& Ir = I.rotational;
  const Vector3& h = I.first_moment;
  const double w0 = S[0], w1 = S[1], w2 = S[2], v0 = S[3], v1 = S[4], v2 = S[5];
  // [Ī ω + h × v; m v − h × ω]; Ī is symmetric, so its columns serve as rows.
  f[0] = Ir(0, 0) * w0 + Ir(1, 0) * w1 + Ir(2, 0) * w2 + (h[1] * v2 - h[2] * v1);
  f[nv] = Ir(0, 1) * w0 + Ir(1, 1) * w1 + Ir(2, 1) * w2 + (h[2] * v0 - h[0] * v2);
  f[2 * nv] = Ir(0, 2) * w0 + Ir(1, 2) * w1 + Ir(2, 2) * w2 + (h[0] * v1 - h[1] * v0);
  f[3 * nv] = I.mass * v0 - (h[1] * w2 - h[2] * w1);
  f[4 * nv] = I.mass * v1 - (h[2] * w0 - h[0] * w2);
  f[5 * nv] = I.mass * v2 - (h[0] * w1 - h[1] * w0);
}

/// I += J a aᵀ, the spin inertia of a rotor about the unit axis a: six products, nine sums.
inline void addRotorInertia(double J, const Vector3& a, Matrix3& I) {
  const Vector3 Ja = J * a;
  for (int c = 0; c < 3; ++c) {
    I(c, c) += Ja[c] * a[c];
    for (int r = c + 1; r < 3; ++r) {
      const double e = Ja[r] * a[c];
      I(r, c) += e;
      I(c, r) += e;
    }
  }
}

}  // namespace

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  if (model.hasMimic()) [[unlikely]] {  // M = Gᵀ M_full G, the joints' axes J_full G
    Data& full = detail::expandConfiguration(model, data, q);
    crba(model.independentModel(), full, data.q_independent);
    detail::copyBodies(full, data);
    data.Ic = full.Ic;
    detail::projectMatrix(model, full.M, data.M);
    detail::projectColumns(model, full.J, data.J);
    return data.M;
  }
  const int n = model.nbodies();
  detail::sinCosArray(q.data(), model.nq(), data.sin_q.data(), data.cos_q.data());
  // Outbound: world placements, each body's inertia and joint axes in world coordinates.
  for (int i = 1; i < n; ++i) {
    const Joint& j = model.joint(i);
    const int angle = j.idx_q + std::max(jointAngleOffset(j), 0);
    jointPlacement(j, q.data() + j.idx_q, data.sin_q[angle], data.cos_q[angle], data.X_parent[i]);
    const Transform& X_W = data.X_world[i] = data.X_world[j.parent] * data.X_parent[i];
    data.Ic[i] = model.inertia(i).expressedIn(X_W);
    if (j.nv == 1)
      detail::worldJointAxis(j, X_W, data.J.col(j.idx_v).data());
    else
      detail::worldJointAxes(j, q, X_W, data.S[i], data.J);
  }

  // Inbound: composite inertias. For k in the subtree of i, M_ki = S_iᵀ I_c,k S_k (all in
  // world coordinates), and the subtree's indices are contiguous (depth-first order): column
  // i of the lower triangle is a combination of six contiguous rows of F (F_k = I_c,k S_k).
  const int nv = model.nv();
  for (int i = n - 1; i >= 1; --i) {
    const Joint& j = model.joint(i);
    const Inertia& Ic = data.Ic[i];
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) compositeTimesAxis(Ic, data.J.col(k).data(), data.F, k);
    // The rotor's world axis, if any: S's angular part for a revolute joint, its linear part else.
    const Vector3 a_W = data.J.col(j.idx_v).segment<3>(j.type == JointType::Revolute ? 0 : 3);
    if (j.hasRotor()) {
      // Rotor on the parent, about the world axis a_W: its momentum per unit q̇ is N J_m a_W
      // (III.59), coupling q̇ to every ancestor's motion; its own spin adds N² J_m (III.61).
      data.F.col(j.idx_v).head<3>() += (j.gear_ratio * j.rotor_inertia) * a_W;
    }
    const int end = j.idx_v + model.nvSubtree(i);
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k)
      massMatrixColumn(data.F, data.J.col(k).data(), k, end, data.M);
    if (j.nv == 1) {
      double& Mii = data.M(j.idx_v, j.idx_v);
      Mii += j.armature;
      if (j.hasRotor())  // replace the coupling term the product put on the diagonal
        Mii += j.gear_ratio * j.rotor_inertia * (j.gear_ratio - a_W.dot(data.J.col(j.idx_v).head<3>()));
    }
    // Entries between this joint and later, unrelated branches are never written.
    if (end < nv) {
      data.M.block(end, j.idx_v, nv - end, j.nv).setZero();
      data.M.block(j.idx_v, end, j.nv, nv - end).setZero();
    }
    if (j.parent > 0) {
      data.Ic[j.parent] += Ic;
      if (j.hasRotor()) addRotorInertia(j.rotor_inertia, a_W, data.Ic[j.parent].rotational);
    }
  }
  return data.M;
}

const MatrixX& massMatrixByNe0Columns(const Model& model, Data& data, ConstVectorRef q) {
  const RneaOptions no_gravity{.gravity = Vector3::Zero()};
  data.tmp_v.setZero();
  for (int k = 0; k < model.nv(); ++k) {
    data.tmp_v[k] = 1.0;
    data.M.col(k) = rnea(model, data, q, data.tmp_zero, data.tmp_v, no_gravity);
    data.tmp_v[k] = 0.0;
  }
  return data.M;
}

}  // namespace freefloat
