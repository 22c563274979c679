# The control station on the simulated planar lab (scenarios/planar_lab.yaml: the SR excited by
# its arm on the misaligned testbed, the Mini40 through its noise, bias and latency, force
# feedback with the CoM regulator), every device on the `sim` backend: the station's loop, its
# watchdogs, limits and log around `freefloat run`'s own plant. docs/station.md.
name: planar testbed, simulated
scenario: ../scenarios/planar_lab.yaml
duration: 10                  # s; `duration: ~` runs until the operator finalizes
autostart: true               # arm and start at the first tick (the console's `a`, `s` otherwise)
log:
  file: station_planar_sim.csv
  signals: ["/ft/measured/*", "/sr/com/**", "/q/rp_*", "/q/sr_joint*", "/controller/**", "/station/**"]
devices:                      # the lab's devices, each on a backend
  ft:        {kind: force_torque, backend: sim}
  encoders:  {kind: encoders, backend: sim}    # every encoder of the scenario
  drives:    {kind: drives, backend: sim}      # every V: input
watchdogs:
  ft: {stale_ticks: 3, range: [40, 40, 120, 2, 2, 2]}   # SI-40-2's calibrated range, N and N m
limits:
  positions: {rp_x: [-0.19, 0.19], rp_y: [-0.15, 0.15]}  # m: inside the rails' end stops (±0.2, ±0.16)
  speeds: {rp_x: 0.142, rp_y: 0.142}     # m/s: the screws' rated speed (the URDF's limit)
  wrench: [15, 15, 60, 2, 2, 1]   # N, N m: the arm's reactions are a few N; Fz holds the SR's 33 N weight
