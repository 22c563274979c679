# The spatial testbed emulating: the 6-DOF SR on the iiwa's flange through the six-axis sensor,
# gravity-compensated force feedback in operational space (FF-OS, the spatial campaign's ff_os
# with its centre-of-mass regulator) and the SR's joints compensated for gravity (III.81), from
# the campaign's start posture, the SR's arm driven by sines. The station of the spatial
# testbed runs it (stations/spatial_sim.yaml); `freefloat campaign spatial` has the numbers.
include: ../models/spatial_testbed.yaml
name: spatial testbed, FF-OS, the SR's arm driven by sines
instruments:
  encoders:           # 20-bit absolute encoders (EST)
    rp_joint1: {counts_per_revolution: 1048576}
    rp_joint2: {counts_per_revolution: 1048576}
    rp_joint3: {counts_per_revolution: 1048576}
    rp_joint4: {counts_per_revolution: 1048576}
    rp_joint5: {counts_per_revolution: 1048576}
    rp_joint6: {counts_per_revolution: 1048576}
    rp_joint7: {counts_per_revolution: 1048576}
    sr_joint1: {counts_per_revolution: 1048576}
    sr_joint2: {counts_per_revolution: 1048576}
    sr_joint3: {counts_per_revolution: 1048576}
    sr_joint4: {counts_per_revolution: 1048576}
    sr_joint5: {counts_per_revolution: 1048576}
    sr_joint6: {counts_per_revolution: 1048576}
initial_state:                # the sensor's springs deflected by the weight they hold, −k (d − d₀) = g(q):
  q: {rp_joint2: 0.5, rp_joint4: 1.4, rp_joint6: 0.9, sr_joint2: 0.4, sr_joint3: -0.9, sr_joint5: 0.5,
      ft_z: -1.6792936363636359e-05, ft_ry: 7.1300112659444673e-04}   # m, rad (freefloat eval's g)
controller:
  joint_gravity_compensation:
    joints: [sr_joint1, sr_joint2, sr_joint3, sr_joint4, sr_joint5, sr_joint6]
  spatial_force_feedback:       # the campaign's ff_os
    law: operational_space
    platform_joints: [rp_joint1, rp_joint2, rp_joint3, rp_joint4, rp_joint5, rp_joint6, rp_joint7]
    force:  {kp: 0.12, ki: 0, kd: 0, input_filter: 0.01}
    torque: {kp: 10, ki: 50, kd: 0, input_filter: 0}
    posture: {kp: 4, kd: 4}
    com: {kp: 1, kd: 2}
    velocity_filter: 0.002
    sensor_deflection: true
inputs:
  V:sr_joint1: {excitation: {sine: {amplitude: 6, frequency: 0.3183}}}
  V:sr_joint2: {excitation: {sine: {amplitude: 6, frequency: 0.3183, phase: 1.5708}}}
simulation:
  duration: 5
  integrator: dopri5
  rtol: 1.0e-6
  atol: 1.0e-8
log:
  file: spatial_testbed.csv
  period: 0.01
  signals: ["/ft/measured/*", "/sr/com/**", "/q/rp_*", "/q/sr_joint*", "/controller/**"]
