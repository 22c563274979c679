# HIL computed-torque tracking (III.31-33) on the planar testbed: the platform and the SR's
# joints follow a free-floating run of the SR, read from its `freefloat run` log. Make the log
# first (tests/apps/controller_scenarios_test.cpp does):
#   freefloat run scenarios/planar_space_robot.yaml --set coordinates.wrap=[] \
#     --set 'log={file: planar_hil_reference.csv, period: 0.001, signals: ["/q/**", "/v/**"]}'
# then `freefloat run tests/scenarios/planar_hil.yaml --set controller.computed_torque.reference.log=...`.
# The lab's model is the scenario's plant (the ASR); `model_error` makes it an MSR.
include: ../../models/planar_testbed.yaml
name: planar testbed, HIL tracking of a free-floating run
instruments:
  # 20-bit encoders on the SR (EST; the MX-28's are 12-bit): with 4096 counts the backward-
  # difference velocity's noise, 1.5 mrad / 1 ms = 1.5 rad/s, times K_d = 126 /s swamps the
  # tracking (5 % of the joints' motion instead of 0.15 %); a velocity_filter also helps.
  encoders:
    rp_x: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}
    rp_y: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}
    rp_psi: {counts_per_revolution: 2000, gear_ratio: 12}
    sr_wheel: {counts_per_revolution: 1048576}
    sr_joint1: {counts_per_revolution: 1048576}
    sr_joint2: {counts_per_revolution: 1048576}
    sr_joint3: {counts_per_revolution: 1048576}
    sr_joint4: {counts_per_revolution: 1048576}
controller:
  computed_torque:
    kp: 3947.8     # 1/s²: ω² with ω = 2π·10 rad/s (the campaign's hil gains)
    kd: 125.66     # 1/s: 2ζω, ζ = 1
    reference:
      log: planar_hil_reference.csv
      coordinates: {rp_x: /q/root/x, rp_y: /q/root/y, rp_psi: /q/root/psi, sr_wheel: /q/sr_wheel,
                    sr_joint1: /q/sr_joint1, sr_joint2: /q/sr_joint2, sr_joint3: /q/sr_joint3,
                    sr_joint4: /q/sr_joint4}
simulation: {duration: 2}
