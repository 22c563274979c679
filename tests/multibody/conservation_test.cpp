// A free-floating tree driven by internal joint torques only conserves linear and angular
// momentum; with neither friction nor input it also conserves energy. Integrated with
// classical RK4 over 10 s; tolerances follow from RK4's fourth order (checked by halving h).
#include <gtest/gtest.h>

#include <cmath>

#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "test_support.hpp"

namespace freefloat {
namespace {

struct Drift {
  double linear = 0, angular = 0, energy = 0;  // max |x(t) − x(0)| / scale over the run
};

/// RK4 on x = (q, v) in q's ambient coordinates, quaternions renormalised after each step
/// (the projection moves q by O(h⁵), within RK4's local error).
Drift simulate(const Model& model, VectorX q, VectorX v, double h, double duration, bool drive) {
  Data data(model);
  const int nq = model.nq(), nv = model.nv();
  auto torque = [&](double t, VectorX& tau) {  // internal: joint torques, none on the root
    tau.setZero();
    if (!drive) return;
    for (int i = 1; i < model.nbodies(); ++i) {
      const Joint& j = model.joint(i);
      if (j.parent != 0 && j.nv == 1) tau[j.idx_v] = 0.5 * std::sin(2.0 * t + i);
    }
  };
  VectorX tau(nv), tau_p(nv);
  auto rate = [&](double t, const VectorX& qq, const VectorX& vv, VectorX& dq, VectorX& dv) {
    torque(t, tau);
    passiveJointForces(model, qq, vv, tau_p);
    configurationRate(model, qq, vv, dq);
    dv = aba(model, data, qq, vv, tau + tau_p);
  };
  const Force h0 = momentum(model, data, q, v);
  const double E0 = kineticEnergy(model, data, q, v) + potentialEnergy(model, data, q);
  const double p_scale = std::max(1.0, h0.linear.norm()), L_scale = std::max(1.0, h0.angular.norm());
  const double E_scale = std::max(1.0, std::abs(E0));
  VectorX k1q(nq), k2q(nq), k3q(nq), k4q(nq), k1v(nv), k2v(nv), k3v(nv), k4v(nv), qs(nq), vs(nv);
  Drift d;
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int n = 0; n < steps; ++n) {
    const double t = n * h;
    rate(t, q, v, k1q, k1v);
    qs = q + 0.5 * h * k1q;
    vs = v + 0.5 * h * k1v;
    rate(t + 0.5 * h, qs, vs, k2q, k2v);
    qs = q + 0.5 * h * k2q;
    vs = v + 0.5 * h * k2v;
    rate(t + 0.5 * h, qs, vs, k3q, k3v);
    qs = q + h * k3q;
    vs = v + h * k3v;
    rate(t + h, qs, vs, k4q, k4v);
    q += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    normalize(model, q);
    const Force hn = momentum(model, data, q, v);
    d.linear = std::max(d.linear, (hn.linear - h0.linear).norm() / p_scale);
    d.angular = std::max(d.angular, (hn.angular - h0.angular).norm() / L_scale);
    if (!drive) {
      const double E = kineticEnergy(model, data, q, v) + potentialEnergy(model, data, q);
      d.energy = std::max(d.energy, std::abs(E - E0) / E_scale);
    }
  }
  return d;
}

Model floatingTree(unsigned seed, const Vector3& gravity = Vector3(0, 0, -9.81)) {
  RandomTreeOptions o;
  o.gravity = gravity;
  o.max_stiffness = 20.0;  // springs slow enough for h = 1 ms (ω h ≪ 1) on light bodies
  o.root = JointType::FreeFlyer;
  o.bodies = 9;
  o.seed = seed;
  return randomTree(o);
}

// What RK4's fourth order promises when h is halved: errors fall 16-fold; we ask for 8
// (slack for the error constant's variation), unless both are at rounding level, where
// 10⁴ steps of ~1e-16 relative rounding accumulate to ≲ 1e-12 (random walk ~1e-14).
constexpr double kRounding = 1e-11;
// At h = 0.5 ms the fastest motions here (ω ≲ 20 rad/s) have (ω h)⁴/120 ≈ 1e-9 local error,
// ~1e-5 over 2·10⁴ steps: the relative drift the resolved runs must stay under.
constexpr double kResolved = 1e-5;
void expectFourthOrder(double coarse, double fine, const char* what) {
  if (coarse < kRounding) return;
  EXPECT_LT(fine, coarse / 8.0) << what << ": coarse " << coarse << ", fine " << fine;
}

TEST(Conservation, MomentumUnderInternalTorquesWithoutGravity) {
  for (unsigned seed : {1u, 2u}) {
    const Model model = floatingTree(seed, Vector3::Zero());  // gravity is an external force
    std::mt19937 rng(seed);
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = test::randomVector(model.nv(), rng, 0.5);
    const Drift coarse = simulate(model, q, v, 1e-3, 10.0, true);
    const Drift fine = simulate(model, q, v, 5e-4, 10.0, true);
    expectFourthOrder(coarse.linear, fine.linear, "linear momentum");
    expectFourthOrder(coarse.angular, fine.angular, "angular momentum");
    EXPECT_LT(fine.linear, kResolved);
    EXPECT_LT(fine.angular, kResolved);
  }
}

TEST(Conservation, EnergyWithoutFrictionOrInputUnderGravity) {
  // Gravity is conservative: total energy (with the springs of compliant joints) is kept.
  for (unsigned seed : {3u, 4u}) {
    const Model model = floatingTree(seed);
    std::mt19937 rng(seed);
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = test::randomVector(model.nv(), rng, 0.5);
    const Drift coarse = simulate(model, q, v, 1e-3, 10.0, false);
    const Drift fine = simulate(model, q, v, 5e-4, 10.0, false);
    expectFourthOrder(coarse.energy, fine.energy, "energy");
    EXPECT_LT(fine.energy, kResolved);
    // Under gravity the linear momentum grows by M g t; the angular one is not conserved.
  }
}

}  // namespace
}  // namespace freefloat
