-- A solitary wave carries a floating block onto a vertical seawall (debris impact). The seawall
-- flume of scenes/seawall.lua (Goring piston at x = 0, wall at 2.5 m) with a block floating at
-- its Archimedes draft `gap` in front of the wall. bodies.csv has the block's path and, in its
-- Cx column, the wall's push on it (minus its impact on the wall); forces.csv the water's force
-- on the wall and on the block. block = false runs the same wave onto the bare wall.
--   flume run scenes/debris_seawall.lua [--set eps=0.4] [--set gap=0.05] [--set dx=0.01]
local d       = param("d", 0.2)          -- still water depth [m]
local eps     = param("eps", 0.4)        -- wave height over depth H/d [-]
local dx      = param("dx", 0.01)        -- cell size [m]
local b       = param("b", 0.1)          -- block length (core polygon) [m]
local h       = param("h", 0.05)         -- block height (core polygon) [m]
local density = param("density", 500)   -- block density [kg/m^3]
local gap     = param("gap", 0.05)       -- from the block's front face to the wall [m]
local frames  = param("frames", true)
local block   = param("block", true)    -- false: no block (the wall's force without it)
local scheme  = param("scheme", "paper") -- paper, apic or projection

local L, r = 2.5, 2e-3                   -- flume length, sphero-radius (contact{} default) [m]
local draft = density / 1000 * (h + 2 * r)
local x1 = L - gap - r                   -- the block's front (core) face
local z0 = d - draft + r                 -- its bottom (core) face

flume  { length = L, height = 0.6, dx = dx, ppc = 4 }
water  { depth = d }
local wave = solitary { height = eps * d, depth = d }
piston { x = 0, wave = wave }
wall   { x = L, name = "seawall" }
if block then
  body { name = "block", density = density, fixed = false,
         polygon = { {x1 - b, z0}, {x1, z0}, {x1, z0 + h}, {x1 - b, z0 + h} } }
end
gauge  { x = 1.0, name = "G1" }
force  { body = "seawall" }
if block then force { body = "block" } end
runup  { body = "seawall" }
-- run 1 s past the crest's arrival at the wall
output { until_t = wave:arrival(L) + 1.0, every = 0.02, frames = frames }
solver { scheme = scheme }
render { region = { 1.5, 0.0, L, 0.5 }, field = "speed" }
