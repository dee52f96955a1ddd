// SceneDesc: a scene as plain data.
//
// The Lua scene API (src/scene) fills one of these and nothing else; compile() (sim/model.hpp)
// checks it as a whole and turns it into a const Model plus a mutable State. Every def carries
// the place in the scene file that made it, so an error found later still names file and line.
// Defaults here are the documented defaults of the scene API (README, "Scene API").
// SI units throughout; 2D: x along the flume from its left end, z up from the bed.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "core/vec.hpp"

namespace flume {

// --- parameters -------------------------------------------------------------------------------

// A scene parameter: `param(name, default)`; the type follows the default.
using ParamValue = std::variant<bool, double, std::string>;

struct ParamDef {
  std::string name;
  ParamValue value;         // the value in effect (default or --set override)
  bool overridden = false;  // came from --set
  SourceLoc loc;
};

// --- domain -----------------------------------------------------------------------------------

struct FlumeDef {
  double length = 0;  // [m] along x, from the left end (x = 0)
  double height = 0;  // [m] from the bed (z = 0) to the top of the domain
  double dx = 0.01;   // [m] background grid cell size
  int ppc = 4;        // material points per cell (a square number in 2D: 1, 4, 9, 16)
  // Grid boundary condition at the bed, ends and top: slip (free tangential motion) or no_slip.
  // Both are separable: water can leave a wall but not pass it.
  enum class Boundary { slip, no_slip } boundary = Boundary::slip;
  SourceLoc loc;
};

// --- water and waves --------------------------------------------------------------------------

struct SolitaryDef {
  double height = 0;  // [m] wave height H above still water
  double depth = 0;   // [m] still water depth d at the paddle
  // Paddle trajectory: "goring" = Goring (1978) implicit trajectory solved by Newton;
  // "kdv" = the paper's explicit KdV approximation (Ren et al. Eqs. 5-7); "third" and "exact" =
  // Goring's flux method with the third-order or the fully nonlinear wave (wave/piston.hpp).
  enum class Theory { goring, kdv, third, exact } theory = Theory::goring;
  SourceLoc loc;
};

struct WaterDef {
  enum class Kind { depth, box, polygon } kind = Kind::depth;
  double depth = 0;             // [m] still water level above the bed (Kind::depth)
  std::array<double, 4> box{};  // [m] x0, z0, x1, z1 (Kind::box)
  std::vector<Vec2> polygon;    // [m] counter-clockwise outline (Kind::polygon)
  double density = 1000;        // [kg/m^3] rest density rho0 (paper Table 2)
  double viscosity = 1e-3;      // [Pa s] dynamic viscosity mu (paper Table 2); 0 = inviscid
  // A solitary wave in the water at t = 0 (Kind::depth only), running +x with its crest at x =
  // crest [m]: surface, velocity and pressure from the theory (exact or third).
  std::optional<SolitaryDef> wave;
  double crest = 0;  // [m]
  SourceLoc loc;
};

// --- bodies -----------------------------------------------------------------------------------

// The sphero-radius and contact constants (paper Eqs. 28-29) a body uses unless it sets its own.
// The paper's constants act on the material points of a slab of out-of-plane thickness
// `thickness` (its 2D runs are one cell thick); flume's 2D forces are per metre of width, so a
// point feels kn delta / thickness [N/m]. With thickness = dx the paper's overlaps, contact
// periods and time step (Eq. 30) are reproduced exactly.
struct ContactDef {
  std::optional<double> sphero_radius;  // [m] dilation radius of the spheropolygon
  std::optional<double> kn;             // [N/m] normal spring stiffness per point
  std::optional<double> gn;             // [kg/s] normal dashpot per point
  std::optional<double> gt;             // [kg/s] tangential dashpot per point
  std::optional<double> thickness;      // [m] slab thickness the constants refer to (default dx)
  // keep the water points' centres out of the body after each step (couple/coupling.hpp; not
  // in the paper; default on)
  std::optional<bool> guard;
  // [s/m^(1/3)] Manning's n of the bed friction on the water (couple/friction.hpp; default 0,
  // the paper's frictionless bed); fixed bodies only
  std::optional<double> manning;
  // How a point's contact force enters P2G (Eqs. 28-29 into Eq. 12): "shape" spreads it with the
  // point's own shape functions, as the paper does with any external force (default for
  // "paper"); "surface" weights them by the linear hat at the traction point, renormalised, so
  // the force lands on the nodes at the water's boundary (default for "apic"). Scene-wide only.
  enum class Spread { shape, surface };
  std::optional<Spread> spread;
  SourceLoc loc;
};

// A piston wave-maker: a rigid kinematic SDEM plate whose water-side face rests at x.
struct PistonDef {
  std::string name = "piston";
  double x = 0;               // [m] rest position of the paddle face; the paddle moves +x
  double thickness = 0.05;    // [m] plate thickness (behind the face)
  std::optional<double> top;  // [m] top of the plate above the bed; default: the flume height
  double start = 0;           // [s] time at which the paddle starts moving
  // Distance from the rest face [m] at which the paddle's crest is made wave.height by
  // calibration before the run (app/calibrate.hpp); none: the paddle is driven for wave.height.
  std::optional<double> calibrate;
  SolitaryDef wave;
  ContactDef contact;
  SourceLoc loc;
};

// A fixed vertical wall; x is its water-side face, the wall extends to x + thickness.
struct WallDef {
  std::string name = "wall";
  double x = 0;               // [m]
  double thickness = 0.05;    // [m]
  std::optional<double> top;  // [m] crest height above the bed; default: the flume height
  double bottom = 0;          // [m] foot of the wall above the bed (a slope may lift it)
  ContactDef contact;
  SourceLoc loc;
};

// Fixed bathymetry: a plane slope rising from the bed at x0 with the given gradient (rise/run),
// up to x1 (default: the end of the flume) and flat beyond. The solid fills below the surface.
struct SlopeDef {
  std::string name = "slope";
  double x0 = 0;             // [m] toe of the slope on the bed
  double gradient = 0;       // [-] rise over run, e.g. 1/15
  std::optional<double> x1;  // [m] end of the sloping part
  double thickness = 0.05;   // [m] solid depth below the bed line at the toe (so it has area)
  ContactDef contact;
  SourceLoc loc;
};

// Any spheropolygon body. Fixed bodies never move; free bodies are integrated under gravity,
// coupling forces and body contacts (paper Eqs. 24-25).
struct BodyDef {
  std::string name;
  std::vector<Vec2> polygon;  // [m] core polygon outline, world coordinates at t = 0
  double density = 2000;      // [kg/m^3] SDEM density (paper Table 2)
  bool fixed = true;
  Vec2 velocity{0, 0};  // [m/s] initial velocity of a free body
  double omega = 0;     // [rad/s] initial angular velocity of a free body
  ContactDef contact;
  SourceLoc loc;
};

// --- probes -----------------------------------------------------------------------------------

struct GaugeDef {
  std::string name;
  double x = 0;  // [m]
  SourceLoc loc;
};

struct ProbeDef {
  std::string name;
  double x = 0;           // [m]
  std::vector<double> z;  // [m] elevations above the bed
  SourceLoc loc;
};

struct ForceDef {
  std::string body;           // name of the body the sensor sits on
  std::optional<Vec2> about;  // [m] moment reference point; default: the body's centroid
  SourceLoc loc;
};

struct RunupDef {
  std::string body;
  SourceLoc loc;
};

// A control volume: water inside a box; mean velocity magnitude, number of points, volume.
struct ControlVolumeDef {
  std::string name;
  std::array<double, 4> box{};  // [m] x0, z0, x1, z1
  SourceLoc loc;
};

// Pressure sensors on a body's face, like the transducers of a wave-impact experiment: one at
// each height z, on the face the water meets from -x ("left", a seawall's front) or from +x
// ("right"), reading the mean pressure over a disc of `diameter` (the face from z - D/2 to
// z + D/2).
struct PressureDef {
  std::string name;  // the sensors are name1, name2, ... (one z: name)
  std::string body;
  std::vector<double> z;           // [m] sensor centres above the bed
  std::optional<double> diameter;  // [m] default: one cell
  std::string face = "left";       // "left" or "right"
  SourceLoc loc;
};

// The water that passes over a body's crest (probe/overtopping.hpp): collected behind it, and
// the discharge through the crest section.
struct OvertoppingDef {
  std::string body;
  SourceLoc loc;
};

// Where a wave breaks on a slope (probe/breaking.hpp): its crest tracked from `from` to `to`.
struct BreakingDef {
  std::string slope;               // a slope{}'s name
  std::optional<double> from, to;  // [m] default: the whole flume
  SourceLoc loc;
};

// The surge front of a dam break: the farthest x the water reaches within `below` of the bed.
struct FrontDef {
  std::string name;
  std::optional<double> below;  // [m] height band above the bed; default: one cell
  SourceLoc loc;
};

// --- run control ------------------------------------------------------------------------------

struct OutputDef {
  double until_t = 0;           // [s] end of the simulation (required)
  double every = 0.02;          // [s] output interval for CSV rows, frames and VTK
  bool frames = false;          // write PNG frames
  bool vtk = false;             // write VTK point snapshots
  std::string color = "speed";  // point colouring field for frames
  SourceLoc loc;
};

struct SolverDef {
  // Presets: "paper" = GIMP + USL/FLIP as published (Ren et al.); "apic" = quadratic B-spline APIC;
  // both weakly compressible. "projection" = incompressible water (pressure projection on a
  // staggered grid, src/flow): no sound speed.
  enum class Scheme { paper, apic, projection } scheme = Scheme::paper;
  enum class Shape { gimp, quadratic, cubic };
  enum class Transfer { flip, apic };
  std::optional<Shape> shape;        // overrides the preset
  std::optional<Transfer> transfer;  // overrides the preset
  enum class Precision { f64, f32 } precision = Precision::f64;
  // [-] FLIP fraction in the FLIP/PIC blend (1 = pure FLIP). Default: 1 for "paper" (Eq. 16
  // is pure FLIP); 0.999 where a scene asks for FLIP transfers under another scheme (at 0.99 the
  // PIC share damps a solitary wave by 2.3 % over 1.5 m at dx = 0.01, R/d -3 % at H/d = 0.5).
  std::optional<double> flip;
  std::optional<double> sound_speed;  // [m/s] artificial sound speed Cs; default from the flow
  double courant = 0.4;  // [-] kappa in Eq. 30 (0.5 lets GIMP + FLIP surges blow up at walls)
  double cfl = 0.3;      // [-] velocity CFL: dt <= cfl dx / max|v|
  // Eq. 30's length h_s: the point spacing (the paper; default for "paper") or the cell dx
  // (the length the grid resolves; default for "apic").
  enum class StepLength { spacing, cell };
  std::optional<StepLength> step_length;
  // Eq. 30's sound speed: Cs of water at rest (the paper; default for "paper"), or the sound
  // speed of the most compressed point plus the flow speed (Monaghan 1992; default for "apic").
  enum class StepSound { rest, local };
  std::optional<StepSound> step_sound;
  // Against weakly-compressible pressure noise: grid_j takes each point's pressure from J
  // projected through the grid (default none).
  enum class Smoothing { none, grid_j };
  std::optional<Smoothing> smoothing;
  double gamma = 7;     // [-] Tait exponent (Eq. 23)
  double r_extend = 0;  // [m] extra search radius around bodies; default dx
  // projection only
  double tolerance = 1e-6;   // [-] pressure solve: max-norm residual relative to the rhs
  double volume_gain = 0.1;  // [-] share of a water cell's volume error corrected per step
  std::optional<double> projection_cfl;  // [-] dt = cfl dx / max(|v|, wave celerity); default 0.5
  double projection_flip = 0.99;         // [-] projection's FLIP fraction; 0 = APIC transfers
  SourceLoc loc;
};

struct RenderDef {
  std::optional<std::array<double, 4>> region;  // [m] x0, z0, x1, z1; default: the whole flume
  std::array<int, 2> size{1280, 720};           // [px]
  std::string field = "speed";                  // speed, pressure, vorticity, w, contact
  // the water as a sprite per point ("points") or a body with a surface ("surface");
  // "automatic": the surface once a point spacing is 4 pixels or more (render/frame.hpp)
  std::string water = "automatic";
  // a breaking{} sensor's slope: the region (its size as given) moves along x with that
  // sensor's crest, which stays 35 % of the way across it, and stays where the crest broke
  std::optional<std::string> follow;
  std::optional<std::array<double, 2>> range;  // colour range of the field, in its units
  // vertical over horizontal scale of the view [-]: 0 (the key left out) = chosen to fit the
  // region and stated on the frame, 1 = true scale, more = that factor
  double exaggeration = 0;
  SourceLoc loc;
};

// --- the scene --------------------------------------------------------------------------------

struct SceneDesc {
  std::string name;  // scene name (file stem unless the scene sets it)
  std::string file;  // path of the scene file
  std::vector<ParamDef> params;

  std::optional<FlumeDef> flume;
  std::vector<WaterDef> water;
  std::vector<PistonDef> pistons;
  std::vector<WallDef> walls;
  std::vector<SlopeDef> slopes;
  std::vector<BodyDef> bodies;
  std::vector<GaugeDef> gauges;
  std::vector<ProbeDef> probes;
  std::vector<ForceDef> forces;
  std::vector<RunupDef> runups;
  std::vector<ControlVolumeDef> control_volumes;
  std::vector<FrontDef> fronts;
  std::vector<PressureDef> pressures;
  std::vector<OvertoppingDef> overtoppings;
  std::vector<BreakingDef> breakings;
  ContactDef contact;  // scene-wide contact defaults (`contact{}`), before the paper's Table 2
  OutputDef output;
  SolverDef solver;
  RenderDef render;
  bool has_output = false, has_solver = false, has_render = false;
};

// The paper's Table 2 contact constants, used where neither the body nor the scene sets one.
struct PaperContact {
  static constexpr double sphero_radius = 2e-3;  // [m]
  static constexpr double kn = 375;              // [N/m]
  static constexpr double gn = 0.15;             // [kg/s]
  static constexpr double gt = 5e-6;             // [kg/s]
};

}  // namespace flume
