#pragma once
// Classical fourth-order Runge-Kutta with a fixed step, as the thesis's simulator (III.36-III.40).
#include "freefloat/integrate/integrator.hpp"

namespace freefloat {

/// Four function evaluations per step; global error O(h⁴). Stable for h λ inside its
/// stability region: on the real axis down to −2.785, on the imaginary axis to ±2.828.
class RungeKutta4 final : public FixedStepIntegrator {
 public:
  /// options.step > 0 is the step.
  explicit RungeKutta4(const IntegratorOptions& options);
  [[nodiscard]] IntegratorKind kind() const override { return IntegratorKind::RungeKutta4; }

 private:
  void resize(int nq, int nv) override;
  void step(SecondOrderSystem& system, double t, double h, VectorX& x) override;

  VectorX k1_, k2_, k3_, k4_, xs_;  // (nq + nv) stage rates and the stage state
};

}  // namespace freefloat
