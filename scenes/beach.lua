-- A solitary wave runs up a plane beach of 1:19.85, the beach of Synolakis' (1987) laboratory
-- experiments (tests/data/reference/synolakis_1987_beach_runup.csv: 77 runs, H/d 0.005-0.63,
-- breaking for H/d > 0.045). The exact wave is placed in the water half a wavelength seaward of
-- the toe, as in the experiments' analysis; runup.csv and summary.json's runup_max are the highest
-- water touching the beach above the still water, as his run-up gauge read it. summary.json's
-- breaking gives where the wave breaks, and the breaker type its slope parameter predicts.
--   flume run scenes/beach.lua [--set eps=0.3] [--set dx=0.01] [--set scheme=projection]
--   flume study scenes/studies/beach.lua -j 2     (R/d against H/d, with the data)
-- The beach has bed friction (Manning's n = `manning`, couple/friction.hpp): without it the
-- uprush's thin film slides up a frictionless plane as far as its speed at the shoreline carries
-- it, and thinner films at finer cells run farther. n = 0.01 s/m^(1/3) is a smooth laboratory
-- surface (Chow 1959, Table 5-6: glass 0.009-0.013); --set manning=0 is the frictionless bed.
local d      = param("d", 0.2)             -- still water depth over the flat bed [m]
local eps    = param("eps", 0.3)           -- wave height over depth H/d [-]
local dx     = param("dx", 0.02)           -- cell size [m]
local ppc    = param("ppc", 4)
local scheme = param("scheme", "paper")
local frames = param("frames", false)
local cot    = param("cot", 19.85)         -- the beach: 1 rise in `cot` run (Synolakis': 19.85)
local manning = param("manning", 0.01)     -- the beach's Manning n [s/m^(1/3)]

local wave = solitary { height = eps * d, depth = d, theory = "exact" }
local half = 0.5 * wave.wavelength         -- crest to where eta = 0.01 H [m]
local crest = half + 0.2                   -- the crest, a little more than that from the left end
local toe = crest + half                   -- the toe of the beach [m]
-- the beach rises this far above the bed [m]: above the highest run-up of the data (R/d 0.86)
local top = 2 * d
local L = toe + top * cot                  -- the flume ends where the beach does
flume  { length = L, height = top + 0.15, dx = dx, ppc = ppc }
water  { depth = d, wave = wave, crest = crest }
slope  { x0 = toe, gradient = 1 / cot, name = "beach", manning = manning }
gauge  { x = toe, name = "toe" }
gauge  { x = toe + 0.5 * d * cot, name = "mid" }   -- half way to the still-water shoreline
runup  { body = "beach" }
-- the crest up the beach and where it breaks (crest water as fast as the crest), breaking.csv
breaking { slope = "beach" }
-- until the run-down: the crest reaches the shoreline after about (toe - crest + d cot / 2) / c
output { until_t = (toe - crest + 2 * d * cot) / wave.celerity + 2.0, every = 0.02,
         frames = frames }
solver { scheme = scheme }
render { region = { toe, 0, L, top + 0.1 }, field = "speed" }
