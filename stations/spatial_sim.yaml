# The control station on the simulated spatial testbed (scenarios/spatial_testbed.yaml: the SR
# on the iiwa's flange through the six-axis sensor, FF-OS with the SR's joints compensated),
# every device on the `sim` backend. The soft limits are the iiwa 14's own, 5° inside its joint
# ranges, at its rated joint speeds (KUKA's LBR iiwa specification, the URDF's <limit>s).
# docs/station.md.
name: spatial testbed, simulated
scenario: ../scenarios/spatial_testbed.yaml
duration: 5
autostart: true
log:
  file: station_spatial_sim.csv
  signals: ["/ft/measured/*", "/sr/com/**", "/q/rp_*", "/q/sr_joint*", "/controller/**", "/station/**"]
devices:
  ft:       {kind: force_torque, backend: sim}
  encoders: {kind: encoders, backend: sim}
  iiwa:     {kind: drives, backend: sim, inputs: ["V:rp_joint1", "V:rp_joint2", "V:rp_joint3", "V:rp_joint4",
                                                "V:rp_joint5", "V:rp_joint6", "V:rp_joint7"]}
  sr:       {kind: drives, backend: sim}     # the SR's six joints
watchdogs:
  ft: {stale_ticks: 3, range: [660, 660, 1980, 60, 60, 60]}   # a Delta-class sensor's range (EST)
limits:
  positions:                  # rad: ±170°, ±120°, ±170°, ±120°, ±170°, ±120°, ±175°, less 5°
    rp_joint1: [-2.88, 2.88]
    rp_joint2: [-2.01, 2.01]
    rp_joint3: [-2.88, 2.88]
    rp_joint4: [-2.01, 2.01]
    rp_joint5: [-2.88, 2.88]
    rp_joint6: [-2.01, 2.01]
    rp_joint7: [-2.97, 2.97]
  speeds: {rp_joint1: 1.48, rp_joint2: 1.48, rp_joint3: 1.75, rp_joint4: 1.31, rp_joint5: 2.27,
           rp_joint6: 2.36, rp_joint7: 2.36}                   # rad/s
  wrench: [40, 40, 250, 10, 10, 5]   # N, N m: Fz holds the SR's weight (185 N); the arm adds 15 N, 3 N m
