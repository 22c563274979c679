#include "freefloat/multibody/passive_forces.hpp"

#include "freefloat/multibody/friction.hpp"

namespace freefloat {

void passiveJointForces(const Model& model, const Eigen::Ref<const VectorX>& q,
                        const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> tau_out,
                        double coulomb_velocity) {
  tau_out.setZero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.nv != 1) continue;
    const double qd = v[j.idx_v];
    double t = -j.viscous_friction * qd;
    if (j.coulomb_friction != 0.0) t -= j.coulomb_friction * coulombSign(qd, coulomb_velocity);
    if (j.compliance)
      t -= j.compliance->stiffness * (q[j.idx_q] - j.compliance->rest) + j.compliance->damping * qd;
    tau_out[j.idx_v] = t;
  }
}

}  // namespace freefloat
