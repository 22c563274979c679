#pragma once
// Linearly implicit Rosenbrock-W method ROS2 (Verwer, Spee, Blom, Hundsdorfer, SIAM J. Sci.
// Comput. 20 (1999) 1456) for the stiff sensor spring: L-stable, second order for any
// approximation of the Jacobian, one nv × nv Cholesky factorisation per step.
#include <vector>

#include <Eigen/Cholesky>

#include "freefloat/integrate/integrator.hpp"

namespace freefloat {

/// With W = I − γ h J and γ = 1 + 1/√2:
///   W k₁ = f(xₙ),  W k₂ = f(xₙ + h k₁) − 2 k₁,  xₙ₊₁ = xₙ + 3/2 h k₁ + 1/2 h k₂.
/// J = [[0, E(q)], [−M⁻¹ K, −M⁻¹ D]] from SecondOrderSystem::stiffApproximation at xₙ, E = ∂q̇/∂v
/// (exact: configurationRate is linear in v). W [a; b] = [r₁; r₂] is solved by eliminating a:
///   (M + γh D + γ²h² K) b = M r₂ − γh K_q r₁,   a = r₁ + γh E b,
/// where K_q takes the q-increment of the 1-DOF (or planar) joint whose velocity index is i to
/// k[i]; stiffness on free-flyer coordinates is ignored (the interface puts none there).
class Rosenbrock2 final : public FixedStepIntegrator {
 public:
  static constexpr double kGamma = 1.7071067811865475244;  // 1 + 1/√2: L-stable (R(∞) = 0)

  /// options.step > 0 is the step.
  explicit Rosenbrock2(const IntegratorOptions& options);
  [[nodiscard]] IntegratorKind kind() const override { return IntegratorKind::Rosenbrock2; }

 private:
  void resize(int nq, int nv) override;
  void step(SecondOrderSystem& system, double t, double h, VectorX& x) override;
  /// out = W⁻¹ r with the factorisation of the current step (out and r distinct).
  void solveW(const Model& model, const VectorX& x, double gh, const VectorX& r, VectorX& out);

  std::vector<int> q_of_v_;          // (nv) q index of velocity index i (−1 on free-flyer coordinates)
  MatrixX M_, A_;                    // (nv × nv) mass matrix, M + γh D + γ²h² K
  VectorX stiffness_, damping_, b_;  // (nv)
  VectorX f_, k1_, k2_, xs_;         // (nq + nv)
  Eigen::LLT<MatrixX> llt_;          // of A_
};

}  // namespace freefloat
