#pragma once
// Small systems for the integrator tests, built from the engine: a kinematic tree moved by its
// own passive forces (springs, dampers, friction) under gravity, with its stiff linear part.
#include <cmath>
#include <limits>
#include <utility>

#include "freefloat/integrate/integrator.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/model_builder.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/sample_models.hpp"

namespace freefloat::test {

/// q̈ = ABA(q, v, τ_passive): no input, so energy changes only through dampers and friction.
class MultibodySystem : public SecondOrderSystem {
 public:
  explicit MultibodySystem(Model model) : model_(std::move(model)), data_(model_), tau_(model_.nv()) {}

  [[nodiscard]] const Model& model() const override { return model_; }

  void acceleration(double /*t*/, ConstVectorRef q, ConstVectorRef v, Eigen::Ref<VectorX> qdd) override {
    passiveJointForces(model_, q, v, tau_);
    qdd = aba(model_, data_, q, v, tau_);
  }

  /// M by CRBA; k and d of the compliant joints (d with their viscous friction).
  void stiffApproximation(ConstVectorRef q, ConstVectorRef /*v*/, Eigen::Ref<MatrixX> M,
                          Eigen::Ref<VectorX> k, Eigen::Ref<VectorX> d) override {
    M = crba(model_, data_, q);
    k.setZero();
    d.setZero();
    for (int i = 1; i < model_.nbodies(); ++i) {
      const Joint& j = model_.joint(i);
      if (j.nv != 1) continue;
      d[j.idx_v] = j.viscous_friction;
      if (j.compliance) {
        k[j.idx_v] = j.compliance->stiffness;
        d[j.idx_v] += j.compliance->damping;
      }
    }
  }

  Data& data() { return data_; }

