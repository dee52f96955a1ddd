// compile(): SceneDesc -> Model, the run's constant description.
//
// The Model holds everything the step needs that never changes during a run: the grid and its
// walls, the water's constitutive constants, the time-step limits, each body's shape, motion and
// contact constants, the probes, and what physics the scene actually needs (a scene without
// bodies runs no contact code, one without viscosity no viscous stress). compile() does no large
// allocation: `flume info` uses it to report the resolved scene, its cost and its memory before
// anything is built, and a scene too big for the machine is refused here.
// The mutable side (points, bodies' state, time) is State<T> (sim/state.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "couple/coupling.hpp"
#include "mpm/engine.hpp"
#include "sim/scene_desc.hpp"
#include "wave/piston.hpp"

namespace flume {

enum class BodyKind { piston, wall, slope, body };
enum class Motion { fixed, kinematic, free };

struct BodyModel {
  std::string name;
  BodyKind kind = BodyKind::body;
  Motion motion = Motion::fixed;
  std::vector<Vec2> polygon;      // [m] core polygon, world coordinates at rest (t = 0)
  double density = 2000;          // [kg/m^3]
  Vec2 velocity{0, 0};            // [m/s] initial (free bodies)
  double omega = 0;               // [rad/s] initial (free bodies)
  couple::ContactParams contact;  // with the water
  // kinematic drivers: a piston's face moves +x by trajectory(t - start)
  std::optional<wave::PistonTrajectory> trajectory;
  double start = 0;     // [s]
  bool sensed = false;  // a force sensor or run-up probe sits on it
  SourceLoc loc;
};

struct Model {
  SceneDesc desc;  // the scene as given (for summary.json and `flume info`)

  // resolution and grid
  double dx = 0.01;        // [m] cell size
  int ppc = 4;             // points per cell
  double spacing = 0.005;  // [m] point spacing dx / sqrt(ppc)
  mpm::EngineConfig engine;

  // water
  double rho0 = 1000;           // [kg/m^3]
  double viscosity = 1e-3;      // [Pa s]
  double sound_speed = 0;       // [m/s] Cs
  double sound_speed_auto = 0;  // [m/s] what the flow suggests (10x the expected speed)
  double expected_speed = 0;    // [m/s] the flow speed the default Cs was sized for
  double still_level = 0;       // [m] still-water level (water{depth}), 0 if none
  double water_top = 0;         // [m] highest water surface at the start
  bool has_still_level = false;
  // solitary waves in the water at t = 0 (water{ wave }), with the water{} each belongs to
  struct InitialWave {
    std::size_t water = 0;                                 // index into desc.water
    double crest = 0;                                      // [m] crest position at t = 0
    std::shared_ptr<const wave::ExactSolitaryWave> exact;  // theory exact
    std::optional<wave::SolitaryWave> third;               // theory third
    double celerity() const;                               // [m/s]
    double eta(double xi) const;                           // [m] at xi from the crest
    // velocity [m/s] and pressure over density [m^2/s^2] at xi from the crest, z above the bed
    wave::ExactSolitaryWave::Flow flow(double xi, double z) const;
  };
  std::vector<InitialWave> initial_waves;

  // time
  double t_end = 0;               // [s]
  double output_every = 0.02;     // [s]
  double courant = 0.4;           // kappa of Eq. 30
  double cfl = 0.3;               // velocity CFL
  double dt_acoustic = 0;         // [s] kappa h_s / Cs
  bool step_on_cell = false;      // Eq. 30's h_s is the cell dx, else the point spacing
  bool step_sound_local = false;  // Eq. 30's Cs taken on the most compressed point plus |v|
  double dt_contact = 0;          // [s] kappa sqrt(m / k_n) over the bodies (inf if none)
  double dt_initial = 0;          // [s]

  std::vector<BodyModel> bodies;
  double r_extend = 0;   // [m] extra search radius for contact detection
  double thickness = 0;  // [m] slab thickness the contact constants refer to

  // estimates (before allocation)
  long long points_estimate = 0;
  double bytes_estimate = 0;   // [B]
  double bytes_per_point = 0;  // [B]
  long long steps_estimate = 0;

  // physics in use
  bool precision_f32 = false;
  bool viscous = false;
  bool contact = false;  // any body near water
  bool free_bodies = false;
  std::string scheme_name;  // "paper (gimp + flip)" ...

  // the projection scheme (incompressible water, src/flow); the fields above that belong to the
  // weakly compressible schemes (sound speed, Eq. 30's courant) are unused then
  bool projection = false;
  double projection_cfl = 0.5;  // [-] dt = cfl dx / max(|v|, |v_body|, wave celerity)
  double wave_celerity = 0;     // [m/s] sqrt(g (still level + wave height)), the surface signal
  double tolerance = 1e-6;      // [-] pressure solve
  double volume_gain = 0.1;     // [-]
  double projection_flip = 0;   // [-] 0 = APIC, else the FLIP fraction

  int body_index(const std::string& name) const;
  double step_length() const { return step_on_cell ? dx : spacing; }  // [m] Eq. 30's h_s
};

// Validates the scene as a whole and resolves every default. Throws InputError (with the file
// and line of the offending call) for scenes that cannot run, including one whose memory estimate
// exceeds what the machine has available.
Model compile(const SceneDesc& desc);

// Bytes of memory available to this process now (MemAvailable), for the memory refusal.
double available_memory_bytes();

}  // namespace flume
