#include "freefloat/multibody/passive_forces.hpp"

#include "freefloat/multibody/friction.hpp"

namespace freefloat {

namespace {

template <class Width>
void passiveForces(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v,
                   Eigen::Ref<VectorX>& tau_out, Width width) {
  tau_out.setZero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.nv != 1) continue;
    const double qd = v[j.idx_v];
    double t = -j.viscous_friction * qd;
    if (j.coulomb_friction != 0.0) t -= j.coulomb_friction * coulombSign(qd, width(j.idx_v));
    if (j.compliance)
      t -= j.compliance->stiffness * (q[j.idx_q] - j.compliance->rest) + j.compliance->damping * qd;
    tau_out[j.idx_v] = t;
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
