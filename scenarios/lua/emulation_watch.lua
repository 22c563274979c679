-- Watches an emulation as it runs (scenarios/planar_testbed_lua.yaml; docs/scripting.md): logs
-- the power that the platform's motion puts through the sensor and the SR's linear momentum,
-- which a perfect emulation keeps at zero, and stops the run when the momentum passes a bound
-- (a loop gone unstable), saying when.
local ff = freefloat
local bound = 0.05   -- kg m/s: about ten times the 0.0042 kg m/s FF PID leaves here

-- Handles, resolved once: on_tick reads by index.
local px, py = ff.property("/sr/momentum/linear/x"), ff.property("/sr/momentum/linear/y")
local fx, fy, tz = ff.property("/ft/wrench/fx"), ff.property("/ft/wrench/fy"), ff.property("/ft/wrench/tz")
local vx, vy, wz = ff.property("/v/rp_x"), ff.property("/v/rp_y"), ff.property("/v/rp_psi")
local psi = ff.property("/q/rp_psi")
local power = ff.signal("interface_power", "W")
local momentum = ff.signal("momentum", "kg m/s")
local peak, peak_time = 0, 0

function on_tick(t)
  -- The sensor's force is in its frame e, turned by the platform's angle.
  local c, s = math.cos(ff.get(psi)), math.sin(ff.get(psi))
  local f_x = c * ff.get(fx) - s * ff.get(fy)
  local f_y = s * ff.get(fx) + c * ff.get(fy)
  ff.set(power, f_x * ff.get(vx) + f_y * ff.get(vy) + ff.get(tz) * ff.get(wz))
  local p = math.sqrt(ff.get(px) ^ 2 + ff.get(py) ^ 2)
  ff.set(momentum, p)
  if p > peak then peak, peak_time = p, t end
  if p > bound then
    ff.stop(string.format("the SR's linear momentum %.3g kg m/s passed %.3g kg m/s at t = %.3f s", p, bound, t))
  end
end

function on_stop(reason)
  print(string.format("emulation_watch: %s; peak SR momentum %.3g kg m/s at t = %.3f s", reason, peak, peak_time))
end
