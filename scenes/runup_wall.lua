-- Run-up of a solitary wave on a vertical wall at the end of a flat flume (Ren et al. 2025,
-- Sec. 4.3): 2.5 m flume, d = 0.2 m, a fixed SDEM wall at x = 2.5 m. Compare R/d with Su &
-- Mirie (1980) R/d = 2 eps + eps^2/2 + 3/4 eps^3 and Chan & Street (1970); `flume validate
-- runup` sweeps eps = H/d = 0.1 .. 0.6.
local d      = param("d", 0.2)          -- still water depth [m]
local eps    = param("eps", 0.3)        -- H/d [-]
local dx     = param("dx", 0.01)        -- cell size [m] (the paper's resolution)
local scheme = param("scheme", "paper") -- paper or apic
local theory = param("theory", "goring") -- paddle: goring (the paper's), kdv, third or exact
local precision = param("precision", "f64")
-- the crest reaches the wall at (L + lambda) / c: Goring's paddle starts it lambda = 3.8 / k
-- behind (eta = 0.002 H), k = sqrt(3 H / (4 d^3)), c = sqrt(g (d + H)); run 1.2 s past that,
-- through the maximum run-up and the retreat
local k = math.sqrt(3 * eps / (4 * d * d))
local t_wall = (2.5 + 3.8 / k) / math.sqrt(9.81 * d * (1 + eps))
local until_t = param("until_t", t_wall + 1.2)   -- [s]
local frames = param("frames", false)

flume  { length = 2.5, height = 0.7, dx = dx, ppc = 4 }
water  { depth = d }
piston { x = 0, wave = solitary { height = eps * d, depth = d, theory = theory } }
wall   { x = 2.5, name = "seawall" }
gauge  { x = 0.5, name = "G1" }
gauge  { x = 1.5, name = "G2" }
gauge  { x = 2.0, name = "G3" }
force  { body = "seawall" }
runup  { body = "seawall" }
output { until_t = until_t, every = 0.01, frames = frames }
solver { scheme = scheme, precision = precision }
