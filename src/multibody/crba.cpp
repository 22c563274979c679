#include "freefloat/multibody/crba.hpp"

#include "freefloat/multibody/rnea.hpp"

namespace freefloat {

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  const int n = model.nbodies();
  // Outbound: world placements, each body's inertia and joint axes in world coordinates.
  for (int i = 1; i < n; ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    const Transform& X_W = data.X_world[i] = data.X_world[j.parent] * data.X_parent[i];
    data.Ic[i] = model.inertia(i).expressedIn(X_W);
    if (j.nv == 1) {
      data.J.col(j.idx_v) = X_W.act(jointAxisMotion(j)).vector();
    } else {
      multiDofSubspace(j, q.data() + j.idx_q, data.S[i]);
      for (int k = 0; k < j.nv; ++k)
        data.J.col(j.idx_v + k) = X_W.act(Motion(Vector6(data.S[i].col(k)))).vector();
    }
  }

  // Inbound: composite inertias; column block i of M is Jᵀ (I_c J_i) over i's ancestors.
  for (int i = n - 1; i >= 1; --i) {
    const Joint& j = model.joint(i);
    const Inertia& Ic = data.Ic[i];
    for (int k = 0; k < j.nv; ++k) {
      const int col = j.idx_v + k;
      Force F = Ic * Motion(Vector6(data.J.col(col)));
      for (int r = j.idx_v; r <= col; ++r) {  // the joint's own block
        const double m = data.J.col(r).dot(F.vector());
        data.M(r, col) = m;
        data.M(col, r) = m;
      }
      if (j.nv == 1) {
        data.M(col, col) += j.armature;
        if (j.hasRotor()) {
          // Rotor on the parent, about the world axis a_W: its momentum per unit q̇ is
          // N J_m a_W (III.59), coupling q̇ to every ancestor's motion; its spin adds N² J_m.
          const Vector3 a_W = data.X_world[i].rotation * j.axis;
          data.M(col, col) += j.gear_ratio * j.gear_ratio * j.rotor_inertia;
          F.angular += (j.gear_ratio * j.rotor_inertia) * a_W;
        }
      }
      const Vector6 Fv = F.vector();
      for (int r = model.parentDof(j.idx_v); r >= 0; r = model.parentDof(r)) {
        const double m = data.J.col(r).dot(Fv);
        data.M(r, col) = m;
        data.M(col, r) = m;
      }
    }
    if (j.parent > 0) {
      data.Ic[j.parent] += Ic;
      if (j.hasRotor())
        data.Ic[j.parent].rotational +=
            Inertia::rotor(j.rotor_inertia, data.X_world[i].rotation * j.axis).rotational;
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
