#pragma once
// Adaptive explicit Runge-Kutta: Dormand-Prince 5(4) with Hairer's PI step-size control
// (Hairer, Nørsett, Wanner, "Solving ODEs I", 2nd ed., §II.4-II.5 and their code DOPRI5).
#include "freefloat/integrate/integrator.hpp"

namespace freefloat {

/// Advances with the fifth-order solution and controls the step with the embedded
/// fourth-order one. The error norm is the RMS over the nq + nv components of
/// eᵢ / (atol + rtol · max(|xᵢ|, |x_newᵢ|)); a step is accepted when it is ≤ 1. The step
/// size carries over between calls, so that one call per control period stays cheap.
class DormandPrince5 final : public Integrator {
 public:
  /// rtol, atol ≥ 0 (not both 0), 0 ≤ hmin < hmax; step ≤ 0 asks for Hairer's initial step.
  explicit DormandPrince5(const IntegratorOptions& options);
  [[nodiscard]] IntegratorKind kind() const override { return IntegratorKind::DormandPrince5; }

  /// The next call starts with options().step again (or the automatic choice).
  void reset() override;

  /// s: the step the controller proposes for the next step (0 before the first call).
  [[nodiscard]] double stepSize() const { return h_; }

  static constexpr double kSafety = 0.9;      // Hairer's safe
  static constexpr double kMaxGrowth = 10.0;  // h_new / h ≤ 10 (Hairer's fac2)
  static constexpr double kMaxShrink = 0.2;   // h_new / h ≥ 0.2 (Hairer's fac1)
  static constexpr double kBeta = 0.04;       // PI controller's memory of the last error (Hairer's beta)

 private:
  void resize(int nq, int nv) override;
  void integrate(SecondOrderSystem& system, double t0, double t1, VectorX& x) override;
  /// Hairer's starting step (HINIT): one function evaluation.
  double initialStep(SecondOrderSystem& system, double t0, const VectorX& x, double span);
  /// RMS of e / (atol + rtol · max(|a|, |b|)).
  [[nodiscard]] double errorNorm(const VectorX& e, const VectorX& a, const VectorX& b) const;

  double h_ = 0.0;                            // proposed next step, kept between calls
  double err_old_ = 1e-4;                     // last accepted error (PI controller)
  VectorX k1_, k2_, k3_, k4_, k5_, k6_, k7_;  // (nq + nv) stage rates; k7 = f(x_new) (FSAL)
  VectorX xs_, x_new_, err_;                  // (nq + nv)
};

}  // namespace freefloat