 private:
  Model model_;
  Data data_;
  VectorX tau_;  // (nv)
};

inline JointSpec joint(const std::string& name, JointType type, const Vector3& axis,
                       const Vector3& at = Vector3::Zero()) {
  JointSpec s;
  s.name = name;
  s.type = type;
  s.axis = axis;
  s.placement = Transform(Matrix3::Identity(), at);
  return s;
}

inline Inertia rod(double m, double lc, double I_c) {  // centre of mass lc along x, I_c about z
  return Inertia::fromCenterOfMass(m, Vector3(lc, 0, 0), Vector3(I_c / 2, I_c, I_c).asDiagonal());
}

/// Two links swinging about z under gravity −y (tests/multibody/analytic_test.cpp's).
inline Model doublePendulum() {
  ModelBuilder b("double_pendulum");
  b.setGravity(Vector3(0, -9.81, 0));
  const int a =
      b.addBody("link1", 0, joint("j1", JointType::Revolute, Vector3::UnitZ()), rod(1.1, 0.4, 0.07));
  b.addBody("link2", a, joint("j2", JointType::Revolute, Vector3::UnitZ(), Vector3(0.9, 0, 0)),
            rod(0.8, 0.35, 0.03));
  return b.build();
}

/// A rigid body with unequal principal inertias on a free-flyer, no gravity: torque-free.
inline Model tumblingBody() {
  ModelBuilder b("tumbling_body");
  b.setGravity(Vector3::Zero());
  JointSpec root = joint("root", JointType::FreeFlyer, Vector3::UnitZ());
  b.addBody("body", 0, root,
            Inertia::fromCenterOfMass(2.0, Vector3::Zero(), Vector3(1.0, 2.0, 3.0).asDiagonal()));
  return b.build();
}

/// Initial state of the tumbling body: spin near the unstable middle axis, so that it flips.
inline std::pair<VectorX, VectorX> tumblingState(const Model& model) {
  VectorX q = model.neutralConfiguration(), v(6);
  q.segment<4>(3) = Eigen::Vector4d(0.1, -0.2, 0.3, 0.9).normalized();
  v << 0.2, -0.1, 0.05, 0.1, 1.5, 0.2;  // [linear; angular], body frame
  return {q, v};
}

/// A mass m on a spring k with damper d along x (a prismatic joint with JointCompliance).
inline Model springMass(double m, double k, double d) {
  ModelBuilder b("spring_mass");
  b.setGravity(Vector3::Zero());
  JointSpec s = joint("slider", JointType::Prismatic, Vector3::UnitX());
  s.compliance = JointCompliance{.stiffness = k, .damping = d, .rest = 0.0};
  b.addBody("mass", 0, s, Inertia::fromCenterOfMass(m, Vector3::Zero(), 0.1 * Matrix3::Identity()));
  return b.build();
}

/// Three sprung prismatic joints in series along x, y, x: a linear system with a full,
/// constant mass matrix (no rotation anywhere), so J = [[0, I], [−M⁻¹K, −M⁻¹D]] is exact.
inline Model prismaticChain() {
  ModelBuilder b("prismatic_chain");
  b.setGravity(Vector3::Zero());
  const Vector3 axes[3] = {Vector3::UnitX(), Vector3::UnitY(), Vector3::UnitX()};
  const double k[3] = {400.0, 900.0, 2500.0}, d[3] = {2.0, 0.5, 4.0}, m[3] = {1.5, 0.7, 0.4};
  int parent = 0;
  for (int i = 0; i < 3; ++i) {
    JointSpec s = joint("p" + std::to_string(i), JointType::Prismatic, axes[i], Vector3(0.1, 0.0, 0.0));
    s.compliance = JointCompliance{.stiffness = k[i], .damping = d[i], .rest = 0.0};
    parent = b.addBody("b" + std::to_string(i), parent, s,
                       Inertia::fromCenterOfMass(m[i], Vector3(0.05, 0.02, 0.0), 0.01 * Matrix3::Identity()));
  }
  return b.build();
}

/// A pendulum hanging from a sprung slider (an elastic pendulum): nonlinear, with a spring
/// whose K and M the W matrix sees while it misses gravity and Coriolis terms.
inline Model springPendulum() {
  ModelBuilder b("spring_pendulum");
  b.setGravity(Vector3(0, -9.81, 0));
  JointSpec s = joint("slider", JointType::Prismatic, Vector3::UnitY());
  s.compliance = JointCompliance{.stiffness = 60.0, .damping = 0.3, .rest = 0.0};
  const int c = b.addBody("carriage", 0, s,
                          Inertia::fromCenterOfMass(0.5, Vector3::Zero(), 0.01 * Matrix3::Identity()));
  b.addBody("link", c, joint("hinge", JointType::Revolute, Vector3::UnitZ()), rod(1.0, 0.5, 0.02));
  return b.build();
}

/// A floating tree with every joint kind and sprung joints (free-flyer root, planar joint).
inline Model floatingTree(unsigned seed) {
  RandomTreeOptions o;
  o.bodies = 6;
  o.root = JointType::FreeFlyer;
  o.max_stiffness = 50.0;
  o.seed = seed;
  return randomTree(o);
}

/// Solution of x'' = −ω² x (no damping) or with damping ratio ζ < 1, at time t: (x, ẋ).
inline std::pair<double, double> dampedOscillator(double omega, double zeta, double x0, double v0, double t) {
  const double wd = omega * std::sqrt(1.0 - zeta * zeta), s = zeta * omega;
  const double A = x0, B = (v0 + s * x0) / wd;
  const double e = std::exp(-s * t), c = std::cos(wd * t), sn = std::sin(wd * t);
  const double x = e * (A * c + B * sn);
  const double v = -s * x + e * wd * (-A * sn + B * c);
  return {x, v};
}

/// x = [q; v].
inline VectorX stack(const VectorX& q, const VectorX& v) {
  VectorX x(q.size() + v.size());
  x << q, v;
  return x;
}

/// (q, v) at T from (q0, v0) at 0, with one advance() call per `period`.
inline VectorX run(Integrator& integrator, SecondOrderSystem& system, VectorX q, VectorX v, double T,
                   double period) {
  const long n = std::lround(T / period);
  for (long i = 0; i < n; ++i)
    integrator.advance(system, static_cast<double>(i) * period, static_cast<double>(i + 1) * period, q, v);
  return stack(q, v);
}

inline std::unique_ptr<Integrator> make(IntegratorKind kind, double step, double rtol = 1e-6,
                                        double atol = 1e-9) {
  return makeIntegrator({.kind = kind, .step = step, .rtol = rtol, .atol = atol});
}

/// ∂f/∂x by central differences at step d, in the ambient coordinates the integrator steps: how
/// the conservation tests turn a state error into an invariant's first-order error.
template <class F>
MatrixX centralDifferenceJacobian(const F& f, const VectorX& x, double d = 1e-6) {
  const VectorX f0 = f(x);
  MatrixX J(f0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    VectorX xp = x, xm = x;
    xp[i] += d;
    xm[i] -= d;
    J.col(i) = (f(xp) - f(xm)) / (2 * d);
  }
  return J;
}

}  // namespace freefloat::test
