#pragma once
// The geared DC motor of III.12 (erratum: back-EMF C²Nθ̇/R, as III.18): voltage in, joint
// force out. The rotor's inertia is the Model's (Joint::rotor_inertia, gear_ratio), where the
// engine carries it exactly, gyroscopic terms included (III.57, III.59).
#include <limits>

#include "freefloat/actuation/transmission.hpp"

namespace freefloat {

/// Electrical and motor-side mechanical constants of a brushed DC motor (inductance
/// neglected, as in III.12: L/R ≈ 0.4 ms for the RE 65).
struct DcMotorParameters {
  double torque_constant = 0.0;   ///< C: N·m/A, equal to the back-EMF constant in V·s/rad
  double resistance = 0.0;        ///< R: terminal resistance, Ω
  double viscous_friction = 0.0;  ///< b_v: motor side, N·m·s/rad
  double coulomb_friction = 0.0;  ///< b_C: motor side, N·m
  double voltage_limit = std::numeric_limits<double>::infinity();  ///< supply: |V| ≤ V_max
  double current_limit = std::numeric_limits<double>::infinity();  ///< amplifier: |i| ≤ i_max
};

/// A motor with its transmission, driving one joint.
struct DcDrive {
  DcMotorParameters motor;
  Transmission transmission;
};

/// What a drive does at one instant.
struct DriveOutput {
  double voltage = 0.0;       ///< applied, after the supply limit
  double current = 0.0;       ///< after the current limit, A
  double motor_torque = 0.0;  ///< C·i less motor friction, N·m
  double joint_force = 0.0;   ///< at the joint through the transmission, N or N·m
};

/// III.12 solved for the joint force: i = (V − C N q̇)/R, τ_m = C i − b_v N q̇ − b_C sgn(q̇),
/// F = transmission(τ_m). Coulomb sgn and the efficiency regime use `coulomb_width` (joint
/// velocity units; 0 = discontinuous).
DriveOutput evaluateDrive(const DcDrive& drive, double commanded_voltage, double joint_velocity,
                          double coulomb_width);

/// The voltage that makes `joint_force` at `joint_velocity`: evaluateDrive inverted (the
/// supply and current limits aside), for a controller that computes joint forces (III.33).
double driveVoltage(const DcDrive& drive, double joint_force, double joint_velocity, double coulomb_width);

}  // namespace freefloat
