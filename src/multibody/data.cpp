#include "freefloat/multibody/data.hpp"

namespace freefloat {

Data::Data(const Model& model) {
  const auto n = static_cast<std::size_t>(model.nbodies());
  const Eigen::Index nv = model.nv();
  X_parent.assign(n, Transform::Identity());
  X_world.assign(n, Transform::Identity());
  v.assign(n, Motion::Zero());
  a.assign(n, Motion::Zero());
  c.assign(n, Motion::Zero());
  f.assign(n, Force::Zero());
  f_rotor.assign(n, Force::Zero());
  S.assign(n, Matrix6::Zero());
  IA.assign(n, Matrix6::Zero());
  pA.assign(n, Force::Zero());
  U.assign(n, Matrix6::Zero());
  Dinv.assign(n, Matrix6::Zero());
  u.assign(n, Vector6::Zero());
  Ic.assign(n, Inertia::Zero());
  J = Matrix6X::Zero(6, nv);
  F.setZero(6, nv);
  M = MatrixX::Zero(nv, nv);
  tau = VectorX::Zero(nv);
  qdd = VectorX::Zero(nv);
  nle = VectorX::Zero(nv);
  g = VectorX::Zero(nv);
  tmp_v = VectorX::Zero(nv);
  tmp_zero = VectorX::Zero(nv);
  sin_q = VectorX::Zero(model.nq());
  cos_q = VectorX::Zero(model.nq());
  llt = Eigen::LLT<MatrixX>(nv);
  fext_zero.assign(n, Force::Zero());
  Jframe = Matrix6X::Zero(6, nv);
  Jcom = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nv);
  if (model.hasMimic()) {
    const Model& full = model.independentModel();
    independent.emplace_back(full);
    q_independent = full.neutralConfiguration();
    v_independent = VectorX::Zero(full.nv());
    a_independent = VectorX::Zero(full.nv());
  }
}

}  // namespace freefloat
