# The spatial SR alone (III.62-III.65): space_robot_spatial.urdf on a free-flyer root (a unit
# quaternion inside; XYZ Euler angles, III.64, are what the campaign reports), in zero g, with
# the same six drives as on the testbed (spatial_testbed.yaml): the free-floating reference of
# `freefloat campaign spatial`.
plant:
  urdf: space_robot_spatial.urdf
  root: floating
  space_robot: sr_base          # the SR's root body: /sr/... signals are of its subtree
  gravity: [0, 0, 0]
  coulomb_width: {rotary: 0.01, linear: 0.001}
  drives:
    sr_joint1: {motor: {torque_constant: 0.20000000000000001, resistance: 12, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint2: {motor: {torque_constant: 0.20000000000000001, resistance: 12, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint3: {motor: {torque_constant: 0.20000000000000001, resistance: 12, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint4: {motor: {torque_constant: 0.13333333333333336, resistance: 40.000000000000007, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint5: {motor: {torque_constant: 0.13333333333333336, resistance: 40.000000000000007, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint6: {motor: {torque_constant: 0.13333333333333336, resistance: 40.000000000000007, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
