# The planar testbed with the SR on it (III.28): the RP's drives unpowered (their back-EMF
# brakes them), the SR's arm driven; the sensor carries the reaction. No controller yet: the
# planar-emulation issue adds HIL and force feedback. See docs/scenario.md.
include: ../models/planar_testbed.yaml
name: planar testbed, SR arm excitation, RP unpowered
instruments:       # what the control station reads (docs/scenario.md); Mini40 SI-40-2, one count of noise
  seed: 1
  wrench:
    noise:      [0.01, 0.01, 0.02, 0.00025, 0.00025, 0.00025]   # N, N m (EST, docs/sensing.md)
    resolution: [0.01, 0.01, 0.02, 0.00025, 0.00025, 0.00025]   # SI-40-2 counts (EST)
  encoders:
    rp_x: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}   # RE 65, 500 lines x 4 (EST)
    rp_y: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}
    rp_psi: {counts_per_revolution: 2000, gear_ratio: 12}
    sr_joint1: {counts_per_revolution: 4096}                            # MX-28 [H3.6]
    sr_joint2: {counts_per_revolution: 4096}
inputs:
  V:sr_joint1: {min: -12, max: 12, excitation: {sine: {amplitude: 4, frequency: 0.5}}}
  V:sr_joint2: {min: -12, max: 12, excitation: {sine: {amplitude: 3, frequency: 0.7, phase: 1.0}}}
simulation:
  duration: 5
  control_period: 0.001
  integrator: rosenbrock2
  step: 0.001
log:
  file: planar_testbed.csv
  period: 0.001
  signals: ["/q/rp_*", "/ft/wrench/*", "/sr/momentum/linear/*", "/drive/current/*", "/ft/measured/*", "/encoder/*"]
visual:
  sr_base: {primitive: box, size: [0.26, 0.22, 0.08], color: [0.8, 0.8, 0.85, 1]}
