# The SR's own joint servo (joint_servo: the excitation sets' targets) on the planar SR floating
# freely: joint 1 to 0.5 rad, joint 2 to -0.3 rad. A scenario per controller kind, run by
# tests/apps/controller_scenarios_test.cpp.
include: ../../models/planar_space_robot.yaml
name: planar SR, joint servo to targets
instruments:
  encoders:
    sr_joint1: {counts_per_revolution: 4096}
    sr_joint2: {counts_per_revolution: 4096}
controller:
  joint_servo:
    targets: {sr_joint1: 0.5, sr_joint2: -0.3}
    kp: 12     # V/rad (the campaign's servo)
    kd: 0.5    # V s/rad
inputs:
  V:sr_joint1: {min: -12, max: 12}
  V:sr_joint2: {min: -12, max: 12}
simulation: {duration: 3}
