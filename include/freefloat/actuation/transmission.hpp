#pragma once
// Gearheads and lead screws between a motor and its joint: a ratio and an efficiency.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "freefloat/multibody/friction.hpp"

namespace freefloat {

/// A lossy transmission: motor rate = ratio · joint rate (rad/rad for a gear, rad/m for a
/// lead screw), and a mechanical efficiency 0 < η ≤ 1 that costs power in whichever
/// direction it flows.
struct Transmission {
  double ratio = 1.0;       ///< N
  double efficiency = 1.0;  ///< η

  /// Joint force (N or N·m) from the motor's net torque τ_m at joint velocity q̇. Motor
  /// driving the load, or at rest: F = η N τ_m (III.29 for a screw). Load back-driving the
  /// motor (τ_m q̇ < 0): F = N τ_m / η. The regime turns over |q̇| ≲ width (coulombSign), so
  /// F stays continuous in q̇.
  [[nodiscard]] double jointForce(double motor_torque, double joint_velocity, double width) const {
    return jointForceAt(motor_torque, coulombSign(joint_velocity, width));
  }

  /// jointForce with the smoothed sign of the joint velocity, s = coulombSign(q̇, width),
  /// already at hand (a drive shares it with its Coulomb friction).
  [[nodiscard]] double jointForceAt(double motor_torque, double velocity_sign) const {
    return ratio * motor_torque * lossFactor(motor_torque, velocity_sign);
  }

  /// The motor torque that makes joint force F at joint velocity q̇ (jointForce's inverse).
  [[nodiscard]] double motorTorque(double joint_force, double joint_velocity, double width) const {
    return joint_force / (ratio * lossFactor(joint_force, coulombSign(joint_velocity, width)));
  }

 private:
  // η while power flows motor → joint (or nothing moves), 1/η when the joint back-drives the
  // motor, blended linearly in between (b = how far the back-driving regime is reached).
  [[nodiscard]] double lossFactor(double torque, double velocity_sign) const {
    const double back = std::max(0.0, torque >= 0.0 ? -velocity_sign : velocity_sign);
    return efficiency + back * (1.0 / efficiency - efficiency);
  }
};

/// Two transmissions in series (motor → a → b → joint): ratios and efficiencies multiply.
inline Transmission operator*(const Transmission& a, const Transmission& b) {
  return {a.ratio * b.ratio, a.efficiency * b.efficiency};
}

/// A planetary gearhead N:1.
inline Transmission gearhead(double ratio, double efficiency) { return {ratio, efficiency}; }

/// A lead (or ball) screw of lead l (m per revolution): F = 2πη/l · τ (III.29).
inline Transmission leadScrew(double lead, double efficiency) {
  return {2.0 * std::numbers::pi / lead, efficiency};
}

}  // namespace freefloat
