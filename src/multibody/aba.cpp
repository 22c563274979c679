#include "freefloat/multibody/aba.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "joint_motion.hpp"
#include "mimic_projection.hpp"
#include "rotor.hpp"

namespace freefloat {

namespace {
/// The spatial wrench S τ of a free-flyer's generalised forces τ = [force; moment].
inline Force freeFlyerWrench(const Eigen::Ref<const VectorX>& tau, int idx_v) {
  return {tau.segment<3>(idx_v + 3), tau.segment<3>(idx_v)};
}

/// IA −= U Uᵀ / D, the rank-1 update of a 1-DOF joint.
inline void subtractOuter(Matrix6& IA, const Vector6& u, double inv_d) {
  IA.noalias() -= (inv_d * u) * u.transpose();
}
}  // namespace

const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   std::span<const Force> external) {
  // A follower couples its leader's column to another branch (or to itself, twice): no
  // articulated-body recursion over the tree holds that. The reduced M and bias instead.
  if (model.hasMimic()) [[unlikely]]
    return detail::reducedForwardDynamics(model, data, q, v, tau, external);
  const int n = model.nbodies();
  const bool has_external = !external.empty();
  data.v[0] = Motion::Zero();

  // Pass 1, outbound: velocities, velocity-product accelerations, rigid-body inertias and
  // bias forces of the isolated bodies.
  for (int i = 1; i < n; ++i) {
    const Joint& j = model.joint(i);
    jointPlacement(j, q.data() + j.idx_q, data.X_parent[i]);
    const detail::JointMotion jm = detail::jointMotion(j, q, v, data.S[i]);
    const Motion v_parent = data.X_parent[i].actInv(data.v[j.parent]);
    data.v[i] = v_parent + jm.vJ;
    data.c[i] = jm.cJ + data.v[i].cross(jm.vJ);
    const Inertia& I = model.inertia(i);
    data.IA[i] = I.matrix();
    data.pA[i] = crossForce(data.v[i], I * data.v[i]);
    if (has_external) data.pA[i] -= external[i];
    if (j.hasRotor()) data.f_rotor[i] = detail::rotorBiasForce(j, v_parent, v[j.idx_v]);
  }

  // Pass 2, inbound: articulated inertias and bias forces. A rotor shares its joint's DOF
  // and rides on the parent: it joins the joint's U and D, and the parent's IA and pA.
  for (int i = n - 1; i >= 1; --i) {
    const Joint& j = model.joint(i);
    Matrix6& IA = data.IA[i];
    const Vector6 pA = data.pA[i].vector();
    if (j.nv == 1) {
      // S = [a; 0] (revolute) or [0; a] (prismatic): U = IA S takes three columns only.
      const bool revolute = j.type == JointType::Revolute;
      Vector6 U = revolute ? Vector6(IA.leftCols<3>() * j.axis) : Vector6(IA.rightCols<3>() * j.axis);
      double D = (revolute ? U.head<3>() : U.tail<3>()).dot(j.axis) + j.armature;
      const double u = tau[j.idx_v] - (revolute ? pA.head<3>() : pA.tail<3>()).dot(j.axis);
      if (j.hasRotor()) {
        const double N = j.gear_ratio, Jm = j.rotor_inertia;
        D += N * N * Jm;
        U.head<3>() += (N * Jm) * j.axis;
      }
      const double inv_d = 1.0 / D;
      data.U[i].col(0) = U;
      data.Dinv[i](0, 0) = inv_d;
      data.u[i][0] = u;
      if (j.parent > 0) {
        if (j.hasRotor()) IA.topLeftCorner<3, 3>() += j.rotor_inertia * j.axis * j.axis.transpose();
        subtractOuter(IA, U, inv_d);
        Vector6 pa = pA + IA * data.c[i].vector() + (u * inv_d) * U;
        if (j.hasRotor()) pa += data.f_rotor[i].vector();
        data.IA[j.parent] += inertiaInParent(data.X_parent[i], IA);
        data.pA[j.parent] += data.X_parent[i].act(Force(pa));
      }
    } else if (j.type == JointType::FreeFlyer) {
      // S is square (a permutation): the child passes no articulated inertia to its parent
      // (IA − U D⁻¹ Uᵀ = 0) and exactly the joint wrench S τ as its bias force.
      if (j.parent > 0) data.pA[j.parent] += data.X_parent[i].act(freeFlyerWrench(tau, j.idx_v));
    } else {
      const int k = j.nv;
      const auto S = data.S[i].leftCols(k);
      auto U = data.U[i].leftCols(k);
      U.noalias() = IA * S;
      auto Dinv = data.Dinv[i].topLeftCorner(k, k);
      if (k == 3) {
        const Eigen::Matrix3d D = S.transpose() * U;
        Dinv = D.inverse();
      } else {
        const Matrix6 D = S.transpose() * U;
        Dinv = D.llt().solve(Matrix6::Identity());
      }
      auto u = data.u[i].head(k);
      u.noalias() = tau.segment(j.idx_v, k) - S.transpose() * pA;
      if (j.parent > 0) {
        IA.noalias() -= U * Dinv * U.transpose();
        const Vector6 pa = pA + IA * data.c[i].vector() + U * (Dinv * u);
        data.IA[j.parent] += inertiaInParent(data.X_parent[i], IA);
        data.pA[j.parent] += data.X_parent[i].act(Force(pa));
      }
    }
  }

  // Pass 3, outbound: accelerations. Gravity enters as an upward acceleration of the world.
  data.a[0] = Motion(Vector3::Zero(), -model.gravity());
  for (int i = 1; i < n; ++i) {
    const Joint& j = model.joint(i);
    const Motion a_prime = data.X_parent[i].actInv(data.a[j.parent]) + data.c[i];
    const Vector6 ap = a_prime.vector();
    if (j.nv == 1) {
      const double qdd = data.Dinv[i](0, 0) * (data.u[i][0] - data.U[i].col(0).dot(ap));
      data.qdd[j.idx_v] = qdd;
      data.a[i] = a_prime + qdd * jointAxisMotion(j);
    } else if (j.type == JointType::FreeFlyer) {
      // IA a + pA = S τ, one 6×6 Cholesky solve; q̈ = Sᵀ (a − a′) = [linear; angular].
      const Motion a(Vector6(data.IA[i].llt().solve((freeFlyerWrench(tau, j.idx_v) - data.pA[i]).vector())));
      data.qdd.segment<3>(j.idx_v) = a.linear - a_prime.linear;
      data.qdd.segment<3>(j.idx_v + 3) = a.angular - a_prime.angular;
      data.a[i] = a;
    } else {
      const int k = j.nv;
      auto qdd = data.qdd.segment(j.idx_v, k);
      qdd.noalias() =
          data.Dinv[i].topLeftCorner(k, k) * (data.u[i].head(k) - data.U[i].leftCols(k).transpose() * ap);
      data.a[i] = a_prime + Motion(Vector6(data.S[i].leftCols(k) * qdd));
    }
  }
  return data.qdd;
}

}  // namespace freefloat
