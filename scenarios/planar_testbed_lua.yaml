# The planar testbed (planar_testbed.yaml) under force feedback written in Lua: the thesis's FF
# PID (III.34-35) in lua/force_feedback_pid.lua, with the planar campaign's FF gains. The same
# run with `controller: {force_feedback: ...}` and these gains gives the same log to rounding
# (docs/scripting.md; a test checks it). The script lua/emulation_watch.lua logs the interface
# power and stops the run if the SR's linear momentum passes a bound.
include: planar_testbed.yaml
name: planar testbed, FF PID in Lua, arm excitation
controller:
  lua:
    file: lua/force_feedback_pid.lua
    platform_joints: [rp_x, rp_y, rp_psi]
    force:  {kp: 0.1, ki: 1500, input_filter: 0.02}   # V/N, V/(N s), s
    torque: {kp: 4, ki: 1200}                         # V/(N m), V/(N m s)
script: lua/emulation_watch.lua
inputs:
  V:rp_x: {min: -48, max: 48}
  V:rp_y: {min: -48, max: 48}
  V:rp_psi: {min: -48, max: 48}
simulation:
  integrator: dopri5
  rtol: 1.0e-6
  atol: 1.0e-8
log:
  file: planar_testbed_lua.csv
  signals: ["/q/rp_*", "/ft/measured/*", "/sr/momentum/linear/*", "/u/**", "/controller/**", "/script/**"]
