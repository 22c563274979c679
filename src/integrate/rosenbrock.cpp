#include "freefloat/integrate/rosenbrock.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "freefloat/multibody/configuration.hpp"

namespace freefloat {

Rosenbrock2::Rosenbrock2(const IntegratorOptions& options) : FixedStepIntegrator(options) {
  if (!(options.step > 0.0) || !std::isfinite(options.step))
    throw std::invalid_argument("rosenbrock2: expected step > 0 s, got " + std::to_string(options.step));
}

void Rosenbrock2::resize(int nq, int nv) {
  const int n = nq + nv;
  M_.resize(nv, nv);
  A_.resize(nv, nv);
  stiffness_.resize(nv);
  damping_.resize(nv);
  b_.resize(nv);
  f_.resize(n);
  k1_.resize(n);
  k2_.resize(n);
  xs_.resize(n);
  llt_ = Eigen::LLT<MatrixX>(nv);
  q_of_v_.assign(static_cast<std::size_t>(nv), -1);
}

void Rosenbrock2::solveW(const Model& model, const VectorX& x, double gh, const VectorX& r, VectorX& out) {
  const int nq = this->nq(), nv = this->nv();
  // Second block row times M: (M + γh D + γ²h² K) b = M r₂ − γh K_q r₁ (K_q E = K on 1-DOF joints).
  b_.noalias() = M_ * r.tail(nv);
  for (int i = 0; i < nv; ++i)
    if (q_of_v_[i] >= 0) b_[i] -= gh * stiffness_[i] * r[q_of_v_[i]];
  llt_.solveInPlace(b_);
  // First block row: a − γh E b = r₁, and E b = configurationRate(q, b) (linear in v).
  configurationRate(model, x.head(nq), b_, out.head(nq));
  out.head(nq) = r.head(nq) + gh * out.head(nq);
  out.tail(nv) = b_;
}

void Rosenbrock2::step(SecondOrderSystem& system, double t, double h, VectorX& x) {
  const Model& model = system.model();
  const int nq = this->nq(), nv = this->nv();
  for (int i = 1; i < model.nbodies(); ++i) {  // K_q's sparsity: q index of each velocity index (cheap)
    const Joint& j = model.joint(i);
    if (j.nq == j.nv)
      for (int c = 0; c < j.nv; ++c) q_of_v_[j.idx_v + c] = j.idx_q + c;
  }
  const double gh = kGamma * h;
  system.stiffApproximation(x.head(nq), x.tail(nv), M_, stiffness_, damping_);
  ++stats_.jacobian_evaluations;
  A_ = M_;
  A_.diagonal() += gh * damping_ + (gh * gh) * stiffness_;
  llt_.compute(A_);
  if (llt_.info() != Eigen::Success) {
    // Two different causes, told apart so that the hint is the right one.
    std::ostringstream os;
    os << "rosenbrock2: M + γh D + γ²h² K ";
    if (!A_.allFinite() || !x.allFinite())
      os << "is not finite at t = " << t
         << " s (the state or the model's numbers overflowed: a mass, length or inertia past a physical "
            "range?)";
    else
      os << "is not positive definite at t = " << t
         << " s (negative stiffness or damping from stiffApproximation?)";
    throw IntegrationError(os.str(), t, -1);
  }
  rate(system, t, x, f_);
  solveW(model, x, gh, f_, k1_);  // W k₁ = f(xₙ)
  xs_ = x + h * k1_;
  rate(system, t + h, xs_, f_);
  f_ -= 2.0 * k1_;
  solveW(model, x, gh, f_, k2_);  // W k₂ = f(xₙ + h k₁) − 2 k₁
  x += (1.5 * h) * k1_ + (0.5 * h) * k2_;
}

}  // namespace freefloat
