// Drives and thrusters against their defining relations (III.7-III.12, III.29).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "freefloat/actuation/dc_motor.hpp"
#include "freefloat/actuation/thrusters.hpp"
#include "freefloat/actuation/transmission.hpp"

namespace freefloat {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Transmission, LeadScrewForceFollowsIII29InBothDirectionsOfPowerFlow) {
  const Transmission screw = leadScrew(0.010, 0.9);
  EXPECT_NEAR(screw.ratio, 2.0 * kPi / 0.010, 1e-12);
  const double tau = 0.5, v = 0.1, width = 1e-6;  // v ≫ width: the regime is settled
  // Motor driving: F = 2πη/l · τ (III.29), and the load gets η of the motor's power.
  const double F_drive = screw.jointForce(tau, v, width);
  EXPECT_NEAR(F_drive, 2.0 * kPi * 0.9 / 0.010 * tau, 1e-9);
  EXPECT_NEAR(F_drive * v, 0.9 * tau * (screw.ratio * v), 1e-9);
  // Load back-driving (motor torque against the motion): the motor gets η of the load's power.
  const double F_back = screw.jointForce(tau, -v, width);
  EXPECT_NEAR(F_back, 2.0 * kPi / (0.9 * 0.010) * tau, 1e-9);
  EXPECT_NEAR(std::abs(tau * screw.ratio * v), 0.9 * std::abs(F_back * v), 1e-9);
  // At rest the motor is the one that would move the load: F = η N τ (stall).
  EXPECT_NEAR(screw.jointForce(tau, 0.0, width), F_drive, 1e-9);
  EXPECT_NEAR(screw.jointForce(-tau, 0.0, width), -F_drive, 1e-9);
}

TEST(Transmission, MotorTorqueInvertsJointForceAndSeriesMultiplies) {
  const Transmission t = gearhead(4.3, 0.9) * leadScrew(0.010, 0.9);
  EXPECT_NEAR(t.ratio, 4.3 * 2.0 * kPi / 0.010, 1e-9);
  EXPECT_NEAR(t.efficiency, 0.81, 1e-15);
  for (double v : {-0.2, -1e-4, 0.0, 3e-4, 0.2})
    for (double tau : {-2.0, 0.7}) {
      const double F = t.jointForce(tau, v, 1e-3);
      EXPECT_NEAR(t.motorTorque(F, v, 1e-3), tau, 1e-12 * std::abs(tau)) << "v " << v << " tau " << tau;
    }
}

TEST(Transmission, ForceIsContinuousInVelocityAcrossTheRegimeChange) {
  const Transmission g = gearhead(12.0, 0.83);
  const double w = 1e-3;
  double prev = g.jointForce(1.0, -5e-3, w);
  for (int k = 0; k <= 10000; ++k) {
    const double v = -5e-3 + 1e-6 * k;
    const double F = g.jointForce(1.0, v, w);
    // A step of 1e-6 in v moves F by at most N τ (1/η − η) · 1e-6 / w · (slope of tanh ≤ 1).
    EXPECT_LE(std::abs(F - prev), 12.0 * (1 / 0.83 - 0.83) * 1e-6 / w + 1e-12) << v;
    prev = F;
  }
}

DcDrive re65LikeDrive() {
  DcDrive d;
  d.motor.torque_constant = 0.123;
  d.motor.resistance = 0.365;
  d.transmission = gearhead(12.0, 0.83);
  return d;
}

TEST(DcMotor, NoLoadSpeedAndStallTorqueFollowFromTheConstants) {
  const DcDrive d = re65LikeDrive();
  const double V = 48.0, C = 0.123, R = 0.365, N = 12.0;
  // No load, no friction: the back-EMF cancels the supply at q̇ = V / (C N).
  const DriveOutput no_load = evaluateDrive(d, V, V / (C * N), 0.0);
  EXPECT_NEAR(no_load.current, 0.0, 1e-12);
  EXPECT_NEAR(no_load.joint_force, 0.0, 1e-12);
  // Stall: i = V/R, joint torque η N C V / R.
  const DriveOutput stall = evaluateDrive(d, V, 0.0, 1e-3);
  EXPECT_NEAR(stall.current, V / R, 1e-12);
  EXPECT_NEAR(stall.joint_force, 0.83 * N * C * V / R, 1e-9);
  // Between them the torque falls linearly with speed (III.12): half speed, half current.
  const DriveOutput half = evaluateDrive(d, V, 0.5 * V / (C * N), 1e-3);
  EXPECT_NEAR(half.current, 0.5 * V / R, 1e-9);
}

