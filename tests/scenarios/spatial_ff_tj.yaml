# Gravity-compensated spatial force feedback by the transpose Jacobian (FF-TJ, III.84-85) with
# the SR's joints compensated for gravity (III.81) on the 19-coordinate testbed, from the
# spatial campaign's start (experiments/spatial_campaign.yaml) with the SR's arm driven by
# sines. The sensor's springs start at rest length, not at the weight's deflection, so the
# first milliseconds ring. A scenario per controller kind, run by
# tests/apps/controller_scenarios_test.cpp.
include: ../../models/spatial_testbed.yaml
name: spatial testbed, FF-TJ with the SR's joints compensated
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
initial_state:
  q: {rp_joint2: 0.5, rp_joint4: 1.4, rp_joint6: 0.9, sr_joint2: 0.4, sr_joint3: -0.9, sr_joint5: 0.5}
controller:
  joint_gravity_compensation:
    joints: [sr_joint1, sr_joint2, sr_joint3, sr_joint4, sr_joint5, sr_joint6]
  spatial_force_feedback:       # the campaign's ff_tj
    law: transpose_jacobian
    platform_joints: [rp_joint1, rp_joint2, rp_joint3, rp_joint4, rp_joint5, rp_joint6, rp_joint7]
    force:  {kp: 1, ki: 0, kd: 0, input_filter: 0.03}
    torque: {kp: 3, ki: 0, kd: 0, input_filter: 0}
    posture: {kp: 1, kd: 1}
    velocity_filter: 0.002
    sensor_deflection: true
inputs:
  V:sr_joint1: {excitation: {sine: {amplitude: 6, frequency: 0.3183}}}
  V:sr_joint2: {excitation: {sine: {amplitude: 6, frequency: 0.3183, phase: 1.5708}}}
simulation:
  duration: 0.5
  integrator: dopri5
  rtol: 1.0e-6
  atol: 1.0e-8
