# The same as spatial_ff_tj.yaml in operational space (FF-OS: the campaign's ff_os, with its
# centre-of-mass regulator). Run by tests/apps/controller_scenarios_test.cpp.
include: spatial_ff_tj.yaml
name: spatial testbed, FF-OS with the SR's joints compensated
controller:
  spatial_force_feedback:
    law: operational_space
    force:  {kp: 0.12, ki: 0, kd: 0, input_filter: 0.01}
    torque: {kp: 10, ki: 50, kd: 0, input_filter: 0}
    posture: {kp: 4, kd: 4}
    com: {kp: 1, kd: 2}
