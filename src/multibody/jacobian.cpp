#include "freefloat/multibody/jacobian.hpp"

#include "joint_motion.hpp"

namespace freefloat {

const Matrix6X& computeJointJacobians(const Model& model, Data& data, ConstVectorRef q) {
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
  for (int b = f.body; b > 0; b = model.parent(b)) {
    const Joint& j = model.joint(b);
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) {
      const Motion m(Vector6(data.J.col(k)));
      switch (reference) {
        case ReferenceFrame::World:
          J.col(k) = m.vector();
          break;
        case ReferenceFrame::LocalWorldAligned:
          J.col(k) << m.angular, m.linear + m.angular.cross(X_WF.translation);
          break;
        case ReferenceFrame::Local:
          J.col(k) = X_WF.actInv(m).vector();
          break;
      }
    }
  }
}

}  // namespace freefloat
