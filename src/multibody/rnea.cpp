#include "freefloat/multibody/rnea.hpp"

#include "freefloat/multibody/mimic.hpp"

#include "joint_motion.hpp"
#include "mimic_projection.hpp"
#include "rotor.hpp"

namespace freefloat {

const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                    const RneaOptions& options) {
  if (model.hasMimic()) [[unlikely]] {  // τ = Gᵀ τ_full (virtual work)
    Data& full = detail::expandConfiguration(model, data, q);
    expandVelocity(model, v, data.v_independent);
    expandVelocity(model, a, data.a_independent);
    rnea(model.independentModel(), full, data.q_independent, data.v_independent, data.a_independent, options);
    detail::copyBodies(full, data);
    projectForce(model, full.tau, data.tau);
    return data.tau;
  }
  const Vector3 gravity = options.gravity ? *options.gravity : model.gravity();
  const bool has_external = !options.external.empty();
  data.v[0] = options.base_velocity;
  data.a[0] = options.base_acceleration;
  data.a[0].linear -= gravity;  // gravity as a base acceleration (III.59's note)

  // Outbound pass (III.53-III.57): velocities, accelerations, and each body's net force.
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    const Transform& X = data.X_parent[i];
    const detail::JointMotion jm = detail::jointMotion(j, q, v, data.S[i]);
    const Motion v_parent = X.actInv(data.v[j.parent]);
    const Motion a_parent = X.actInv(data.a[j.parent]);
    data.v[i] = v_parent + jm.vJ;
    data.a[i] = a_parent + detail::subspaceTimes(j, data.S[i], a) + jm.cJ + data.v[i].cross(jm.vJ);
    const Inertia& I = model.inertia(i);
    data.f[i] = I * data.a[i] + crossForce(data.v[i], I * data.v[i]);
    if (has_external) data.f[i] -= options.external[i];
    if (j.hasRotor()) {
      // The rotor rides on the parent; its wrench reaches the parent through the joint.
      data.f_rotor[i] = detail::rotorForce(j, v_parent, a_parent, v[j.idx_v], a[j.idx_v]);
    }
  }

  // Inbound pass (III.58-III.61): joint forces, and each body's force passed to its parent.
  for (int i = model.nbodies() - 1; i >= 1; --i) {
    const Joint& j = model.joint(i);
    const Force& f = data.f[i];
    if (j.nv == 1) {
      double tau = jointAxisMotion(j).dot(f) + j.armature * a[j.idx_v];
      if (j.hasRotor()) tau += j.gear_ratio * j.axis.dot(data.f_rotor[i].angular);  // III.61
      data.tau[j.idx_v] = tau;
    } else {
      data.tau.segment(j.idx_v, j.nv).noalias() = data.S[i].leftCols(j.nv).transpose() * f.vector();
    }
    if (j.parent > 0) {
      if (j.hasRotor())
        data.f[j.parent] += data.X_parent[i].act(f + data.f_rotor[i]);
      else
        data.f[j.parent] += data.X_parent[i].act(f);
    }
  }
  return data.tau;
}

const VectorX& nonLinearEffects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  data.nle = rnea(model, data, q, v, data.tmp_zero);
  return data.nle;
}

const VectorX& generalizedGravity(const Model& model, Data& data, ConstVectorRef q) {
  data.g = rnea(model, data, q, data.tmp_zero, data.tmp_zero);
  return data.g;
}

}  // namespace freefloat
