// Spatial algebra against its definitions in explicit 6×6 matrix form (Featherstone ch. 2).
#include <gtest/gtest.h>

#include <random>

#include "freefloat/multibody/sample_models.hpp"
#include "freefloat/spatial/inertia.hpp"

namespace freefloat {
namespace {

Transform randomTransform(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return {Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix(),
          Vector3(n(rng), n(rng), n(rng))};
}
Vector6 randomVector6(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Vector6 v;
  for (auto& x : v) x = n(rng);
  return v;
}
Matrix6 crm(const Motion& m) {  // motion cross-product matrix
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = skew(m.angular);
  X.bottomRightCorner<3, 3>() = skew(m.angular);
  X.bottomLeftCorner<3, 3>() = skew(m.linear);
  return X;
}

constexpr double kTol = 1e-12;  // a few ulps of O(1) quantities through 6×6 products

TEST(SpatialAlgebra, TransformActionsMatchTheirMatrices) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Transform X = randomTransform(rng);
    const Motion m(randomVector6(rng));
    const Force f(randomVector6(rng));
    const Matrix6 Xm = X.motionMatrix();
    const Matrix6 Xf = Xm.inverse().transpose();  // force transforms are X⁻ᵀ
    EXPECT_TRUE(X.act(m).vector().isApprox(Xm * m.vector(), kTol));
    EXPECT_TRUE(X.actInv(m).vector().isApprox(Xm.inverse() * m.vector(), kTol));
    EXPECT_TRUE(X.act(f).vector().isApprox(Xf * f.vector(), kTol));
    EXPECT_TRUE(X.actInv(f).vector().isApprox(Xf.inverse() * f.vector(), kTol));
    // Power is frame independent.
    EXPECT_NEAR(X.act(m).dot(X.act(f)), m.dot(f), kTol * (1 + std::abs(m.dot(f))) * 10);
  }
}

TEST(SpatialAlgebra, CompositionAndInverse) {
  std::mt19937 rng(4);
  const Transform A = randomTransform(rng), B = randomTransform(rng);
  const Vector3 p(0.3, -0.2, 0.7);
  EXPECT_TRUE((A * B).point(p).isApprox(A.point(B.point(p)), kTol));
  EXPECT_TRUE((A * A.inverse()).isApprox(Transform::Identity(), kTol));
  EXPECT_TRUE((A * B).motionMatrix().isApprox(A.motionMatrix() * B.motionMatrix(), kTol));
}

TEST(SpatialAlgebra, CrossProductsAreTheirMatrices) {
  std::mt19937 rng(5);
  const Motion m(randomVector6(rng)), n(randomVector6(rng));
  const Force f(randomVector6(rng));
  EXPECT_TRUE(m.cross(n).vector().isApprox(crm(m) * n.vector(), kTol));
  // crf = −crmᵀ
  EXPECT_TRUE(crossForce(m, f).vector().isApprox(-crm(m).transpose() * f.vector(), kTol));
}

TEST(SpatialAlgebra, InertiaFormsAgree) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 20; ++trial) {
    const Inertia I = randomInertia(rng);
    const Transform X = randomTransform(rng);
    const Motion v(randomVector6(rng));
    EXPECT_TRUE((I * v).vector().isApprox(I.matrix() * v.vector(), kTol));
    // Expressed in a parent frame: X⁻ᵀ I X⁻¹ with X the motion matrix of the pose.
    const Matrix6 Xinv = X.motionMatrix().inverse();
    const Matrix6 expected = Xinv.transpose() * I.matrix() * Xinv;
    EXPECT_TRUE(I.expressedIn(X).matrix().isApprox(expected, kTol));
    EXPECT_TRUE(inertiaInParent(X, I.matrix()).isApprox(expected, kTol));
    // A general (articulated) symmetric inertia goes through the same congruence.
    Matrix6 A = Matrix6::Random();
    A = A * A.transpose();
    EXPECT_TRUE(inertiaInParent(X, A).isApprox(Xinv.transpose() * A * Xinv, kTol));
    EXPECT_NEAR(I.expressedIn(X).mass, I.mass, 0.0);
    EXPECT_TRUE(I.expressedIn(X).centerOfMass().isApprox(X.point(I.centerOfMass()), kTol));
    EXPECT_NEAR(I.kineticEnergy(v), I.expressedIn(X).kineticEnergy(X.act(v)), kTol * 100);
  }
}

TEST(SpatialAlgebra, RotorInertiaHasNoMassAndOnlySpin) {
  const Vector3 axis = Vector3(1, 2, 2).normalized();
  const Inertia r = Inertia::rotor(0.5, axis);
  EXPECT_EQ(r.mass, 0.0);
  const Motion spin(axis, Vector3::Zero()), tumble(axis.unitOrthogonal(), Vector3(1, 0, 0));
  EXPECT_NEAR(r.kineticEnergy(spin), 0.25, kTol);
  EXPECT_NEAR(r.kineticEnergy(tumble), 0.0, kTol);
}

}  // namespace
}  // namespace freefloat
