# The thesis's planar experiment in simulation (Chapter IV, the hardware table): the SR,
# without wheel or thrusters, excited by its arm for 20 s on the misaligned testbed; the
# Mini40 read through Mini40-class noise, bias, quantisation and latency, the encoders at
# their resolution; force feedback with the CoM regulator. `freefloat campaign planar-lab`
# runs it with and without the regulator (docs/campaign.md).
include: ../models/planar_testbed_lab.yaml
name: planar lab run, FF + CoM regulator, arm excitation
instruments:
  seed: 7
  wrench:                      # SI-40-2: one count of noise and resolution (docs/sensing.md)
    noise:      [0.01, 0.01, 0.02, 0.00025, 0.00025, 0.00025]   # N, N m
    resolution: [0.01, 0.01, 0.02, 0.00025, 0.00025, 0.00025]
    bias:       [0.05, -0.04, 0.1, 0.002, -0.0015, 0.0005]        # EST: offsets since the last tare
    latency:    1                                                  # samples: the DAQ's one-tick transport (EST)
  encoders:
    rp_x: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}   # RE 65, 500 lines x 4 (EST)
    rp_y: {counts_per_revolution: 2000, gear_ratio: 4.3, lead: 0.010}
    rp_psi: {counts_per_revolution: 2000, gear_ratio: 12}
    sr_joint1: {counts_per_revolution: 4096}                            # MX-28 [H3.6]
    sr_joint2: {counts_per_revolution: 4096}
    sr_joint3: {counts_per_revolution: 4096}
    sr_joint4: {counts_per_revolution: 4096}
controller:
  force_feedback:              # the campaign's force loop (experiments/planar_campaign.yaml); the torque
    tare: 200                  # loop detuned for the sensor's one-sample latency: the campaign's kp 4,
    force:  {kp: 0.1, ki: 1500, input_filter: 0.02}   # ki 1200 go unstable with it, as do kp 1 or ki 200
    torque: {kp: 0.25, ki: 100}
    com:    {kp: 1000, ki: 0, kd: 0, mass: 0, height: 0}   # V/m; 300 leaves 14 cm of drift in 20 s, 3000 goes unstable
inputs:                        # the arm, 1-2 rad/s, from 0.3 s: the 0.2 s tare sees the SR at rest (a tare
                               # that overlapped the arm's first motion learnt its reaction as an offset,
                               # and the yaw loop then spun the SR up: docs/campaign.md)
  V:sr_joint1: {min: -12, max: 12, excitation: {sine: {amplitude: 3, omega: 1.0, start: 0.3}}}
  V:sr_joint2: {min: -12, max: 12, excitation: {sine: {amplitude: 2.5, omega: 1.5, start: 0.3}}}
  V:sr_joint3: {min: -12, max: 12, excitation: {sine: {amplitude: 2, omega: 2.0, start: 0.3}}}
  V:rp_x: {min: -48, max: 48}
  V:rp_y: {min: -48, max: 48}
  V:rp_psi: {min: -48, max: 48}
simulation:
  duration: 20
  control_period: 0.001
  integrator: dopri5
  rtol: 1.0e-6
  atol: 1.0e-8
  on_limit: warn               # pure FF drifts onto the rails' end stops (docs/campaign.md): the run
                               # goes on and says so at the end
log:
  file: planar_lab.csv
  period: 0.01
  signals: ["/ft/measured/*", "/sr/com/**", "/q/rp_*", "/q/sr_joint*", "/controller/**"]
