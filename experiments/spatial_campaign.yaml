# The spatial campaign (III.62-III.87, Figure 4.11): `freefloat campaign spatial` runs it.
# Every key: docs/campaign.md. Paths are relative to this file.
name: spatial emulation, 19 coordinates
testbed: ../models/spatial_testbed.yaml           # iiwa 14 RP, 6-axis Mini40, SR with a 6-DOF arm
space_robot: ../models/space_robot_spatial.yaml   # the SR alone, free-flyer root, zero g
sets: spatial_sets.yaml
duration: 5             # s per run, as the thesis's
control_period: 0.001   # s: 1 kHz (the iiwa's FRI rate)
integrator: {kind: dopri5, rtol: 1.0e-6, atol: 1.0e-8}
space_robot_frame: {base: sr_base, joints: [sr_joint1, sr_joint2, sr_joint3, sr_joint4, sr_joint5, sr_joint6]}
platform_joints: [rp_joint1, rp_joint2, rp_joint3, rp_joint4, rp_joint5, rp_joint6, rp_joint7]
start:
  # rad. The flange points up (q2 − q4 + q6 = 0), the elbow bent, every joint far from its limits;
  # the SR's arm bent so that its CoM is within 6 mm of the sensor's axis: the weight's moment
  # (≈ 1 N m) leaves the iiwa's 40 N m wrist its range for the motion (docs/campaign.md).
  platform: [0, 0.5, 0, 1.4, 0, 0.9, 0]
  space_robot: [0, 0.4, -0.9, 0, 0.5, 0]
joint_gravity_compensation: true   # III.75-81 on the SR's joints
calibrate_at_rest: true            # weigh the SR on the sensor before each run (bias of the laws' model)
# lab_model_error: {bodies: [sr_link2, sr_link3], scale: 1.1}   # the lab's masses wrong (docs/campaign.md)
ff_tj:                  # (a) the thesis's: PID → task wrench W → τ = ĝ + Jᵀ W (III.84-85)
  law: transpose_jacobian
  # N per N and N m per N m; input_filter: s. The sensor (8.2e6 N/m, 1.1e7 in z) against the
  # platform's few kg at e puts the translational interface mode at 300-500 Hz: unfiltered,
  # force kp 1.5 goes unstable at 1 kHz. The torsional mode (≈ 3 Hz: the SR, ≈ 6 kg m² about e,
  # on 1700 N m/rad) is not filtered: through 30 ms the torque loop can ring (docs/campaign.md).
  force:  {kp: 1, ki: 0, kd: 0, input_filter: 0.03}
  torque: {kp: 3, ki: 0, kd: 0, input_filter: 0}
  posture: {kp: 1, kd: 1}           # N m/rad, N m s/rad, in the null space
  velocity_filter: 0.002            # s
  sensor_deflection: true           # the expected wrench with the sensor's tilt (ours; III.70 ignores it)
ff_os:                  # (b) ours: PID → e's desired acceleration, realised by the platform model
  law: operational_space
  # m/s² per N (1/kp ≈ 8 kg is the quasi-static added mass; kp 0.2 goes unstable) and rad/s²
  # per N m, rad/s³ per N m.
  force:  {kp: 0.12, ki: 0, kd: 0, input_filter: 0.01}
  torque: {kp: 10, ki: 50, kd: 0, input_filter: 0}
  posture: {kp: 4, kd: 4}           # 1/s², 1/s, in the null space
  # 1/s², 1/s: the SR's CoM held where it started (this SR has no thrusters). 1/2 takes out the
  # drift only. 100/20 (≈ 1.6 Hz) makes the translation follow the CoM's kinematics, 10× closer
  # over 5 s, but its interface forces act about the SR's CoM and a minute of set 2 then spins
  # the SR (docs/campaign.md).
  com: {kp: 1, kd: 2}
  velocity_filter: 0.002
  sensor_deflection: true
servo: {kp: 12, kd: 0.5}   # the SR's joint servo (tracking sets), V/rad and V s/rad
figures: {set: 1}
