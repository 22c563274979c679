# The spatial testbed chain (III.71) as a plant: spatial_testbed.urdf on a fixed root, the
# Mini40 as a 6-axis sensor, and drives on the seven RP and six SR joints. The drives are EST
# ("sized", docs/models.md §6): at 48 V, no-load speed 1.2 × the URDF velocity limit,
# C = 48 / (1.2 v N), and stall torque 2 × its effort, R = N C 48 / (2 effort). The spatial
# issue replaces them with sourced iiwa drives.
plant:
  urdf: spatial_testbed.urdf
  root: fixed
  space_robot: sr_base          # the SR's root body: /sr/... signals are of its subtree
  coulomb_width: {rotary: 0.01, linear: 0.001}
  sensor:
    joints: [ft_x, ft_y, ft_z, ft_rz, ft_ry, ft_rx]
  drives:
    rp_joint1: {motor: {torque_constant: 0.16851698314156099, resistance: 2.0222037976987317, voltage_limit: 48}, gearhead: {ratio: 160, efficiency: 1.0}}
    rp_joint2: {motor: {torque_constant: 0.16851698314156099, resistance: 2.0222037976987317, voltage_limit: 48}, gearhead: {ratio: 160, efficiency: 1.0}}
    rp_joint3: {motor: {torque_constant: 0.143239387393788, resistance: 3.125222997682648, voltage_limit: 48}, gearhead: {ratio: 160, efficiency: 1.0}}
    rp_joint4: {motor: {torque_constant: 0.19098548510313215, resistance: 4.1669560386137929, voltage_limit: 48}, gearhead: {ratio: 160, efficiency: 1.0}}
    rp_joint5: {motor: {torque_constant: 0.1101840955869066, resistance: 3.8464266095792854, voltage_limit: 48}, gearhead: {ratio: 160, efficiency: 1.0}}
    rp_joint6: {motor: {torque_constant: 0.10610349759569475, resistance: 10.185935769186695, voltage_limit: 48}, gearhead: {ratio: 160, efficiency: 1.0}}
    rp_joint7: {motor: {torque_constant: 0.10610349759569475, resistance: 10.185935769186695, voltage_limit: 48}, gearhead: {ratio: 160, efficiency: 1.0}}
    sr_joint1: {motor: {torque_constant: 0.20000000000000001, resistance: 12, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint2: {motor: {torque_constant: 0.20000000000000001, resistance: 12, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint3: {motor: {torque_constant: 0.20000000000000001, resistance: 12, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint4: {motor: {torque_constant: 0.13333333333333336, resistance: 40.000000000000007, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint5: {motor: {torque_constant: 0.13333333333333336, resistance: 40.000000000000007, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
    sr_joint6: {motor: {torque_constant: 0.13333333333333336, resistance: 40.000000000000007, voltage_limit: 48}, gearhead: {ratio: 100, efficiency: 1.0}}
