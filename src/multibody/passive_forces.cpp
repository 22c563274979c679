#include "freefloat/multibody/passive_forces.hpp"

#include "freefloat/multibody/friction.hpp"

namespace freefloat {

namespace {

/// A 1-DOF joint's passive force at position q, rate q̇, with Coulomb smoothing width w.
inline double jointPassiveForce(const Joint& j, double q, double qd, double w) {
  double t = -j.viscous_friction * qd;
  if (j.coulomb_friction != 0.0) t -= j.coulomb_friction * coulombSign(qd, w);
  if (j.compliance) t -= j.compliance->stiffness * (q - j.compliance->rest) + j.compliance->damping * qd;
  return t;
}

/// With mimic joints: each joint's force at its own q_f = m q_L + c, q̇_f = m q̇_L, reaching the
/// leader times m (so a follower's damping d adds m² d). A follower's Coulomb sign is smoothed
/// over its leader's width, in its own rate (both joints are of one type, so of one unit).
template <class Width>
void mimicPassiveForces(const Model& model, const Eigen::Ref<const VectorX>& q,
                        const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX>& tau_out, Width width) {
  tau_out.setZero();
  const Model& full = model.independentModel();
  const MimicMap& map = model.mimicMap();
  for (int i = 1; i < full.nbodies(); ++i) {
    const Joint& j = full.joint(i);
    if (j.nv != 1) continue;
    const auto kq = static_cast<std::size_t>(j.idx_q), kv = static_cast<std::size_t>(j.idx_v);
    const int r = map.v_index[kv];
    const double m = map.v_factor[kv];
    const double qi = map.q_factor[kq] * q[map.q_index[kq]] + map.q_offset[kq];
    tau_out[r] += m * jointPassiveForce(j, qi, m * v[r], width(r));
  }
}

template <class Width>
void passiveForces(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v,
                   Eigen::Ref<VectorX>& tau_out, Width width) {
  if (model.hasMimic()) [[unlikely]]
    return mimicPassiveForces(model, q, v, tau_out, width);
  tau_out.setZero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.nv != 1) continue;
    tau_out[j.idx_v] = jointPassiveForce(j, q[j.idx_q], v[j.idx_v], width(j.idx_v));
  }
}

}  // namespace

void passiveJointForces(const Model& model, const Eigen::Ref<const VectorX>& q,
                        const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> tau_out,
                        double coulomb_velocity) {
  passiveForces(model, q, v, tau_out, [coulomb_velocity](int) { return coulomb_velocity; });
}

void passiveJointForces(const Model& model, const Eigen::Ref<const VectorX>& q,
                        const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> tau_out,
                        std::span<const double> coulomb_velocity_per_dof) {
  passiveForces(model, q, v, tau_out,
                [coulomb_velocity_per_dof](int k) { return coulomb_velocity_per_dof[k]; });
}

}  // namespace freefloat
