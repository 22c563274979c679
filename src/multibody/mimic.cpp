#include "freefloat/multibody/mimic.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/rnea.hpp"

#include "mimic_projection.hpp"

namespace freefloat {

void expandConfiguration(const Model& model, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> q_full) {
  if (!model.hasMimic()) {
    q_full = q;
    return;
  }
  const MimicMap& map = model.mimicMap();
  for (std::size_t k = 0; k < map.q_index.size(); ++k)
    q_full[static_cast<Eigen::Index>(k)] = map.q_factor[k] * q[map.q_index[k]] + map.q_offset[k];
}

void expandVelocity(const Model& model, const Eigen::Ref<const VectorX>& v, Eigen::Ref<VectorX> v_full) {
  if (!model.hasMimic()) {
    v_full = v;
    return;
  }
  const MimicMap& map = model.mimicMap();
  for (std::size_t k = 0; k < map.v_index.size(); ++k)
    v_full[static_cast<Eigen::Index>(k)] = map.v_factor[k] * v[map.v_index[k]];
}

void projectForce(const Model& model, const Eigen::Ref<const VectorX>& tau_full, Eigen::Ref<VectorX> tau) {
  if (!model.hasMimic()) {
    tau = tau_full;
    return;
  }
  const MimicMap& map = model.mimicMap();
  tau.setZero();
  for (std::size_t k = 0; k < map.v_index.size(); ++k)
    tau[map.v_index[k]] += map.v_factor[k] * tau_full[static_cast<Eigen::Index>(k)];
}

MatrixX mimicVelocityMap(const Model& model) {
  if (!model.hasMimic()) return MatrixX::Identity(model.nv(), model.nv());
  const MimicMap& map = model.mimicMap();
  MatrixX G = MatrixX::Zero(model.independentModel().nv(), model.nv());
  for (std::size_t k = 0; k < map.v_index.size(); ++k)
    G(static_cast<Eigen::Index>(k), map.v_index[k]) = map.v_factor[k];
  return G;
}

JointLimits coupledLimits(const Model& model, int joint) {
  JointLimits out = model.joint(joint).limits;
  if (!model.hasMimic()) return out;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& f = model.joint(i);
    if (!f.mimic || f.mimic->leader != joint) continue;
    const double m = f.mimic->multiplier, c = f.mimic->offset;
    double lo = (f.limits.lower - c) / m, hi = (f.limits.upper - c) / m;
    if (m < 0.0) std::swap(lo, hi);
    out.lower = std::max(out.lower, lo);
    out.upper = std::min(out.upper, hi);
    out.velocity = std::min(out.velocity, f.limits.velocity / std::abs(m));
  }
  return out;
}

namespace detail {

Data& expandConfiguration(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q) {
  freefloat::expandConfiguration(model, q, data.q_independent);
  return data.independent.front();
}

void copyBodies(const Data& from, Data& to) {
  to.X_parent = from.X_parent;
  to.X_world = from.X_world;
  to.v = from.v;
  to.a = from.a;
  to.f = from.f;
}

void projectMatrix(const Model& model, const MatrixX& M_full, MatrixX& M) {
  const MimicMap& map = model.mimicMap();
  M.setZero();
  const auto n = static_cast<Eigen::Index>(map.v_index.size());
  for (Eigen::Index b = 0; b < n; ++b) {
    const int rb = map.v_index[static_cast<std::size_t>(b)];
    const double fb = map.v_factor[static_cast<std::size_t>(b)];
    for (Eigen::Index a = 0; a < n; ++a)
      M(map.v_index[static_cast<std::size_t>(a)], rb) +=
          map.v_factor[static_cast<std::size_t>(a)] * fb * M_full(a, b);
  }
}

void projectColumns(const Model& model, const Matrix6X& J_full, Eigen::Ref<Matrix6X> J) {
  const MimicMap& map = model.mimicMap();
  J.setZero();
  for (std::size_t k = 0; k < map.v_index.size(); ++k)
    J.col(map.v_index[k]) += map.v_factor[k] * J_full.col(static_cast<Eigen::Index>(k));
}

const VectorX& reducedForwardDynamics(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q,
                                      const Eigen::Ref<const VectorX>& v,
                                      const Eigen::Ref<const VectorX>& tau, std::span<const Force> external) {
  crba(model, data, q);
  rnea(model, data, q, v, data.tmp_zero, RneaOptions{.external = external});
  data.llt.compute(data.M);
  data.qdd = tau - data.tau;
  data.llt.solveInPlace(data.qdd);
  // The bodies' accelerations as ABA leaves them: gravity as an upward acceleration of the world.
  forwardKinematics(model, data, q, v, data.qdd);
  const Motion a_world(Vector3::Zero(), -model.gravity());
  for (int i = 1; i < model.nbodies(); ++i) data.a[i] += data.X_world[i].actInv(a_world);
  return data.qdd;
}

}  // namespace detail

}  // namespace freefloat
