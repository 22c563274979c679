#include "freefloat/integrate/integrator.hpp"

#include <cmath>
#include <sstream>

#include "freefloat/integrate/dormand_prince.hpp"
#include "freefloat/integrate/rosenbrock.hpp"
#include "freefloat/integrate/runge_kutta4.hpp"
#include "freefloat/multibody/configuration.hpp"

namespace freefloat {

std::string_view toString(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::RungeKutta4:
      return "rk4";
    case IntegratorKind::DormandPrince5:
      return "dopri5";
    case IntegratorKind::Rosenbrock2:
      return "rosenbrock2";
  }
  return "unknown";
}

IntegratorKind parseIntegratorKind(std::string_view name) {
  for (auto kind : {IntegratorKind::RungeKutta4, IntegratorKind::DormandPrince5, IntegratorKind::Rosenbrock2})
    if (name == toString(kind)) return kind;
  if (name == "ros2") return IntegratorKind::Rosenbrock2;  // the name it had first, still read
  throw std::invalid_argument("unknown integrator '" + std::string(name) +
                              "': expected one of rk4, dopri5, rosenbrock2 (or ros2)");
}

Integrator::Integrator(const IntegratorOptions& options) : options_(options) {}

void Integrator::advance(SecondOrderSystem& system, double t0, double t1, VectorX& q, VectorX& v) {
  const Model& model = system.model();
  if (q.size() != model.nq() || v.size() != model.nv()) {
    std::ostringstream os;
    os << toString(kind()) << ": expected q of size " << model.nq() << " and v of size " << model.nv()
       << ", got " << q.size() << " and " << v.size();
    throw std::invalid_argument(os.str());
  }
  if (!(t1 >= t0)) {
    std::ostringstream os;
    os << toString(kind()) << ": expected t1 >= t0, got t0 = " << t0 << " s, t1 = " << t1 << " s";
    throw std::invalid_argument(os.str());
  }
  if (model.nq() != nq_ || model.nv() != nv_) {  // the only allocations: a new system size
    nq_ = model.nq();
    nv_ = model.nv();
    x_.resize(nq_ + nv_);
    resize(nq_, nv_);
  }
  if (t1 == t0) return;
  x_.head(nq_) = q;
  x_.tail(nv_) = v;
  checkFinite(model, t0, x_);
  integrate(system, t0, t1, x_);
  q = x_.head(nq_);
  v = x_.tail(nv_);
}

void Integrator::rate(SecondOrderSystem& system, double t, const VectorX& x, VectorX& xdot) {
  const Model& model = system.model();
  configurationRate(model, x.head(nq_), x.tail(nv_), xdot.head(nq_));  // III.41: q̇ from v
  system.acceleration(t, x.head(nq_), x.tail(nv_), xdot.tail(nv_));    // III.42: q̈
  ++stats_.function_evaluations;
}

void Integrator::project(const Model& model, VectorX& x) const { normalize(model, x.head(nq_)); }

int Integrator::firstNonFinite(const VectorX& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) return static_cast<int>(i);
  return -1;
}

std::string Integrator::coordinateName(const Model& model, int index) const {
  const bool is_q = index < nq_;
  const int local = is_q ? index : index - nq_;
  std::ostringstream os;
  os << (is_q ? "q[" : "v[") << local << "]";
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    const int first = is_q ? j.idx_q : j.idx_v, count = is_q ? j.nq : j.nv;
    if (local >= first && local < first + count) os << " (joint '" << j.name << "')";
  }
  return os.str();
}

void Integrator::checkFinite(const Model& model, double t, const VectorX& x) const {
  const int bad = firstNonFinite(x);
  if (bad < 0) return;
  std::ostringstream os;
  os << toString(kind()) << ": state non-finite at t = " << t << " s: " << coordinateName(model, bad) << " = "
     << x[bad];
  throw IntegrationError(os.str(), t, bad);
}

long FixedStepIntegrator::stepCount(double t0, double t1, double step) {
  const double ratio = (t1 - t0) / step;
  return std::max(1L, static_cast<long>(std::ceil(ratio - 1e-9 * std::max(1.0, ratio))));
}

void FixedStepIntegrator::integrate(SecondOrderSystem& system, double t0, double t1, VectorX& x) {
  const Model& model = system.model();
  const long n = stepCount(t0, t1, options_.step);
  const double h = (t1 - t0) / static_cast<double>(n);
  for (long i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * h;
    step(system, t, h, x);
    project(model, x);  // the projection moves q by O(h^(p+1)): the order is kept
    ++stats_.steps;
    checkFinite(model, i + 1 == n ? t1 : t + h, x);
  }
}

std::unique_ptr<Integrator> makeIntegrator(const IntegratorOptions& options) {
  switch (options.kind) {
    case IntegratorKind::RungeKutta4:
      return std::make_unique<RungeKutta4>(options);
    case IntegratorKind::DormandPrince5:
      return std::make_unique<DormandPrince5>(options);
    case IntegratorKind::Rosenbrock2:
      return std::make_unique<Rosenbrock2>(options);
  }
  throw std::invalid_argument("makeIntegrator: unknown integrator kind");
}

}  // namespace freefloat
