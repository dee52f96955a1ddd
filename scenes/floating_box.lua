-- A free box floating in still water: it starts at rest with its bottom `offset` below
-- (or, negative, above) the draft Archimedes gives it, and heaves about that draft.
--   flume run scenes/floating_box.lua [--set density=500] [--set offset=0.01] [--set dx=0.01]
-- bodies.csv has its centroid and velocities, forces.csv the water's force on it.
-- Archimedes: the dilated box (b + 2 r) x (h + 2 r) of density rho_b floats with a draft
-- T = rho_b / rho (h + 2 r) below the still level (the rounded corners change it by 1e-4 of T).
local d       = param("d", 0.3)         -- still water depth [m]
local b       = param("b", 0.2)         -- box width (core polygon) [m]
local h       = param("h", 0.1)         -- box height (core polygon) [m]
local density = param("density", 500)  -- box density [kg/m^3]
local offset  = param("offset", 0.0)    -- start below the Archimedes draft by this [m]
local L       = param("L", 2.0)         -- flume length [m]
local dx      = param("dx", 0.01)       -- cell size [m]
local ppc     = param("ppc", 4)
local until_t = param("until_t", 3.0)   -- [s]
local every   = param("every", 0.01)    -- output interval [s]
local frames  = param("frames", false)
local fixed   = param("fixed", false)   -- hold the box where it starts (its buoyancy in forces.csv)
local gn      = param("gn", 0.15)       -- the box's contact dashpot with the water (Table 2)
-- paper or apic (the water meets the box through the contact springs) or projection
-- (incompressible: the box is a moving solid boundary, two-way coupled in the pressure solve)
local scheme  = param("scheme", "paper")

local r = 2e-3  -- sphero-radius (contact{} default) [m]
local draft = density / 1000 * (h + 2 * r)
local z0 = d - draft - offset + r         -- bottom of the core polygon
local x0 = 0.5 * (L - b)

flume  { length = L, height = d + h + 0.2, dx = dx, ppc = ppc }
water  { depth = d }
body   { name = "box", polygon = { {x0, z0}, {x0 + b, z0}, {x0 + b, z0 + h}, {x0, z0 + h} },
         density = density, fixed = fixed, gn = scheme ~= "projection" and gn or nil }
force  { body = "box" }
gauge  { x = 0.25 * x0, name = "left" }     -- the still level away from the box
gauge  { x = L - 0.25 * x0, name = "right" }
output { until_t = until_t, every = every, frames = frames }
solver { scheme = scheme }
render { region = { x0 - 0.3, d - 0.2, x0 + b + 0.3, d + 0.15 }, field = "pressure" }
