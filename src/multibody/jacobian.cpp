#include "freefloat/multibody/jacobian.hpp"

#include "joint_motion.hpp"
#include "mimic_projection.hpp"

namespace freefloat {

const Matrix6X& computeJointJacobians(const Model& model, Data& data, ConstVectorRef q) {
  if (model.hasMimic()) [[unlikely]] {  // a leader's column carries its followers' axes: J_full G
    Data& full = detail::expandConfiguration(model, data, q);
    computeJointJacobians(model.independentModel(), full, data.q_independent);
    detail::copyBodies(full, data);
    detail::projectColumns(model, full.J, data.J);
    return data.J;
  }
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    const Transform& X_W = data.X_world[i] = data.X_world[j.parent] * data.X_parent[i];
    detail::worldJointAxes(j, q, X_W, data.S[i], data.J);
  }
  return data.J;
}

void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference,
                   Eigen::Ref<Matrix6X> J) {
  J.setZero();
  const Frame& f = model.frames()[static_cast<std::size_t>(frame)];
  const Transform X_WF = data.X_world[f.body] * f.placement;
  const auto expressed = [&](const Motion& m) -> Vector6 {
    switch (reference) {
      case ReferenceFrame::World:
        return m.vector();
      case ReferenceFrame::LocalWorldAligned:
        return (Vector6() << m.angular, m.linear + m.angular.cross(X_WF.translation)).finished();
      case ReferenceFrame::Local:
        return X_WF.actInv(m).vector();
    }
    return m.vector();
  };
  if (model.hasMimic()) [[unlikely]] {
    // The independent tree's axes on the path, each added to its coordinate's column times
    // the multiplier: a follower on the path moves the frame through its leader's column.
    const Matrix6X& J_full = data.independent.front().J;
    const MimicMap& map = model.mimicMap();
    for (int b = f.body; b > 0; b = model.parent(b)) {
      const Joint& j = model.independentModel().joint(b);
      for (int k = j.idx_v; k < j.idx_v + j.nv; ++k)
        J.col(map.v_index[k]) += map.v_factor[k] * expressed(Motion(Vector6(J_full.col(k))));
    }
    return;
  }
  for (int b = f.body; b > 0; b = model.parent(b)) {
    const Joint& j = model.joint(b);
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) J.col(k) = expressed(Motion(Vector6(data.J.col(k))));
  }
}

}  // namespace freefloat
