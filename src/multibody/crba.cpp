#include "freefloat/multibody/crba.hpp"

#include "freefloat/multibody/rnea.hpp"
#include "joint_motion.hpp"

namespace freefloat {

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  const int n = model.nbodies();
  // Outbound: world placements, each body's inertia and joint axes in world coordinates.
  for (int i = 1; i < n; ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    const Transform& X_W = data.X_world[i] = data.X_world[j.parent] * data.X_parent[i];
    data.Ic[i] = model.inertia(i).expressedIn(X_W);
    detail::worldJointAxes(j, q, X_W, data.S[i], data.J);
  }

  // Inbound: composite inertias. For k in the subtree of i, M_ki = S_iᵀ I_c,k S_k (all in
  // world coordinates), and the subtree's indices are contiguous (depth-first order): column
  // i of the lower triangle is a run of 6-dots with the columns F_k = I_c,k S_k.
  for (int i = n - 1; i >= 1; --i) {
    const Joint& j = model.joint(i);
    const Inertia& Ic = data.Ic[i];
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k)
      data.F.col(k) = (Ic * Motion(Vector6(data.J.col(k)))).vector();
    const Vector3 a_W = data.X_world[i].rotation * j.axis;  // the rotor's axis, if any
    if (j.hasRotor()) {
      // Rotor on the parent, about the world axis a_W: its momentum per unit q̇ is N J_m a_W
      // (III.59), coupling q̇ to every ancestor's motion; its own spin adds N² J_m (III.61).
      data.F.col(j.idx_v).head<3>() += (j.gear_ratio * j.rotor_inertia) * a_W;
    }
    // Column k of the lower triangle: contiguous in memory, a 6-dot per entry.
    const int end = j.idx_v + model.nvSubtree(i);
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) {
      const Vector6 S_k = data.J.col(k);
      for (int r = k; r < end; ++r) data.M(r, k) = data.F.col(r).dot(S_k);
    }
    if (j.nv == 1) {
      double& Mii = data.M(j.idx_v, j.idx_v);
      Mii += j.armature;
      if (j.hasRotor())  // replace the coupling term the product put on the diagonal
        Mii += j.gear_ratio * j.rotor_inertia * (j.gear_ratio - a_W.dot(data.J.col(j.idx_v).head<3>()));
    }
    if (j.parent > 0) {
      data.Ic[j.parent] += Ic;
      if (j.hasRotor()) data.Ic[j.parent].rotational += Inertia::rotor(j.rotor_inertia, a_W).rotational;
    }
  }
  // Entries between unrelated branches were never written: zero them, then mirror.
  const int nv = model.nv();
  for (int i = 1; i < n; ++i) {
    const Joint& j = model.joint(i);
    const int end = j.idx_v + model.nvSubtree(i);
    if (end < nv) data.M.block(end, j.idx_v, nv - end, j.nv).setZero();
  }
  for (int c = 1; c < nv; ++c)
    for (int r = 0; r < c; ++r) data.M(r, c) = data.M(c, r);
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
