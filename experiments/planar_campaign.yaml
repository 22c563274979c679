# The planar campaign (Chapter IV, Tables 4.1-4.2): `freefloat campaign planar` runs it.
# Every key: docs/campaign.md. Paths are relative to this file.
name: planar emulation, 55 sets
testbed: ../models/planar_testbed.yaml          # the platform carrying the ASR
space_robot: ../models/planar_space_robot.yaml  # the ASR alone (AT)
sets: planar_sets.yaml
model_error:            # the MSR (MT, and HIL-ASR-MT's model): +10 % in mass, first and second moments
  bodies: [sr_base, sr_wheel_link, sr_link1, sr_link2, sr_link3, sr_link4]
  scale: 1.1
msr2:                   # MT2 (and HIL-ASR-MT2's model): a lab-weighed SR, each body off by its own amount:
  # mass and inertia (about the CoM) scales, CoM offsets in m in the body's frame (docs/campaign.md)
  sr_base:       {mass: 1.03, com: [0.003, -0.002, 0], inertia: 1.15}
  sr_wheel_link: {mass: 0.97, com: [0.001, 0.001, 0], inertia: 1.12}
  sr_link1:      {mass: 1.05, com: [0.004, 0.002, 0], inertia: 0.85}
  sr_link2:      {mass: 0.96, com: [-0.003, 0.002, 0], inertia: 1.18}
  sr_link3:      {mass: 1.04, com: [0.002, -0.003, 0], inertia: 0.88}
  sr_link4:      {mass: 0.98, com: [-0.002, -0.002, 0], inertia: 1.20}
duration: 10            # s per run
control_period: 0.001   # s: 1 kHz, every controller
integrator: {kind: dopri5, rtol: 1.0e-6, atol: 1.0e-8}   # metrics within 0.2 % of atol 1e-10 (docs/campaign.md)
space_robot_frame: {base: sr_base, joints: [sr_wheel, sr_joint1, sr_joint2, sr_joint3, sr_joint4]}
platform_joints: [rp_x, rp_y, rp_psi]
hil:                    # III.32: K_p = ω², K_d = 2ζω with ω = 2π·10 rad/s, ζ = 1
  kp: 3947.8
  kd: 125.66
  velocity_filter: 0
ff:                     # III.35 on the interface wrench in the inertial frame (docs/scenario.md, controller)
  # V/N, V/(N s), s. The sensor's 220 Hz mode sets the limits: unfiltered, kp 0.1 or ki 80 go
  # unstable once the platform moves (friction no longer damps it); through 20 ms, ki 3000 does.
  force:  {kp: 0.1, ki: 1500, kd: 0, derivative_filter: 0, input_filter: 0.02}
  # V/(N m), V/(N m s): the 37 Hz torsional mode; kp 8 or ki 3000 go unstable, any input filter too.
  torque: {kp: 4, ki: 1200, kd: 0, derivative_filter: 0, input_filter: 0}
  com:                  # III.43-46, FF-COM-ASR only: PID on the CoM estimate from the torques, on x and y
    kp: 1000            # V/m: tuned on the lab run (docs/campaign.md); 3000 goes unstable
    ki: 0
    kd: 0
    mass: 0             # kg; 0: the SR's mass from −F_z/g at the first tick
    height: 0           # m: the CoM's height over e; 0 is III.44-45 as printed
ff2:                    # FF2-ASR (ours): ff's loops plus a double integral on each (kii), making them
  # type 2 in the platform's velocity: no added mass under steady acceleration. kii 1e6 is
  # still stable; 1e5 gains almost all there is (docs/campaign.md).
  force:  {kp: 0.1, ki: 1500, kii: 1.0e5, input_filter: 0.02}   # kii: V/(N s^2)
  torque: {kp: 4, ki: 1200, kii: 1.0e5}                          # kii: V/(N m s^2)
servo: {kp: 12, kd: 0.5}   # the SR's joint servo (sets 49-55), V/rad and V s/rad
figures: {low: 1, high: 8}
