# The planar testbed with the SR on it (III.28): the RP's drives unpowered (their back-EMF
# brakes them), the SR's arm driven; the sensor carries the reaction. No controller yet: the
# planar-emulation issue adds HIL and force feedback. See docs/scenario.md.
include: planar_testbed.yaml
name: planar testbed, SR arm excitation, RP unpowered
inputs:
  V:sr_joint1: {min: -12, max: 12, excitation: {sine: {amplitude: 4, frequency: 0.5}}}
  V:sr_joint2: {min: -12, max: 12, excitation: {sine: {amplitude: 3, frequency: 0.7, phase: 1.0}}}
simulation:
  duration: 5
  control_period: 0.001
  integrator: ros2
  step: 0.001
log:
  file: planar_testbed.csv
  period: 0.001
  signals: ["/q/rp_*", "/ft/wrench/*", "/sr/momentum/linear/*", "/drive/current/*"]
visual:
  sr_base: {primitive: box, size: [0.26, 0.22, 0.08], color: [0.8, 0.8, 0.85, 1]}
