#include "freefloat/actuation/dc_motor.hpp"

#include <algorithm>

namespace freefloat {

DriveOutput evaluateDrive(const DcDrive& drive, double commanded_voltage, double joint_velocity,
                          double coulomb_width) {
  const DcMotorParameters& m = drive.motor;
  const double motor_rate = drive.transmission.ratio * joint_velocity;
  DriveOutput out;
  out.voltage = std::clamp(commanded_voltage, -m.voltage_limit, m.voltage_limit);
  // III.12 with the erratum: the back-EMF C·N·q̇ opposes the supply.
  out.current = std::clamp((out.voltage - m.torque_constant * motor_rate) / m.resistance, -m.current_limit,
                           m.current_limit);
  const double sgn = coulombSign(joint_velocity, coulomb_width);
  out.motor_torque =
      m.torque_constant * out.current - m.viscous_friction * motor_rate - m.coulomb_friction * sgn;
  out.joint_force = drive.transmission.jointForceAt(out.motor_torque, sgn);
  return out;
}

double driveVoltage(const DcDrive& drive, double joint_force, double joint_velocity, double coulomb_width) {
  const DcMotorParameters& m = drive.motor;
  const double motor_rate = drive.transmission.ratio * joint_velocity;
  const double motor_torque = drive.transmission.motorTorque(joint_force, joint_velocity, coulomb_width);
  // III.12 solved for V: C i = τ_m + friction, V = R i + C N q̇.
  const double current = (motor_torque + m.viscous_friction * motor_rate +
                          m.coulomb_friction * coulombSign(joint_velocity, coulomb_width)) /
                         m.torque_constant;
  return m.resistance * current + m.torque_constant * motor_rate;
}

}  // namespace freefloat
