#include "freefloat/multibody/center_of_mass.hpp"

#include <utility>

#include "freefloat/multibody/jacobian.hpp"

#include "mimic_projection.hpp"

namespace freefloat {

double subtreeMass(const Model& model, int root) {
  double m = 0.0;
  for (int i = std::max(root, 1); i <= model.subtreeEnd(root); ++i) m += model.inertia(i).mass;
  return m;
}

Vector3 centerOfMass(const Model& model, Data& data, ConstVectorRef q, int root) {
  forwardKinematics(model, data, q);
  Vector3 com = centerOfMass(model, std::as_const(data), root);
  if (root == 0) data.com = com;
  return com;
}

Vector3 centerOfMass(const Model& model, const Data& data, int root) {
  double m = 0.0;
  Vector3 h = Vector3::Zero();
  for (int i = std::max(root, 1); i <= model.subtreeEnd(root); ++i) {
    const Inertia& I = model.inertia(i);
    m += I.mass;
    h += I.mass * data.X_world[i].point(I.centerOfMass());
  }
  return m > 0.0 ? Vector3(h / m) : Vector3::Zero();
}

const Eigen::Matrix<double, 3, Eigen::Dynamic>& centerOfMassJacobian(const Model& model, Data& data,
                                                                     ConstVectorRef q) {
  if (model.hasMimic()) [[unlikely]] {  // J_com,full G
    Data& full = detail::expandConfiguration(model, data, q);
    centerOfMassJacobian(model.independentModel(), full, data.q_independent);
    detail::copyBodies(full, data);
    detail::projectColumns(model, full.J, data.J);
    data.com = full.com;
    const MimicMap& map = model.mimicMap();
    data.Jcom.setZero();
    for (std::size_t k = 0; k < map.v_index.size(); ++k)
      data.Jcom.col(map.v_index[k]) += map.v_factor[k] * full.Jcom.col(static_cast<Eigen::Index>(k));
    return data.Jcom;
  }
  computeJointJacobians(model, data, q);
  // Subtree mass and first moment (world) of each body; a joint moves its whole subtree.
  for (int i = 1; i < model.nbodies(); ++i) {
    const Inertia& I = model.inertia(i);
    data.Ic[i] = Inertia(I.mass, I.mass * data.X_world[i].point(I.centerOfMass()), Matrix3::Zero());
  }
  for (int i = model.nbodies() - 1; i >= 1; --i)
    if (model.parent(i) > 0) data.Ic[model.parent(i)] += data.Ic[i];
  const double M = model.totalMass();
  Vector3 h_total = Vector3::Zero();
  for (int i = 1; i < model.nbodies(); ++i)
    if (model.parent(i) == 0) h_total += data.Ic[i].first_moment;
  data.com = h_total / M;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    const double m = data.Ic[i].mass;
    const Vector3& h = data.Ic[i].first_moment;
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) {
      // A point p moves with v + ω × p: Σ m_b (v + ω × p_b) = m v − h × ω.
      data.Jcom.col(k) = (m * data.J.col(k).tail<3>() - h.cross(data.J.col(k).head<3>())) / M;
    }
  }
  return data.Jcom;
}

}  // namespace freefloat
