# A Monte Carlo campaign (docs/montecarlo.md): `freefloat campaign montecarlo` runs it. 1000
# runs of force feedback against HIL tracking of a mis-modelled SR, each with its own
# non-uniform model error (every body's mass, CoM and inertia off by its own draw), its own
# sensor imperfections and a platform levelled to within a millimetre per metre. Every key of
# the campaign file can be drawn; paths are relative to this file.
name: FF against HIL-MT2 under random model and sensor errors
campaign: planar_campaign.yaml
overrides:                  # merged over the campaign file: the nominal values the draws replace
  excitation_start: 0.3     # s: the SR starts moving after the force loops' tare (as in the lab)
  excitation_scale: 1       # the sets' voltages as written: drawn below
  ff:                       # tare: 200 ticks, the force loops learn the sensor's bias and the tilt's
    tare: 200               #   load with the SR at rest, as a lab does (a Net F/T "bias"); the torque
    torque: {kp: 0.25, ki: 100}   # loop detuned as the lab's for a sample of latency (scenarios/planar_lab.yaml)
  ff2:
    tare: 200
    torque: {kp: 0.25, ki: 100, kii: 1000}
  sensor:                   # the Mini40 as the force loops read it (docs/sensing.md)
    noise: [0.01, 0.01, 0.02, 0.00025, 0.00025, 0.00025]     # N, N m: one count, SI-40-2
    bias: [0, 0, 0, 0, 0, 0]                                  # N, N m: drawn below
    misalignment: [0, 0, 0]                                   # rad: roll, pitch, yaw of the sensor frame
    latency: 0                                                # samples: drawn below
  testbed_plant:
    platform_tilt: [0, 0, 0]                                  # rad: drawn below
    motors: {re65_48v: {coulomb_friction: 0.035547}}         # N m: the platform's motors, drawn below
runs: 1000
seed: 2026
sets: [1, 2, 3, 4, 5, 6, 7, 8]   # a run's set, drawn uniformly: arm group A, 0.5 to 4 rad/s
emulations: [HIL-ASR-MT2, FF-ASR, FF2-ASR]   # each against AT; the first is the reductions' baseline
variables:
  body_mass:                # each body's mass scale on its own: a lab scale's ±3 % (1σ)
    keys: [msr2.sr_base.mass, msr2.sr_wheel_link.mass, msr2.sr_link1.mass, msr2.sr_link2.mass,
           msr2.sr_link3.mass, msr2.sr_link4.mass]
    normal: {mean: 1, std: 0.03}
    min: 0.9
    max: 1.1
  body_inertia:             # inertia about the CoM: CAD against the built robot, ±10 % (1σ)
    keys: [msr2.sr_base.inertia, msr2.sr_wheel_link.inertia, msr2.sr_link1.inertia,
           msr2.sr_link2.inertia, msr2.sr_link3.inertia, msr2.sr_link4.inertia]
    lognormal: {median: 1, sigma: 0.1}
  body_com:                 # CoM offsets in the plane, m: ±3 mm (1σ) on each body
    unit: m
    keys: ["msr2.sr_base.com[0]", "msr2.sr_base.com[1]", "msr2.sr_link1.com[0]", "msr2.sr_link1.com[1]",
           "msr2.sr_link2.com[0]", "msr2.sr_link2.com[1]", "msr2.sr_link3.com[0]", "msr2.sr_link3.com[1]",
           "msr2.sr_link4.com[0]", "msr2.sr_link4.com[1]"]   # quoted: [ ] inside a YAML flow list
    normal: {mean: 0, std: 0.003}
    min: -0.01
    max: 0.01
  force_bias:               # N: offsets since the last tare
    unit: N
    keys: ["sensor.bias[0]", "sensor.bias[1]"]
    normal: {mean: 0, std: 0.05}
  torque_bias:              # N m
    unit: N.m
    keys: ["sensor.bias[5]"]
    normal: {mean: 0, std: 0.002}
  sensor_yaw:               # rad: the sensor mounted off its nominal yaw
    unit: rad
    keys: ["sensor.misalignment[2]"]
    uniform: {min: -0.01, max: 0.01}
  tilt:                     # rad: roll and pitch of the platform, 0.5 mm per metre (1σ, EST)
    unit: rad
    keys: ["testbed_plant.platform_tilt[0]", "testbed_plant.platform_tilt[1]"]
    normal: {mean: 0, std: 0.0005}
  excitation:               # the arm's drive voltages: the set's, from half to one and a half times
    keys: [excitation_scale]
    uniform: {min: 0.5, max: 1.5}
  force_noise:              # N: the force channels' noise, about the SI-40-2's count (docs/sensing.md)
    unit: N
    keys: ["sensor.noise[0]", "sensor.noise[1]"]
    lognormal: {median: 0.01, sigma: 0.3}
  latency:                  # samples of transport delay: 0 or 1, evenly
    unit: samples
    keys: [sensor.latency]
    uniform: {min: -0.5, max: 1.5}
    whole: true
  friction:                 # N m: the RE 65's Coulomb friction, a factor of 1.35 either way (1σ)
    unit: N.m
    keys: [testbed_plant.motors.re65_48v.coulomb_friction]
    lognormal: {median: 0.035547, sigma: 0.3}
