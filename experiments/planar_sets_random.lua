-- Excitation sets drawn at random (docs/scripting.md): `freefloat campaign planar --sets
-- experiments/planar_sets_random.lua [--set sets_seed=N]`. Each set drives the SR's four arm
-- joints with sines of one rate and of random amplitude and phase; the same seed gives the same
-- sets. Returns what a sets file holds (docs/campaign.md): a list of tables with its keys.
local params = ...
local count = 12
local rates = {0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4}   -- rad/s, the 55-set campaign's arm rates
-- Amplitudes stay in 1-2.5 V: below ~1.3 V the MX-28's friction holds a joint, and 3 V at
-- 0.5 rad/s already swings joint 1 near its 150 degree stop (experiments/planar_sets.yaml).
local function uniform(lo, hi) return lo + (hi - lo) * math.random() end

local sets = {}
for k = 1, count do
  local omega = rates[math.random(#rates)]
  local inputs = {}
  for j = 1, 4 do
    inputs["V:sr_joint" .. j] = {sine = {amplitude = uniform(1.0, 2.5), omega = omega,
                                         phase = uniform(0, 2 * math.pi)}}
  end
  sets[k] = {name = string.format("random-%d-w%g", k, omega), group = "random arm (seed " .. params.seed .. ")",
             omega = omega, inputs = inputs}
end
return sets
