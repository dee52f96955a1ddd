-- A solitary wave shoals on a plane slope and hits a seawall at its top (Ren et al. 2025,
-- Sec. 5). A flat stretch B, then the slope s = 1/10, 1/12 or 1/15 rising to a crest above
-- still water, where the seawall stands. A control volume two cells wide where still water
-- meets the slope gives the Froude number (the paper's Figs. 21-23), and the wall's force
-- history. `flume validate slope` plots Fr = V / sqrt(g d) against tau = (t - t_toe) sqrt(g/d),
-- t_toe the time the incident crest passes the toe (gauge G2, its largest elevation before the
-- control volume gets wet): the wave's time on the slope, free of the flat run B and the
-- paddle's start-up, which the paper's flume need not share. The local depth at the toe is d.
local d      = param("d", 0.2)          -- still water depth over the flat bed [m]
local eps    = param("eps", 0.3)        -- incident H/d [-]
local s      = param("s", 1 / 15)       -- slope gradient (rise over run)
local B      = param("B", 2.0)          -- flat length between the paddle and the toe [m]
local crest  = param("crest", 0.25)     -- crest of the slope (foot of the seawall) above the bed [m]
local dx     = param("dx", 0.01)        -- cell size [m]
-- points per cell: with the paper's 4 a wave loses 0.3-0.7 % of H per m, with 9 a placed one none
local ppc    = param("ppc", 4)
local scheme = param("scheme", "paper")
local frames = param("frames", false)

local x_top = B + crest / s             -- where the slope reaches its crest [m]
local L = x_top + 0.10                  -- the seawall stands 0.1 m behind the crest
flume  { length = L, height = crest + 0.4, dx = dx, ppc = ppc }
water  { depth = d }
piston { x = 0, wave = solitary { height = eps * d, depth = d } }
slope  { x0 = B, gradient = s, x1 = x_top, name = "slope" }
wall   { x = L, bottom = crest, name = "seawall" }
gauge  { x = 0.5 * B, name = "G1" }
gauge  { x = B, name = "G2" }                -- the toe: t_toe, the time origin of validate
-- the control volume: two cells wide, just seaward of where still water meets the slope
local x_shore = B + d / s
control_volume { box = { x_shore - 2 * dx, 0, x_shore, crest + 0.3 }, name = "CV" }
force  { body = "seawall" }
runup  { body = "seawall" }
local until_t = param("until_t", (B + crest / s) / math.sqrt(9.81 * d) + 4.0) -- [s]
output { until_t = until_t, every = 0.01, frames = frames }
solver { scheme = scheme }
