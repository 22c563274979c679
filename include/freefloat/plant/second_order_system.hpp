#pragma once
// What an integrator needs of a mechanical system: q̈ = f(t, q, v) on the configuration
// manifold of a Model, with the inputs held (zero-order hold) by the system itself.
#include "freefloat/multibody/kinematics.hpp"

namespace freefloat {

/// A second-order system ẋ = [q̇(q, v); q̈(t, q, v)] (III.41-III.42). The Plant is one; tests
/// use small ones. Integrators call it only through this interface.
class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  /// The configuration manifold: nq, nv, integrate, normalize (free-flyer quaternions).
  [[nodiscard]] virtual const Model& model() const = 0;

  /// q̈ (nv) at time t and state (q, v).
  virtual void acceleration(double t, ConstVectorRef q, ConstVectorRef v, Eigen::Ref<VectorX> qdd) = 0;

  /// The stiff, linear part of the forces, for linearly implicit (Rosenbrock-W) methods:
  /// M(q) (nv × nv), and diagonal generalised stiffness k and damping d (nv each; k[i] acts on
  /// the coordinate of the 1-DOF joint whose velocity index is i, zero elsewhere), so that
  /// ∂q̈/∂q ≈ −M⁻¹ diag(k) and ∂q̈/∂v ≈ −M⁻¹ diag(d). Any approximation keeps a W-method's order.
  virtual void stiffApproximation(ConstVectorRef q, ConstVectorRef v, Eigen::Ref<MatrixX> M,
                                  Eigen::Ref<VectorX> k, Eigen::Ref<VectorX> d) = 0;
};

}  // namespace freefloat
