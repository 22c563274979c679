#include "freefloat/multibody/crba.hpp"

#include <algorithm>

#include "freefloat/multibody/rnea.hpp"

#include "joint_motion.hpp"
#include "sin_cos.hpp"

namespace freefloat {

namespace {

using RowMajor6X = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>;

/// Rows [r, r + W) of M's column k: M_rk = F_rᵀ S_k as six axpys over F's contiguous rows.
template <int W>
inline void massMatrixRows(const RowMajor6X& F, const double* S_k, Eigen::Index r, double* Mk) {
  using Block = Eigen::Array<double, W, 1>;
  const Eigen::Index nv = F.cols();
  const double* f = F.data() + r;
  Block m = S_k[0] * Eigen::Map<const Block>(f);
  for (int c = 1; c < 6; ++c) m += S_k[c] * Eigen::Map<const Block>(f + c * nv);
  Eigen::Map<Block>(Mk + r) = m;
}

/// M's column k from the diagonal to row end − 1, four rows at a time (the last four again,
/// overlapping, rather than a scalar tail); then row k, M's upper triangle, by symmetry.
inline void massMatrixColumn(const RowMajor6X& F, const double* S_k, int k, int end, MatrixX& M) {
  double* Mk = M.col(k).data();
  if (end - k >= 4) {
    Eigen::Index r = k;
    for (; r + 4 <= end; r += 4) massMatrixRows<4>(F, S_k, r, Mk);
    if (r < end) massMatrixRows<4>(F, S_k, end - 4, Mk);
  } else {
    for (Eigen::Index r = k; r < end; ++r) massMatrixRows<1>(F, S_k, r, Mk);
  }
#pragma clang loop vectorize(disable)  // strided stores: the vectoriser's scatter costs more
  for (Eigen::Index r = k + 1; r < end; ++r) M(k, r) = Mk[r];
}

}  // namespace

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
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
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k)
      data.F.col(k) = (Ic * Motion(Vector6(data.J.col(k)))).vector();
    const Vector3 a_W = detail::rotatedAxis(j, data.X_world[i].rotation);  // the rotor's axis, if any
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
      if (j.hasRotor()) data.Ic[j.parent].rotational += Inertia::rotor(j.rotor_inertia, a_W).rotational;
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
