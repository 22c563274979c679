# The planar SR floating freely (III.1): wheel and arm driven by sine voltages, no thrust.
# Its momentum must stay at zero; `freefloat run` reports it. See docs/scenario.md.
include: ../models/planar_space_robot.yaml
name: planar SR floating freely under its own motors
inputs:
  V:sr_wheel:  {excitation: {sine: {amplitude: 12, frequency: 0.25}}}
  V:sr_joint1: {min: -12, max: 12, excitation: {sine: {amplitude: 4, frequency: 0.2}}}
  V:sr_joint2: {min: -12, max: 12, excitation: {sine: {amplitude: 4, frequency: 0.3, phase: 1.0}}}
  V:sr_joint3: {min: -12, max: 12, excitation: {sine: {amplitude: 3, frequency: 0.4, phase: 2.0}}}
  V:sr_joint4: {min: -12, max: 12, excitation: {step: {time: 2.0, value: 2.0}}}
coordinates:
  wrap: [sr_wheel]
simulation:
  duration: 10          # s
  control_period: 0.001 # s: inputs held, instruments sampled
  # The free-floating reference must keep its zero momentum far below the errors the
  # campaigns compare (~1e-5): ROS2 at 1 ms leaves 2.2e-5 kg m/s after 10 s, RK4 5.2e-5 (the
  # momentum is not a linear invariant of (q, v)); DOPRI5 at these tolerances, 2.2e-12, at
  # 30x real time (no stiff sensor here).
  integrator: dopri5
  rtol: 1.0e-6
  atol: 1.0e-9
log:
  file: planar_space_robot.csv
  period: 0.01
  signals: ["/q/**", "/sr/momentum/**", "/energy/*", "/u/**"]
visual:
  sr_base: {primitive: box, size: [0.26, 0.22, 0.08], color: [0.8, 0.8, 0.85, 1]}
  sr_wheel_link: {primitive: cylinder, size: [0.06, 0.015], color: [0.9, 0.6, 0.1, 1]}
