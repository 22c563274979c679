#pragma once
// The common face of the integrators: advance a SecondOrderSystem over one control period
// in the ambient coordinates x = [q; v], with its options, statistics, errors and factory.
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "freefloat/plant/second_order_system.hpp"

namespace freefloat {

enum class IntegratorKind : std::uint8_t {
  RungeKutta4,     ///< "rk4": classical fourth-order Runge-Kutta, fixed step (III.36-III.40)
  DormandPrince5,  ///< "dopri5": adaptive Dormand-Prince 5(4) (Hairer, Nørsett, Wanner)
  Rosenbrock2,     ///< "ros2": linearly implicit Rosenbrock-W, L-stable, fixed step (Verwer et al. 1999)
};

/// "rk4", "dopri5" or "ros2".
std::string_view toString(IntegratorKind kind);

/// The kind named by a scenario file. Throws std::invalid_argument listing the valid names.
IntegratorKind parseIntegratorKind(std::string_view name);

struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::RungeKutta4;
  double step = 1e-3;   ///< s: rk4 and ros2's step; dopri5's first trial step (≤ 0: automatic)
  double rtol = 1e-6;   ///< dopri5: relative tolerance per component of [q; v]
  double atol = 1e-9;   ///< dopri5: absolute tolerance, in the components' units
  double hmin = 1e-12;  ///< s: dopri5 fails below this step
  double hmax = std::numeric_limits<double>::infinity();  ///< s: dopri5's largest step
};

/// Counts since construction or resetStats().
struct IntegratorStats {
  long steps = 0;                 ///< accepted steps
  long rejected_steps = 0;        ///< steps retried with a smaller h (dopri5)
  long function_evaluations = 0;  ///< calls of SecondOrderSystem::acceleration
  long jacobian_evaluations = 0;  ///< calls of SecondOrderSystem::stiffApproximation (ros2)
};

/// A state that became non-finite, or a step size that underflowed: when and where.
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double time, int coordinate)
      : std::runtime_error(what), time_(time), coordinate_(coordinate) {}
  /// s: the time reached when it failed.
  [[nodiscard]] double time() const { return time_; }
  /// Index into x = [q; v] (q[i] is i, v[i] is nq + i) of the first bad coordinate, or −1.
  [[nodiscard]] int coordinate() const { return coordinate_; }

 private:
  double time_;
  int coordinate_;
};

/// Integrates ẋ = [configurationRate(q, v); q̈(t, q, v)] in the ambient coordinates of q and
/// projects q back onto the manifold (unit quaternions) after every step. Workspaces are sized
/// on the first call for a system size; later calls of that size do not allocate.
class Integrator {
 public:
  explicit Integrator(const IntegratorOptions& options);
  virtual ~Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// (q, v) at t0 → (q, v) at t1 ≥ t0. The system holds its inputs over the interval.
  /// Throws IntegrationError if the state becomes non-finite or the step underflows.
  void advance(SecondOrderSystem& system, double t0, double t1, VectorX& q, VectorX& v);

  /// Forgets what carries over between calls (dopri5's step size): after a discontinuity.
  virtual void reset() {}

  [[nodiscard]] virtual IntegratorKind kind() const = 0;
  [[nodiscard]] const IntegratorOptions& options() const { return options_; }
  [[nodiscard]] const IntegratorStats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

 protected:
  /// Sizes the method's workspace for x of nq + nv components.
  virtual void resize(int nq, int nv) = 0;
  /// Integrates x from t0 to t1 > t0 in place.
  virtual void integrate(SecondOrderSystem& system, double t0, double t1, VectorX& x) = 0;

  /// ẋ = [q̇; q̈] at (t, x): one function evaluation (III.41).
  void rate(SecondOrderSystem& system, double t, const VectorX& x, VectorX& xdot);
  /// Projects the quaternions of x's q part back to unit length.
  void project(const Model& model, VectorX& x) const;
  /// Throws IntegrationError naming time, coordinate and joint if x has a non-finite entry.
  void checkFinite(const Model& model, double t, const VectorX& x) const;
  /// The first non-finite entry of x, or −1.
  [[nodiscard]] static int firstNonFinite(const VectorX& x);
  /// "q[3] (joint 'elbow')" for index 3 of x.
  [[nodiscard]] std::string coordinateName(const Model& model, int index) const;

  [[nodiscard]] int nq() const { return nq_; }
  [[nodiscard]] int nv() const { return nv_; }

  IntegratorOptions options_;
  IntegratorStats stats_;

 private:
  int nq_ = -1, nv_ = -1;
  VectorX x_;  // (nq + nv) the state being integrated
};

/// A method with a fixed step: [t0, t1] is cut into ceil((t1 − t0) / step) equal steps.
class FixedStepIntegrator : public Integrator {
 public:
  using Integrator::Integrator;

  /// Number of equal steps no longer than `step` that cover [t0, t1]; a ratio within 1e-9
  /// of an integer counts as that integer (0.001 / 0.001 is one step, not two).
  [[nodiscard]] static long stepCount(double t0, double t1, double step);

 protected:
  /// One step of length h from (t, x), in place, before projection.
  virtual void step(SecondOrderSystem& system, double t, double h, VectorX& x) = 0;

 private:
  void integrate(SecondOrderSystem& system, double t0, double t1, VectorX& x) final;
};

/// The integrator `options.kind` names. Throws std::invalid_argument for invalid options.
std::unique_ptr<Integrator> makeIntegrator(const IntegratorOptions& options);

}  // namespace freefloat
