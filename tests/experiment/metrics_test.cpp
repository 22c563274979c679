// The campaigns' metrics on trajectories whose RMS differences are known in closed form: the
// numbers of Tables 4.1-4.2 and the spatial summary rest on these few lines of arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/experiment/spatial_campaign.hpp"
#include "freefloat/experiment/unwrap.hpp"

namespace freefloat {
namespace {

constexpr double kPi = std::numbers::pi;
// Sums of n terms of size ~1: exact but for rounding, a few ulps per term.
constexpr double kTol = 1e-12;

// n samples of t = k h; the sine below spans whole periods, where Σ sin² = n / 2 exactly.
SrTrajectory planar(Eigen::Index n, double h) {
  SrTrajectory s;
  s.pose = MatrixX::Zero(n, 3);
  s.joints = MatrixX::Zero(n, 2);
  s.momentum = MatrixX::Zero(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) s.t.push_back(static_cast<double>(k) * h);
  return s;
}

TEST(PlanarMetrics, SinusoidalAndConstantErrorsHaveTheirClosedFormRms) {
  const Eigen::Index n = 400;  // four periods of 100 samples
  const double omega = 2.0 * kPi / 100.0;
  SrTrajectory ref = planar(n, 1.0), run = planar(n, 1.0);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = std::sin(omega * static_cast<double>(k)), c = std::cos(omega * static_cast<double>(k));
    ref.pose.row(k) << 0.5 * c, -0.2 * s, 0.1 * static_cast<double>(k);
    run.pose.row(k) << 0.5 * c + 0.03 * s, -0.2 * s + 0.04 * c, 0.1 * static_cast<double>(k) + 0.007;
    run.joints.row(k) << 0.3, -0.4;  // constant joint errors
    run.momentum.row(k) << 2e-3 * s, -1e-3, 5e-4 * c;
  }
  const PlanarMetrics m = compare(run, ref);
  EXPECT_NEAR(m.dr, std::sqrt(0.03 * 0.03 / 2 + 0.04 * 0.04 / 2), kTol);  // √(Δx²_RMS + Δy²_RMS)
  EXPECT_NEAR(m.dpsi, 0.007, kTol);
  EXPECT_NEAR(m.dtheta, 0.5, kTol);  // √(0.3² + 0.4²)
  EXPECT_NEAR(m.dpx, 2e-3 / std::sqrt(2.0), kTol);
  EXPECT_NEAR(m.dpy, 1e-3, kTol);
  EXPECT_NEAR(m.dhz, 5e-4 / std::sqrt(2.0), kTol);
  // Symmetric, and zero against itself.
  const PlanarMetrics back = compare(ref, run);
  EXPECT_DOUBLE_EQ(back.dr, m.dr);
  const PlanarMetrics self = compare(run, run);
  for (double v : values(self)) EXPECT_EQ(v, 0.0);
}

TEST(PlanarMetrics, ARunThatEndsEarlyIsComparedOverTheSamplesBothHave) {
  SrTrajectory ref = planar(10, 0.1), run = planar(4, 0.1);
  ref.pose.col(0).setConstant(1.0);                  // the reference's later samples would change nothing...
  ref.pose.bottomRows(6).col(0).setConstant(100.0);  // ...if they were counted, dr would be ~77
  EXPECT_NEAR(compare(run, ref).dr, 1.0, kTol);
  EXPECT_THROW((void)compare(planar(0, 0.1), ref), std::invalid_argument);
}

TEST(Unwrap, AnAngleReadThroughAtan2TurnsContinuouslyOverSeveralTurns) {
  // ψ = ω t over three turns each way, read as atan2 (in (−π, π]), unwrapped back.
  for (const double omega : {2.9, -2.9}) {
    double previous = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      const double psi = omega * k * 1e-2;  // 0.029 rad a sample, well under π
      const double read = std::atan2(std::sin(psi), std::cos(psi));
      const double u = k == 0 ? read : unwrapped(previous, read);
      ASSERT_NEAR(u, psi, 1e-12 * std::max(1.0, std::abs(psi))) << k;
      previous = u;
    }
  }
  // The nearest representative: a step of just under π keeps its sign, just over π flips.
  EXPECT_NEAR(unwrapped(0.0, 3.1), 3.1, 1e-15);
  EXPECT_NEAR(unwrapped(3.1, -3.1), 2.0 * kPi - 3.1, 1e-15);
}