TEST(DcMotor, FrictionIsReferredThroughTheGearAndSupplyLimitsApply) {
  DcDrive d = re65LikeDrive();
  d.motor.viscous_friction = 1e-4;
  d.motor.coulomb_friction = 0.03;
  d.motor.voltage_limit = 24.0;
  d.motor.current_limit = 10.0;
  const double qd = 2.0, N = 12.0;
  const DriveOutput out = evaluateDrive(d, 100.0, qd, 0.0);
  EXPECT_EQ(out.voltage, 24.0);
  EXPECT_NEAR(out.current, std::min(10.0, (24.0 - 0.123 * N * qd) / 0.365), 1e-12);
  EXPECT_NEAR(out.motor_torque, 0.123 * out.current - 1e-4 * N * qd - 0.03, 1e-12);
  EXPECT_NEAR(out.joint_force, 0.83 * N * out.motor_torque, 1e-12);
  const DriveOutput neg = evaluateDrive(d, -100.0, 0.0, 0.0);
  EXPECT_EQ(neg.voltage, -24.0);
  EXPECT_EQ(neg.current, -10.0);
}

TEST(Thrusters, PlanarLayoutIsIII10AndEachThrusterMatchesIII7ToIII9) {
  const double l = 0.1;
  const ThrusterSet set = planarEightThrusters(l, 0.04, 1.0);
  const auto M = planarThrusterMatrix(l);
  ASSERT_EQ(set.size(), 8);
  // Map rows: [τx τy τz Fx Fy Fz]; III.10 rows: F_x^b, F_y^b, τ_ψ^b.
  EXPECT_TRUE(set.wrenchMap().row(3).isApprox(M.row(0))) << set.wrenchMap();
  EXPECT_TRUE(set.wrenchMap().row(4).isApprox(M.row(1)));
  EXPECT_TRUE(set.wrenchMap().row(2).isApprox(M.row(2)));
  EXPECT_TRUE(set.wrenchMap().row(5).isZero());
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd T = Eigen::VectorXd::Zero(8);
    T[k] = 0.7;
    const Force f = set.bodyWrench(T);
    EXPECT_NEAR(f.linear.x(), 0.7 * M(0, k), 1e-15) << "T" << k + 1;
    EXPECT_NEAR(f.linear.y(), 0.7 * M(1, k), 1e-15) << "T" << k + 1;
    EXPECT_NEAR(f.angular.z(), 0.7 * M(2, k), 1e-15) << "T" << k + 1;
  }
}

TEST(Thrusters, ThrustIsClampedToWhatAThrusterCanDo) {
  const ThrusterSet set = planarEightThrusters(0.1, 0.0, 1.0);
  Eigen::VectorXd T = Eigen::VectorXd::Zero(8);
  T[6] = 5.0;   // T7, +x: saturates at 1 N
  T[7] = -3.0;  // T8 cannot pull
  const Force f = set.bodyWrench(T);
  EXPECT_DOUBLE_EQ(f.linear.x(), 1.0);
  EXPECT_DOUBLE_EQ(f.angular.z(), 0.1);
}

TEST(Thrusters, InertialWrenchIsIII11) {
  const Eigen::Vector3d wb(1.0, -2.0, 0.3);
  for (double psi : {0.0, 0.4, kPi / 2, -2.5}) {
    const Eigen::Vector3d wi = planarInertialWrench(psi, wb);
    EXPECT_NEAR(wi[0], std::cos(psi) * wb[0] - std::sin(psi) * wb[1], 1e-15);
    EXPECT_NEAR(wi[1], std::sin(psi) * wb[0] + std::cos(psi) * wb[1], 1e-15);
    EXPECT_EQ(wi[2], wb[2]);
  }
}

TEST(Thrusters, RejectsADirectionThatIsNotUnit) {
  EXPECT_THROW(ThrusterSet({Thruster{Vector3::Zero(), Vector3(1.0, 1.0, 0.0), 1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace freefloat
