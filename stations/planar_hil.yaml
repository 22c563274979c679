# Hardware in the loop without hardware: stations/planar_sim.yaml with the force-torque sensor
# read through the Net F/T driver from an emulated box on 127.0.0.1, which streams what the
# simulated sensor reads. The station's force path is then the lab's: UDP datagrams, RDT
# records, counts, the drain-and-average of every tick. docs/station.md.
include: planar_sim.yaml
name: planar testbed, simulated, Net F/T over UDP
# The box's transport is the network's here: the scenario's one tick of DAQ latency would come
# on top of it (the station reads each tick the records of the tick before), and the force loop,
# tuned for one tick, goes unstable with two.
scenario_set: ["instruments.wrench.latency=0"]
log:
  file: station_planar_hil.csv
devices:
  ft:
    kind: force_torque
    backend: netft
    counts_per_force: 1000000     # the box's cfgcpf and cfgcpt: read them from its web page
    counts_per_torque: 1000000
    emulate: {rate: 7000, records_per_datagram: 7}   # the box's fastest stream, buffered
watchdogs:                      # a real box deserves timeout: 0.005; this one is a thread of the
  ft: {timeout: 0.05, stale_ticks: 3, error_budget: 20, range: [40, 40, 120, 2, 2, 2]}
                                # station's own machine, which a loaded or virtual machine stalls
                                # for up to 16 ms (docs/station.md, loop timing)
