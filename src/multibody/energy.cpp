#include "freefloat/multibody/energy.hpp"

#include <utility>

#include "freefloat/multibody/mimic.hpp"

#include "mimic_projection.hpp"
#include "rotor.hpp"

namespace freefloat {

double kineticEnergy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  if (model.hasMimic()) [[unlikely]] {  // ½ vᵀ Gᵀ M G v: the bodies move the same
    Data& full = detail::expandConfiguration(model, data, q);
    expandVelocity(model, v, data.v_independent);
    const double T = kineticEnergy(model.independentModel(), full, data.q_independent, data.v_independent);
    detail::copyBodies(full, data);
    return T;
  }
  forwardKinematics(model, data, q, v);
  return kineticEnergy(model, std::as_const(data), v);
}

double kineticEnergy(const Model& model, const Data& data, ConstVectorRef v) {
  double T = 0.0;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    T += model.inertia(i).kineticEnergy(data.v[i]);
    if (j.nv != 1) continue;
    const double qd = v[j.idx_v];
    T += 0.5 * j.armature * qd * qd;
    if (j.hasRotor()) {
      const double spin = detail::rotorSpinRate(j, data.v[i], qd);
      T += 0.5 * j.rotor_inertia * spin * spin;
    }
  }
  return T;
}

double potentialEnergy(const Model& model, Data& data, ConstVectorRef q) {
  if (model.hasMimic()) [[unlikely]] {  // a follower's spring stretches by its own q
    Data& full = detail::expandConfiguration(model, data, q);
    const double V = potentialEnergy(model.independentModel(), full, data.q_independent);
    detail::copyBodies(full, data);
    return V;
  }
  forwardKinematics(model, data, q);
  return potentialEnergy(model, std::as_const(data), q);
}

double potentialEnergy(const Model& model, const Data& data, ConstVectorRef q) {
  double V = 0.0;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Inertia& I = model.inertia(i);
    V -= I.mass * model.gravity().dot(data.X_world[i].point(I.centerOfMass()));
    const Joint& j = model.joint(i);
    if (j.compliance) {
      const double dq = q[j.idx_q] - j.compliance->rest;
      V += 0.5 * j.compliance->stiffness * dq * dq;
    }
  }
  return V;
}

}  // namespace freefloat
