-- The thesis's force-feedback PID (III.34-III.35) as a Lua controller: the interface force
-- turned into the inertial frame by the platform's angle, a PID per axis on F_x, F_y and tau_z
-- to the platform's three voltages, with the C++ controller's tare and input low-passes. It
-- computes what control/force_feedback.cpp computes, in the same order, so that the two logs
-- agree to rounding (scenarios/planar_testbed_lua.yaml; docs/scripting.md).
local params, context = ...
local period = context.period
local cos, sin, min, max = math.cos, math.sin, math.min, math.max  -- locals: no table look-up per tick

local joints = params.platform_joints or {"rp_x", "rp_y", "rp_psi"}
local inputs = {"V:" .. joints[1], "V:" .. joints[2], "V:" .. joints[3]}
local psi_encoder = context.encoder[joints[3]]
assert(psi_encoder, "no encoder on " .. joints[3] .. " (the scenario's instruments.encoders)")

-- One PID channel as control/pid.cpp: backward-Euler integral, frozen while the output is
-- saturated and the error pushes further in; derivative through 1/(T_f s + 1).
local function pid(gains, input)
  local kp, ki, kd = gains.kp or 0, gains.ki or 0, gains.kd or 0
  local tf = gains.derivative_filter or 0
  local lo, hi = context.input[input].min, context.input[input].max
  local integral, derivative, previous, first = 0, 0, 0, true
  local channel = {}
  function channel.update(e)
    if first then
      previous = e
      first = false
    end
    derivative = (tf * derivative + kd * (e - previous)) / (tf + period)
    previous = e
    local candidate = integral + ki * e * period
    local u = kp * e + candidate + derivative
    if (u < hi or e < 0) and (u > lo or e > 0) then integral = candidate end
    return min(max(kp * e + integral + derivative, lo), hi)
  end
  function channel.reset()
    integral, derivative, previous, first = 0, 0, 0, true
  end
  return channel
end

local force, torque = params.force or {}, params.torque or {}
local pid_x, pid_y, pid_psi = pid(force, inputs[1]), pid(force, inputs[2]), pid(torque, inputs[3])
-- Backward-Euler low-passes on the readings: a = T_f / (T_f + T).
local tf_force, tf_torque = force.input_filter or 0, torque.input_filter or 0
local a_force, a_torque = tf_force / (tf_force + period), tf_torque / (tf_torque + period)
local tare_samples = params.tare or 0

local ticks, first = 0, true
local tare = {0, 0, 0}        -- F_x, F_y, tau_z at rest
local filtered = {0, 0, 0, 0, 0, 0}
local reading = {0, 0, 0, 0, 0, 0}  -- reused: a tick allocates nothing

local controller = {
  outputs = inputs,
  signals = {{"ff/force_inertial/x", "N"}, {"ff/force_inertial/y", "N"}, {"ff/torque/z", "N m"}},
}

function controller.reset()
  pid_x.reset(); pid_y.reset(); pid_psi.reset()
  ticks, first = 0, true
  tare = {0, 0, 0}
end

function controller.update(m, u, s)
  local w = m.wrench
  if ticks < tare_samples then  -- hold still and learn the in-plane offsets
    tare[1] = tare[1] + w[1] / tare_samples
    tare[2] = tare[2] + w[2] / tare_samples
    tare[3] = tare[3] + w[6] / tare_samples
    ticks = ticks + 1
    u[1], u[2], u[3] = 0, 0, 0
    s[1], s[2], s[3] = 0, 0, 0
    return
  end
  reading[1], reading[2], reading[3] = w[1] - tare[1], w[2] - tare[2], w[3]
  reading[4], reading[5], reading[6] = w[4], w[5], w[6] - tare[3]
  if first then
    for k = 1, 6 do filtered[k] = reading[k] end
    first = false
  end
  for k = 1, 6 do
    local a = k == 6 and a_torque or a_force
    filtered[k] = a * filtered[k] + (1.0 - a) * reading[k]
  end
  -- III.34: the in-plane force into the inertial frame, psi_RP from the encoder.
  local psi = m.encoders[psi_encoder]
  local c, sn = cos(psi), sin(psi)
  local fx = c * filtered[1] - sn * filtered[2]
  local fy = sn * filtered[1] + c * filtered[2]
  local tz = filtered[6]
  s[1], s[2], s[3] = fx, fy, tz
  -- III.35: drive the interface wrench to zero.
  u[3] = pid_psi.update(tz)
  u[1] = pid_x.update(fx)
  u[2] = pid_y.update(fy)
end

return controller
