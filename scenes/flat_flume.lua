-- Generation and propagation of a solitary wave in a 15 m flat flume (Ren et al. 2025, case 1
-- and case 2): d = 0.2 m, H = 0.1 m, 0.01 m cells, 4 points per cell, gauges G1-G4 and five
-- velocity probe arrays V1-V5 0.25 m apart, V3 on the crest at t = 3 s, points every 0.02 m
-- from the bed up. Compare with third-order theory (Grimshaw 1971; `flume validate flat`).
local d      = param("d", 0.2)          -- still water depth [m]
local H      = param("H", 0.1)          -- wave height [m]
local dx     = param("dx", 0.01)        -- cell size [m]
local length = param("length", 15.0)    -- flume length [m]
local until_t = param("until_t", 8.0)   -- [s]
local scheme = param("scheme", "paper")
local theory = param("theory", "goring") -- paddle: goring (the paper's), kdv, third or exact
local precision = param("precision", "f64")
local frames = param("frames", false)

flume  { length = length, height = 2.5 * d, dx = dx, ppc = 4 }
water  { depth = d }
piston { x = 0, wave = solitary { height = H, depth = d, theory = theory } }
for i, x in ipairs { 2.5, 5.0, 7.5, 10.0 } do
  if x < length - 1 then gauge { x = x, name = "G" .. i } end
end
-- the Goring crest at t = 3 s: c t - lambda, c = sqrt(g (d + H)), k lambda = 3.8 (eta = 0.002 H
-- at the paddle when it starts)
local k = math.sqrt(3 * H / (4 * d ^ 3))
local x3 = math.sqrt(9.81 * (d + H)) * 3.0 - 3.8 / k
local zs = {}
for z = 0.02, d + H - 0.01, 0.02 do zs[#zs + 1] = z end
for i = 1, 5 do
  local x = x3 + (i - 3) * 0.25
  if x > 0.5 and x < length - 0.5 then probe { x = x, z = zs, name = "V" .. i } end
end
output { until_t = until_t, every = 0.02, frames = frames }
render { region = { 0, 0, length, 2 * d } }
solver { scheme = scheme, precision = precision }
