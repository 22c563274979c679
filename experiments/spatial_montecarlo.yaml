# A Monte Carlo campaign over the spatial testbed (docs/montecarlo.md): `freefloat campaign
# montecarlo experiments/spatial_montecarlo.yaml` runs it. FF-TJ (the thesis's) and FF-OS (ours)
# when the lab's model of the SR is off by a weighing error the calibration at rest must absorb,
# and the iiwa starts from other postures than the one the gains were tuned in.
name: FF-TJ and FF-OS under a mis-weighed SR and other start postures
campaign: spatial_campaign.yaml
overrides:
  lab_model_error:          # the lab's model: every SR body's mass moments scaled (drawn below)
    bodies: [sr_base, sr_link1, sr_link2, sr_link3, sr_link4, sr_link5, sr_link6]
    scale: 1
runs: 100
seed: 2026
sets: all
emulations: [FF-TJ, FF-OS]  # each against FREE; FF-TJ is the reductions' baseline
variables:
  lab_weighing:             # one scale for the whole SR: ±3 % (1σ), a group
    keys: [lab_model_error.scale]
    normal: {mean: 1, std: 0.03}
    min: 0.9
    max: 1.1
  shoulder:                 # rad: the iiwa's start posture about the tuned one (0.5, 1.4, 0.9)
    unit: rad
    keys: ["start.platform[1]"]
    uniform: {min: 0.4, max: 0.6}
  elbow:
    unit: rad
    keys: ["start.platform[3]"]
    uniform: {min: 1.3, max: 1.5}
  wrist:
    unit: rad
    keys: ["start.platform[5]"]
    uniform: {min: 0.8, max: 1.0}
