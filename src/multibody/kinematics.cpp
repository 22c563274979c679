#include "freefloat/multibody/kinematics.hpp"

#include "freefloat/multibody/mimic.hpp"

#include "joint_motion.hpp"
#include "mimic_projection.hpp"

namespace freefloat {

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q) {
  if (model.hasMimic()) [[unlikely]] {
    Data& full = detail::expandConfiguration(model, data, q);
    forwardKinematics(model.independentModel(), full, data.q_independent);
    return detail::copyBodies(full, data);
  }
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    data.X_world[i] = data.X_world[j.parent] * data.X_parent[i];
  }
}

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  if (model.hasMimic()) [[unlikely]] {
    Data& full = detail::expandConfiguration(model, data, q);
    expandVelocity(model, v, data.v_independent);
    forwardKinematics(model.independentModel(), full, data.q_independent, data.v_independent);
    return detail::copyBodies(full, data);
  }
  data.v[0] = Motion::Zero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    data.X_world[i] = data.X_world[j.parent] * data.X_parent[i];
    const detail::JointMotion jm = detail::jointMotion(j, q, v, data.S[i]);
    data.v[i] = data.X_parent[i].actInv(data.v[j.parent]) + jm.vJ;
  }
}

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) {
  if (model.hasMimic()) [[unlikely]] {
    Data& full = detail::expandConfiguration(model, data, q);
    expandVelocity(model, v, data.v_independent);
    expandVelocity(model, a, data.a_independent);
    forwardKinematics(model.independentModel(), full, data.q_independent, data.v_independent,
                      data.a_independent);
    return detail::copyBodies(full, data);
  }
  data.v[0] = Motion::Zero();
  data.a[0] = Motion::Zero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    const Transform& X = data.X_parent[i];
    data.X_world[i] = data.X_world[j.parent] * X;
    const detail::JointMotion jm = detail::jointMotion(j, q, v, data.S[i]);
    data.v[i] = X.actInv(data.v[j.parent]) + jm.vJ;
    data.a[i] =
        X.actInv(data.a[j.parent]) + detail::subspaceTimes(j, data.S[i], a) + jm.cJ + data.v[i].cross(jm.vJ);
  }
}

}  // namespace freefloat