TEST(PlanarMetrics, AnErrorAcrossTheWrapIsTheErrorNotTwoPi) {
  // The reference turns through ±π; the run lags by 0.01 rad. Unwrapped, Δψ is 0.01 at every
  // sample; wrapped, the samples between the two crossings would differ by ~2π.
  const Eigen::Index n = 300;
  SrTrajectory ref = planar(n, 1e-2), run = planar(n, 1e-2);
  double pr = 0.0, pu = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double psi = 3.0 + 1e-3 * static_cast<double>(k);  // crosses π at k ≈ 142
    const double r = std::atan2(std::sin(psi), std::cos(psi));
    const double u = std::atan2(std::sin(psi - 0.01), std::cos(psi - 0.01));
    pr = k == 0 ? r : unwrapped(pr, r);
    pu = k == 0 ? u : unwrapped(pu, u);
    ref.pose(k, 2) = pr;
    run.pose(k, 2) = pu;
  }
  EXPECT_NEAR(compare(run, ref).dpsi, 0.01, 1e-12);
}

SpatialTrajectory spatial(Eigen::Index n, Eigen::Index joints) {
  SpatialTrajectory s;
  s.position = MatrixX::Zero(n, 3);
  s.euler = MatrixX::Zero(n, 3);
  s.joints = MatrixX::Zero(n, joints);
  s.momentum = MatrixX::Zero(n, 6);
  for (Eigen::Index k = 0; k < n; ++k) s.t.push_back(1e-3 * static_cast<double>(k));
  return s;
}

TEST(SpatialMetrics, ErrorNormsAreTheNormOfThePerAxisRms) {
  SpatialTrajectory ref = spatial(50, 6), run = spatial(50, 6);
  run.position.col(0).setConstant(3e-3);
  run.position.col(2).setConstant(-4e-3);  // √(3² + 4²) mm
  run.euler.col(1).setConstant(0.02);      // a pure rotation about y
  run.joints.col(5).setConstant(0.1);
  run.momentum.col(1).setConstant(-0.5);
  run.momentum.col(3).setConstant(1.2);
  run.momentum.col(4).setConstant(0.5);
  const SpatialMetrics m = compare(run, ref);
  EXPECT_NEAR(m.pos_rms, 5e-3, 1e-15);
  EXPECT_NEAR(m.euler_rms, 0.02, 1e-15);
  EXPECT_NEAR(m.joint_rms, 0.1, 1e-15);
  EXPECT_NEAR(m.dp_rms, 0.5, 1e-15);
  EXPECT_NEAR(m.dh_rms, 1.3, 1e-14);  // √(1.2² + 0.5²)
}

TEST(SpatialMetrics, MotionIsTheRmsOfTheRunAgainstItsFirstSample) {
  // A base drifting at v from 0.2 m, turning at ω: over t_k = k h, k < n, the RMS of v t_k is
  // v h √((n − 1)(2n − 1) / 6); the first sample is subtracted, whatever it is.
  const Eigen::Index n = 101;
  const double h = 1e-3, v = 0.05, omega = 0.3;
  SpatialTrajectory run = spatial(n, 2);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = h * static_cast<double>(k);
    run.position.row(k) << 0.2 + v * t, 0.0, 0.0;
    run.euler.row(k) << 0.0, 0.0, 1.0 + omega * t;
    run.joints.row(k) << 0.7, 0.7;  // still: no joint motion
  }
  const double root = h * std::sqrt((n - 1.0) * (2.0 * n - 1.0) / 6.0);
  const SpatialMetrics m = motion(run);
  EXPECT_NEAR(m.pos_rms, v * root, 1e-14);
  EXPECT_NEAR(m.euler_rms, omega * root, 1e-14);
  EXPECT_EQ(m.joint_rms, 0.0);
}

}  // namespace
}  // namespace freefloat
