// Closed-form cases: simple and double pendulum, a planar two-body floating system, and a
// single rotor on a turning base (the gyroscopic term of III.59).
#include <gtest/gtest.h>

#include <cmath>

#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "test_support.hpp"

namespace freefloat {
namespace {

constexpr double kExact = 1e-12;  // closed forms are evaluated with a few dozen flops
constexpr double g0 = 9.81;

Inertia rod(double m, double lc, double I_c) {  // centre of mass lc along x, I_c about z
  return Inertia::fromCenterOfMass(m, Vector3(lc, 0, 0), Vector3(I_c / 2, I_c, I_c).asDiagonal());
}

JointSpec revoluteZ(const std::string& name, const Vector3& at) {
  JointSpec s;
  s.name = name;
  s.type = JointType::Revolute;
  s.axis = Vector3::UnitZ();
  s.placement = Transform(Matrix3::Identity(), at);
  return s;
}

TEST(Analytic, SimplePendulum) {
  // Links along x at θ = 0, gravity −y: M = I + m lc², g(θ) = m g lc cos θ.
  const double m = 1.3, lc = 0.7, I = 0.05;
  ModelBuilder b("pendulum");
  b.setGravity(Vector3(0, -g0, 0));
  b.addBody("link", 0, revoluteZ("j", Vector3::Zero()), rod(m, lc, I));
  const Model model = b.build();
  Data data(model);
  for (double th : {-2.0, -0.3, 0.0, 0.9, 2.5}) {
    VectorX q(1), v(1), tau(1);
    q << th;
    v << 1.7;
    tau << 0.4;
    const double M = I + m * lc * lc;
    const double gq = m * g0 * lc * std::cos(th);
    EXPECT_NEAR(crba(model, data, q)(0, 0), M, kExact);
    EXPECT_NEAR(generalizedGravity(model, data, q)[0], gq, kExact);
    EXPECT_NEAR(aba(model, data, q, v, tau)[0], (tau[0] - gq) / M, kExact);
  }
}

TEST(Analytic, DoublePendulum) {
  const double m1 = 1.1, m2 = 0.8, l1 = 0.9, lc1 = 0.4, lc2 = 0.35, I1 = 0.07, I2 = 0.03;
  ModelBuilder b("double_pendulum");
  b.setGravity(Vector3(0, -g0, 0));
  const int a = b.addBody("link1", 0, revoluteZ("j1", Vector3::Zero()), rod(m1, lc1, I1));
  b.addBody("link2", a, revoluteZ("j2", Vector3(l1, 0, 0)), rod(m2, lc2, I2));
  const Model model = b.build();
  Data data(model);
  std::mt19937 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = test::randomVector(2, rng, 3.0), v = test::randomVector(2, rng, 2.0);
    const VectorX qdd = test::randomVector(2, rng, 2.0);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    Eigen::Matrix2d M;
    M(0, 0) = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    M(0, 1) = M(1, 0) = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    M(1, 1) = I2 + m2 * lc2 * lc2;
    const double h = m2 * l1 * lc2 * s2;
    const Eigen::Vector2d C(-h * (2 * v[0] * v[1] + v[1] * v[1]), h * v[0] * v[0]);
    const Eigen::Vector2d G(
        (m1 * lc1 + m2 * l1) * g0 * std::cos(q[0]) + m2 * lc2 * g0 * std::cos(q[0] + q[1]),
        m2 * lc2 * g0 * std::cos(q[0] + q[1]));
    EXPECT_LT(test::relativeError(crba(model, data, q), M), kExact);
    EXPECT_LT(test::relativeError(rnea(model, data, q, v, qdd), M * qdd + C + G), kExact);
  }
}

TEST(Analytic, PlanarTwoBodyFloatingSystem) {
  // A planar base (x, y, ψ) carrying one link at (b, 0): the Lagrangian's mass matrix, and its
  // Coriolis terms Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q by central differences of the closed-form M.
  const double m0 = 5.0, I0 = 0.4, m1 = 1.2, I1 = 0.06, bx = 0.3, lc = 0.25;
  ModelBuilder b("planar_two_body");
  b.setGravity(Vector3(0, 0, -g0));  // horizontal plane: gravity does no work
  JointSpec root;
  root.name = "root";
  root.type = JointType::Planar;
  const int base = b.addBody(
      "base", 0, root, Inertia::fromCenterOfMass(m0, Vector3::Zero(), Vector3(0.3, 0.3, I0).asDiagonal()));
  b.addBody("link", base, revoluteZ("j", Vector3(bx, 0, 0)), rod(m1, lc, I1));
  const Model model = b.build();
  Data data(model);
  auto massMatrix = [&](const Eigen::Vector4d& q) {
    const double psi = q[2], th = q[3];
    const Eigen::Vector2d a(-bx * std::sin(psi) - lc * std::sin(psi + th),
                            bx * std::cos(psi) + lc * std::cos(psi + th));
    const Eigen::Vector2d c(-lc * std::sin(psi + th), lc * std::cos(psi + th));
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M(0, 0) = M(1, 1) = m0 + m1;
    M(0, 2) = M(2, 0) = m1 * a.x();
    M(1, 2) = M(2, 1) = m1 * a.y();
    M(0, 3) = M(3, 0) = m1 * c.x();
    M(1, 3) = M(3, 1) = m1 * c.y();
    M(2, 2) = I0 + I1 + m1 * a.squaredNorm();
    M(2, 3) = M(3, 2) = I1 + m1 * a.dot(c);
    M(3, 3) = I1 + m1 * c.squaredNorm();
    return M;
  };
  std::mt19937 rng(9);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Vector4d q = test::randomVector(4, rng, 2.0), v = test::randomVector(4, rng, 1.5);
    EXPECT_LT(test::relativeError(crba(model, data, q), massMatrix(q)), kExact);
    const double h = 1e-6;
    Eigen::Vector4d Cv = Eigen::Vector4d::Zero();
    const Eigen::Matrix4d Mdot = (massMatrix(q + h * v) - massMatrix(q - h * v)) / (2 * h);
    Cv = Mdot * v;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero();
      e[k] = h;
      Cv[k] -= 0.5 * v.dot((massMatrix(q + e) - massMatrix(q - e)) / (2 * h) * v);
    }
    // Central differences: error h²/6 · M''' ≈ 1e-13, rounding ε/h ≈ 1e-10.
    EXPECT_LT(test::relativeError(nonLinearEffects(model, data, q, v), Cv), 1e-8);
  }
}

