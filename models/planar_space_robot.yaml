# The planar SR (III.1) as a plant: space_robot_planar.urdf on a planar root, its momentum
# wheel and MX-28 arm drives, and its eight thrusters. Every number and its source:
# docs/models.md §6. Include this file from a scenario; override any value with --set.
plant:
  urdf: space_robot_planar.urdf
  root: planar
  space_robot: sr_base          # the SR's root body: /sr/... signals are of its subtree
  coulomb_width: {rotary: 0.01, linear: 0.001}   # rad/s, m/s (docs/plant.md, Coulomb study)
  motors:
    wheel_24v:                  # EST: a Ø40 mm 24 V DC motor
      torque_constant: 0.030    # N m/A
      resistance: 0.30          # ohm
      voltage_limit: 24         # V
      current_limit: 10         # A
    mx28_12v:                   # ROBOTIS MX-28AT at 12 V [H3.6], referred to the motor
      torque_constant: 0.009253886010362694   # 1.786 N m/A / 193
      resistance: 8.571428571428571           # 12 V / 1.4 A stall
      coulomb_friction: 0.0014477465907088223  # N m: the 55 rpm no-load speed with the URDF's joint friction
      voltage_limit: 12
  drives:
    sr_wheel:  {motor: wheel_24v, gearhead: {ratio: 4.3, efficiency: 0.90}}
    sr_joint1: {motor: mx28_12v, gearhead: {ratio: 193, efficiency: 1.0}}
    sr_joint2: {motor: mx28_12v, gearhead: {ratio: 193, efficiency: 1.0}}
    sr_joint3: {motor: mx28_12v, gearhead: {ratio: 193, efficiency: 1.0}}
    sr_joint4: {motor: mx28_12v, gearhead: {ratio: 193, efficiency: 1.0}}
  thrusters:
    body: sr_base
    planar_eight: {moment_arm: 0.10, height: 0.04, max_thrust: 1.0}   # m, m, N (EST)
