# Force feedback with the type-2 loops (FF2: a second integral on the force and torque errors,
# the campaign's `ff2`, experiments/planar_campaign.yaml) on the planar testbed, the SR's arm
# driven: a scenario per controller kind, run by tests/apps/controller_scenarios_test.cpp.
include: ../../scenarios/planar_testbed.yaml
name: planar testbed, FF2 force feedback
instruments:
  encoders:
    rp_x: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}
    rp_y: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}
    rp_psi: {counts_per_revolution: 2000, gear_ratio: 12}
controller:
  force_feedback:
    force:  {kp: 0.1, ki: 1500, kii: 1.0e5, input_filter: 0.02}
    torque: {kp: 4, ki: 1200, kii: 1.0e5}
inputs:
  V:rp_x: {min: -48, max: 48}
  V:rp_y: {min: -48, max: 48}
  V:rp_psi: {min: -48, max: 48}
simulation: {duration: 1}
log: ~