TEST(Analytic, RotorOnATurningBaseFeelsTheGyroscopicTorque) {
  // Base turning about world z at Ω carries a joint about x with a rotor (J_m, N) spinning at
  // N q̇: the rotor's spin momentum J_m N q̇ along x is turned by Ω, so the base must supply
  // the torque Ω ẑ × J_m N q̇ x̂ = J_m N q̇ Ω ŷ (III.59's last rotor term), and the joint
  // torque for q̈ is (N² J_m + I_link) q̈ (III.61).
  const double Jm = 2e-4, N = 50.0, qd = 3.0, Omega = 0.7, Ilink = 0.01;
  ModelBuilder b("rotor");
  b.setGravity(Vector3::Zero());
  JointSpec base = revoluteZ("base", Vector3::Zero());
  const int B =
      b.addBody("base", 0, base, Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Matrix3::Identity()));
  JointSpec j;
  j.name = "spin";
  j.axis = Vector3::UnitX();
  j.rotor_inertia = Jm;
  j.gear_ratio = N;
  b.addBody("link", B, j,
            Inertia::fromCenterOfMass(0.5, Vector3::Zero(), Vector3(Ilink, Ilink, Ilink).asDiagonal()));
  const Model model = b.build();
  Data data(model);
  Eigen::Vector2d q(0.0, 0.0), v(Omega, qd), a(0.0, 0.0);
  rnea(model, data, q, v, a);
  // The wrench the joint passes to the base, about the base's y axis: the link's spin
  // momentum I_link q̇ x̂ and the rotor's J_m N q̇ x̂ are both carried round by Ω ẑ.
  const Force f_joint = data.X_parent[2].act(data.f[2] + data.f_rotor[2]);
  EXPECT_NEAR(f_joint.angular.y(), (Jm * N + Ilink) * qd * Omega, kExact);
  EXPECT_NEAR(rnea(model, data, q, v, a)[1], 0.0, kExact);  // no torque about the spin axis
  a << 0.0, 1.0;
  EXPECT_NEAR(rnea(model, data, q, Eigen::Vector2d::Zero(), a)[1], N * N * Jm + Ilink, kExact);
  EXPECT_NEAR(crba(model, data, q)(1, 1), N * N * Jm + Ilink, kExact);
}

TEST(Analytic, RotorCouplesItsJointToTheParentsTurnAboutTheSameAxis) {
  // Joint and base both about z: the rotor's momentum J_m (Ω + N q̇) couples them by N J_m
  // (III.61's N J_m ω̇_parent term), which the armature approximation leaves out.
  const double Jm = 3e-4, N = 40.0;
  ModelBuilder b("coaxial");
  b.setGravity(Vector3::Zero());
  const Inertia body = Inertia::fromCenterOfMass(1.0, Vector3::Zero(), Vector3(0.1, 0.1, 0.1).asDiagonal());
  const int B = b.addBody("base", 0, revoluteZ("base", Vector3::Zero()), body);
  JointSpec j = revoluteZ("spin", Vector3::Zero());
  j.rotor_inertia = Jm;
  j.gear_ratio = N;
  b.addBody("link", B, j, body);
  const Model model = b.build();
  Data data(model);
  const MatrixX M = crba(model, data, Eigen::Vector2d(0.3, -1.0));
  EXPECT_NEAR(M(0, 0), 0.2 + Jm, kExact);
  EXPECT_NEAR(M(0, 1), 0.1 + N * Jm, kExact);
  EXPECT_NEAR(M(1, 1), 0.1 + N * N * Jm, kExact);
}

}  // namespace
}  // namespace freefloat
