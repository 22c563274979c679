#pragma once
// The workspace the algorithms write into. Allocated once for a Model; no algorithm
// allocates after that (tests/multibody/no_allocation_test.cpp proves it).
#include <vector>

#include <Eigen/Cholesky>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

struct Data {
  explicit Data(const Model& model);

  // Kinematics, per body (nbodies); index 0 is the world.
  std::vector<Transform> X_parent;  ///< X_λ(i),i: body i in its parent
  std::vector<Transform> X_world;   ///< X_W,i: body i in the world
  std::vector<Motion> v;            ///< body spatial velocity, body coordinates
  std::vector<Motion> a;            ///< body spatial acceleration, body coordinates
  std::vector<Motion> c;            ///< velocity-product acceleration (ABA)
  std::vector<Force> f;             ///< body force, body coordinates (RNEA)
  std::vector<Force> f_rotor;       ///< wrench of joint i's drive rotor, body i coordinates
  std::vector<Matrix6> S;           ///< motion subspace of multi-DOF joints (6 × nv_i used)

  // Articulated-body quantities (ABA), per body.
  std::vector<Matrix6> IA;    ///< articulated inertia, body coordinates
  std::vector<Force> pA;      ///< articulated bias force
  std::vector<Matrix6> U;     ///< IA S (+ rotor), 6 × nv_i used
  std::vector<Matrix6> Dinv;  ///< (Sᵀ IA S)⁻¹, nv_i × nv_i used
  std::vector<Vector6> u;     ///< τ − Sᵀ pA, nv_i used

  // Composite and whole-tree quantities.
  std::vector<Inertia> Ic;  ///< composite inertia of subtree i, world coordinates
  Matrix6X J;               ///< (6 × nv) joint motion axes in world coordinates
  /// (6 × nv) CRBA's I_c,k S_k per column, world coordinates; row-major, so that a column of M
  /// is six axpys over contiguous rows.
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor> F;
  MatrixX M;                     ///< (nv × nv) joint-space mass matrix, full and symmetric
  VectorX tau;                   ///< (nv) RNEA output
  VectorX qdd;                   ///< (nv) forward-dynamics output
  VectorX nle;                   ///< (nv) nonlinear effects n̂ (III.87)
  VectorX g;                     ///< (nv) generalised gravity (III.75)
  VectorX tmp_v;                 ///< (nv) scratch
  VectorX tmp_zero;              ///< (nv) zeros, for algorithms that call RNEA with q̇ = 0
  VectorX sin_q, cos_q;          ///< (nq) sin and cos of every entry of q (CRBA, in one vector loop)
  Eigen::LLT<MatrixX> llt;       ///< Cholesky factor of M (CRBA + Cholesky dynamics)
  std::vector<Force> fext_zero;  ///< (nbodies) zeros

  Vector3 com = Vector3::Zero();                  ///< centre of mass of the whole tree, world
  Matrix6X Jframe;                                ///< (6 × nv) scratch for frame Jacobians
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jcom;  ///< (3 × nv) centre-of-mass Jacobian

  /// For a model with mimic joints: the workspace of model.independentModel(), which the
  /// algorithms run on before projecting onto the model's coordinates (docs/mimic.md), and the
  /// expanded q, v, a. Empty otherwise; a vector (of one) so that Data copies deeply.
  std::vector<Data> independent;
  VectorX q_independent, v_independent, a_independent;
};

}  // namespace freefloat
