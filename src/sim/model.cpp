#include "sim/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/log.hpp"
#include "wave/solitary.hpp"

namespace flume {
namespace {

std::string bytes_text(double b) {
  const char* unit[] = {"B", "KB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (b >= 1000 && u < 5) b /= 1000, ++u;
  return significant(b, 4) + " " + unit[u];
}

// A rectangle as a counter-clockwise polygon.
std::vector<Vec2> rect(double x0, double z0, double x1, double z1) {
  return {Vec2(x0, z0), Vec2(x1, z0), Vec2(x1, z1), Vec2(x0, z1)};
}

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * std::abs(a);
}

// Contact constants: the body's own, else the scene's contact{}, else the paper's Table 2;
// per point of a slab `thickness` thick, turned into per metre of width.
couple::ContactParams resolve_contact(const ContactDef& body, const ContactDef& scene,
                                      double thickness) {
  auto pick = [](const std::optional<double>& a, const std::optional<double>& b, double paper) {
    return a ? *a : b ? *b : paper;
  };
  couple::ContactParams c;
  c.sphero_radius = pick(body.sphero_radius, scene.sphero_radius, PaperContact::sphero_radius);
  c.kn = pick(body.kn, scene.kn, PaperContact::kn) / thickness;
  c.gn = pick(body.gn, scene.gn, PaperContact::gn) / thickness;
  c.gt = pick(body.gt, scene.gt, PaperContact::gt) / thickness;
  c.guard = body.guard ? *body.guard : scene.guard ? *scene.guard : true;
  c.manning = pick(body.manning, scene.manning, 0.0);
  return c;
}

}  // namespace

int Model::body_index(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return int(i);
  return -1;
}

double available_memory_bytes() {
  // the least of: the machine's available memory, the process's address-space and data limits
  // (ulimit -v / -d, less what is mapped already) and the cgroup's memory limit (containers)
  double avail = std::numeric_limits<double>::infinity();
  {
    std::ifstream in("/proc/meminfo");
    std::string key, unit;
    double kb = 0;
    while (in >> key >> kb >> unit)
      if (key == "MemAvailable:") avail = kb * 1024.0;
  }
  double mapped = 0;  // [B] virtual size of this process now
  {
    std::ifstream in("/proc/self/statm");
    double pages = 0;
    if (in >> pages) mapped = pages * double(sysconf(_SC_PAGESIZE));
  }
  // threads to come each reserve address space (a stack and a malloc arena, ~72 MB)
  const double per_thread = 72.0 * 1024 * 1024 * std::max(1, omp_get_max_threads());
  for (int res : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit rl{};
    if (getrlimit(res, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
      avail = std::min(avail, std::max(0.0, double(rl.rlim_cur) - mapped -
                                                (res == RLIMIT_AS ? per_thread : 0.0)));
  }
  for (const char* f :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(f);
    std::string v;
    if (in >> v && v != "max") {
      const double limit = std::strtod(v.c_str(), nullptr);
      if (limit > 0 && limit < 1e18) {
        double used = 0;
        std::ifstream u(std::string(f).find("memory.max") != std::string::npos
                            ? "/sys/fs/cgroup/memory.current"
                            : "/sys/fs/cgroup/memory/memory.usage_in_bytes");
        u >> used;
        avail = std::min(avail, std::max(0.0, limit - used));
      }
    }
  }
  return avail;
}

namespace {

// What the steps of compile() hand on to later ones.
struct Extent {
  double z_top = 0;        // highest still-water surface [m]
  double area = 0;         // water area [m^2]
  double wave_height = 0;  // highest wave, placed or made by a paddle [m]
  double nodes = 0;        // grid nodes allocated [-]
};

// Points per cell and their spacing.
void compile_resolution(Model& m, const FlumeDef& fl) {
  m.dx = fl.dx;
  m.ppc = fl.ppc;
  const int per_axis = int(std::lround(std::sqrt(double(fl.ppc))));
  if (per_axis * per_axis != fl.ppc || fl.ppc < 1)
    throw InputError(fl.loc, "flume.ppc: expected a square number (1, 4, 9, 16, ...), got " +
                                 std::to_string(fl.ppc));
  m.spacing = fl.dx / per_axis;
}

// Shape, transfer, precision and contact spread of the scheme the scene chose.
void compile_scheme(Model& m, const SolverDef& sv, const ContactDef& contact) {
  const int per_axis = int(std::lround(std::sqrt(double(m.ppc))));
  using S = SolverDef;
  S::Shape shape = sv.scheme == S::Scheme::paper ? S::Shape::gimp : S::Shape::quadratic;
  S::Transfer transfer = sv.scheme == S::Scheme::paper ? S::Transfer::flip : S::Transfer::apic;
  m.projection = sv.scheme == S::Scheme::projection;
  if (sv.shape) shape = *sv.shape;
  if (sv.transfer) transfer = *sv.transfer;
  if (transfer == S::Transfer::apic && shape == S::Shape::gimp)
    throw InputError(sv.loc,
                     "solver.transfer: expected flip with shape gimp (APIC/MLS needs a B-spline "
                     "shape: quadratic or cubic), got apic");
  mpm::EngineConfig& ec = m.engine;
  ec.h = m.dx;
  ec.shape = shape == S::Shape::gimp        ? mpm::ShapeKind::gimp
             : shape == S::Shape::quadratic ? mpm::ShapeKind::quadratic
                                            : mpm::ShapeKind::cubic;
  ec.transfer = transfer == S::Transfer::flip ? mpm::TransferKind::flip : mpm::TransferKind::apic;
  // Eq. 16 is pure FLIP; flume's own FLIP runs keep a 0.1 % PIC share (scene_desc.hpp)
  ec.flip = sv.flip ? *sv.flip : sv.scheme == S::Scheme::paper ? 1.0 : 0.999;
  ec.lp_cells = 0.5 / per_axis;
  // contact forces into P2G: the paper's shape functions, or flume's surface weights
  using Spread = ContactDef::Spread;
  const Spread spread = contact.spread                  ? *contact.spread
                        : sv.scheme == S::Scheme::paper ? Spread::shape
                                                        : Spread::surface;
  m.engine.contact_spread =
      spread == Spread::shape ? mpm::ContactSpread::shape : mpm::ContactSpread::surface;
  ec.gamma = sv.gamma;
  // grid_j smoothing on request: it removes the point-scale pressure modes of still water next
  // to walls (apic: 1.1 % mean / 8.8 % worst pressure error -> 0.3 % / 3.2 % at dx = 0.02), but
  // under a strong impact a point's own compression no longer resists it (a dam break at the
  // default sound speed collapsed a point), so it is not the default
  ec.smooth_j = sv.smoothing && *sv.smoothing == S::Smoothing::grid_j;
  m.precision_f32 = sv.precision == S::Precision::f32;
  {
    const char* sh = shape == S::Shape::gimp        ? "gimp"
                     : shape == S::Shape::quadratic ? "quadratic"
                                                    : "cubic";
    const char* tr = transfer == S::Transfer::flip ? "flip" : "apic";
    m.scheme_name = std::string(sv.scheme == S::Scheme::paper ? "paper" : "apic") + " (" + sh +
                    " + " + tr + ", " + (m.precision_f32 ? "f32" : "f64") + ")";
    if (m.projection)
      m.scheme_name =
          std::string("projection (MAC + apic, ") + (m.precision_f32 ? "f32" : "f64") + ")";
  }
}

// Density and viscosity (one of each), still level, initial waves, extent of the water.
void compile_water(Model& m, const SceneDesc& desc, Extent& e) {
  const FlumeDef& fl = *desc.flume;
  m.rho0 = desc.water.front().density;
  m.viscosity = desc.water.front().viscosity;
  for (const WaterDef& w : desc.water) {
    if (w.density != m.rho0)
      throw InputError(w.loc, "water.density: expected the same density in every water{} (" +
                                  significant(m.rho0, 4) + "), got " + significant(w.density, 4));
    if (w.viscosity != m.viscosity)
      throw InputError(w.loc, "water.viscosity: expected the same viscosity in every water{} (" +
                                  significant(m.viscosity, 4) + "), got " +
                                  significant(w.viscosity, 4));
    switch (w.kind) {
      case WaterDef::Kind::depth:
        e.z_top = std::max(e.z_top, w.depth);
        e.area += w.depth * fl.length;
        m.still_level = w.depth;
        m.has_still_level = true;
        if (w.wave) {
          Model::InitialWave iw;
          iw.water = std::size_t(&w - desc.water.data());
          iw.crest = w.crest;
          try {
            if (w.wave->theory == SolitaryDef::Theory::exact)
              iw.exact =
                  std::make_shared<const wave::ExactSolitaryWave>(w.wave->height, w.wave->depth);
            else
              iw.third.emplace(w.wave->height, w.wave->depth);
          } catch (const InputError& e) {
            throw InputError(w.wave->loc, std::string("water.wave: ") + e.what());
          }
          m.initial_waves.push_back(std::move(iw));
          e.wave_height = std::max(e.wave_height, w.wave->height);
        }
        break;
      case WaterDef::Kind::box:
        e.z_top = std::max(e.z_top, w.box[3]);
        e.area += std::max(0.0, std::min(w.box[2], fl.length) - std::max(w.box[0], 0.0)) *
                  std::max(0.0, std::min(w.box[3], fl.height) - std::max(w.box[1], 0.0));
        break;
      case WaterDef::Kind::polygon:
        for (const Vec2& p : w.polygon) e.z_top = std::max(e.z_top, p.y());
        e.area += polygon_area(w.polygon);
        break;
    }
  }
  m.engine.rho0 = m.rho0;
  m.water_top = e.z_top;
  m.viscous = m.viscosity > 0;
  m.engine.viscosity = m.viscosity;
}

// Pistons: kinematic plates driven along their wave's trajectory (src/wave/piston.hpp).
void compile_pistons(Model& m, const SceneDesc& desc, Extent& e) {
  const FlumeDef& fl = *desc.flume;
  for (const PistonDef& p : desc.pistons) {
    BodyModel b;
    b.name = p.name;
    b.kind = BodyKind::piston;
    b.motion = Motion::kinematic;
    b.contact = resolve_contact(p.contact, desc.contact, m.thickness);
    const double r = b.contact.sphero_radius;
    const double top = p.top ? *p.top : fl.height;
    // the face (dilated surface) rests at x; the plate reaches below the bed so no gap opens
    b.polygon = rect(p.x - p.thickness, -p.thickness, p.x - r, top);
    try {
      const wave::SolitaryWave sw(p.wave.height, p.wave.depth);
      using Th = SolitaryDef::Theory;
      b.trajectory.emplace(p.wave.theory == Th::goring  ? wave::PistonTheory::goring
                           : p.wave.theory == Th::kdv   ? wave::PistonTheory::kdv
                           : p.wave.theory == Th::third ? wave::PistonTheory::third
                                                        : wave::PistonTheory::exact,
                           sw);
    } catch (const InputError& e) {
      throw InputError(p.wave.loc.empty() ? p.loc : p.wave.loc,
                       std::string("piston.wave: ") + e.what());
    }
    b.start = p.start;
    b.loc = p.loc;
    e.wave_height = std::max(e.wave_height, p.wave.height);
    m.bodies.push_back(std::move(b));
  }
}

// Walls, slopes and free or fixed bodies after the pistons; the bodies that sensors read.
void compile_bodies(Model& m, const SceneDesc& desc, Extent& e) {
  const FlumeDef& fl = *desc.flume;
  m.thickness = desc.contact.thickness ? *desc.contact.thickness : fl.dx;
  compile_pistons(m, desc, e);
  for (const WallDef& w : desc.walls) {
    BodyModel b;
    b.name = w.name;
    b.kind = BodyKind::wall;
    b.motion = Motion::fixed;
    b.contact = resolve_contact(w.contact, desc.contact, m.thickness);
    const double r = b.contact.sphero_radius;
    const double top = w.top ? *w.top : fl.height;
    const double bottom = w.bottom > 0 ? w.bottom : -w.thickness;
    b.polygon = rect(w.x + r, bottom, w.x + w.thickness, top);
    b.loc = w.loc;
    m.bodies.push_back(std::move(b));
  }
  for (const SlopeDef& s : desc.slopes) {
    BodyModel b;
    b.name = s.name;
    b.kind = BodyKind::slope;
    b.motion = Motion::fixed;
    b.contact = resolve_contact(s.contact, desc.contact, m.thickness);
    const double r = b.contact.sphero_radius;
    const double x_end = fl.length + 4 * fl.dx;
    const double x1 = std::min(s.x1 ? *s.x1 : x_end, x_end);
    // the dilated surface is the bathymetry line z = gradient (x - x0): the core line sits r
    // below it along the normal, i.e. r sqrt(1 + gradient^2) lower
    const double drop = r * std::sqrt(1 + s.gradient * s.gradient);
    const double z1 = s.gradient * (x1 - s.x0) - drop;
    const double toe =
        s.x0 - (s.thickness - drop) / s.gradient;  // where the core meets z = -thickness
    b.polygon = {Vec2(toe, -s.thickness), Vec2(x_end, -s.thickness), Vec2(x_end, z1), Vec2(x1, z1)};
    if (x1 >= x_end)
      b.polygon = {Vec2(toe, -s.thickness), Vec2(x_end, -s.thickness), Vec2(x_end, z1)};
    b.loc = s.loc;
    m.bodies.push_back(std::move(b));
  }
  for (const BodyDef& d : desc.bodies) {
    BodyModel b;
    b.name = d.name;
    b.kind = BodyKind::body;
    b.motion = d.fixed ? Motion::fixed : Motion::free;
    b.polygon = d.polygon;
    b.density = d.density;
    b.velocity = d.velocity;
    b.omega = d.omega;
    b.contact = resolve_contact(d.contact, desc.contact, m.thickness);
    if (!d.fixed) {
      if (d.contact.manning && *d.contact.manning > 0)
        throw InputError(d.contact.loc, "body.manning: bed friction acts on fixed bodies only; \"" +
                                            d.name + "\" is free (fixed = false)");
      b.contact.manning = 0;  // a scene-wide contact{ manning } is the beds'
    }
    b.loc = d.loc;
    m.free_bodies = m.free_bodies || !d.fixed;
    m.bodies.push_back(std::move(b));
  }
  // the bodies force{} and runup{} read
  auto sense = [&](const char* key, const std::string& body, const SourceLoc& loc) {
    const int i = m.body_index(body);
    if (i < 0) throw InputError(loc, std::string(key) + ": no body named \"" + body + "\"");
    m.bodies[std::size_t(i)].sensed = true;
  };
  for (const ForceDef& f : desc.forces) sense("force.body", f.body, f.loc);
  for (const RunupDef& r : desc.runups) sense("runup.body", r.body, r.loc);
  m.contact = !m.bodies.empty();
}

// The grid: hard walls at the flume's ends (stepped back behind bodies there) and its blocks.
// The highest z of a polygon's area between x = xa and x = xb [m] (its vertices there and its
// edges' crossings of the two lines); lowest() if it has none there.
double polygon_top_over(const std::vector<Vec2>& poly, double xa, double xb) {
  double top = std::numeric_limits<double>::lowest();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    if (a.x() >= xa && a.x() <= xb) top = std::max(top, a.y());
    for (const double x : {xa, xb})
      if ((a.x() - x) * (b.x() - x) < 0)
        top = std::max(top, a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
  }
  return top;
}

void compile_grid(Model& m, const FlumeDef& fl, Extent& e) {
  mpm::EngineConfig& ec = m.engine;
  // The flume box is the grid's hard boundary. Where a body stands at an end (a seawall at
  // x = length, the paddle at x = 0) the hard boundary steps back 3 cells behind it, so the
  // water rests on the body alone and the body's sensor sees the whole load.
  // A body that reaches an end only under the bed (a gentle slope's core, drawn down to its
  // thickness below the bed) holds no water there: the flume's wall does.
  const double h = fl.dx;
  double x0 = 0, x1 = fl.length;
  for (const BodyModel& b : m.bodies) {
    const double r = b.contact.sphero_radius;
    if (polygon_top_over(b.polygon, -1e9, 3 * h + r) + r > 0) x0 = std::min(x0, -3 * h);
    if (polygon_top_over(b.polygon, fl.length - 3 * h - r, 1e9) + r > 0)
      x1 = std::max(x1, fl.length + 3 * h);
  }
  ec.walls = {x0, x1, 0.0, fl.height, fl.boundary == FlumeDef::Boundary::no_slip};
  constexpr int pad = 4;  // nodes outside the walls for the stencils of points at a wall
  ec.origin = Vec2(x0 - pad * h, -pad * h);
  const int nx = int(std::ceil((x1 - x0) / h - 1e-9)) + 2 * pad + 1;
  const int nz = int(std::ceil(fl.height / h - 1e-9)) + 2 * pad + 1;
  const int B = mpm::Engine<double>::B;
  ec.blocks = {(nx + B - 1) / B + 1, (nz + B - 1) / B + 1};
  const double nodes = double(ec.blocks[0]) * ec.blocks[1] * B * B;
  e.nodes = nodes;
  if (nodes > 2e9)
    throw InputError(fl.loc,
                     "flume.dx: expected a cell size that keeps the grid under 2e9 nodes, got " +
                         significant(h, 4) + " m (" + significant(nodes, 4) + " nodes)");
}

// Sound speed and the time step (Eq. 30), or the projection's flow-following step.
void compile_time_step(Model& m, const SolverDef& sv, const Extent& e) {
  mpm::EngineConfig& ec = m.engine;
  const double h = m.dx;
  // Gravity flows started from rest move no faster than the dam-break front 2 sqrt(g h)
  // (Ritter 1892), h the highest water surface (a wave's crest included). Cs = 10x that keeps
  // density variations near 1 % (Mach 0.1).
  const double z_flow = e.z_top + e.wave_height;
  m.expected_speed = 2 * std::sqrt(kGravity * std::max(z_flow, h));
  m.sound_speed_auto = 10 * m.expected_speed;
  m.sound_speed = sv.sound_speed ? *sv.sound_speed : m.sound_speed_auto;
  ec.sound_speed = m.sound_speed;
  m.courant = sv.courant;
  m.cfl = sv.cfl;
  // Eq. (30): dt = kappa min(h_s / Cs, sqrt(m / k_n)), h_s the point spacing as the paper has
  // it, or the cell; Cs at rest, or (Solver::control_dt) on the most compressed point plus |v|
  using S = SolverDef;
  const bool paper = sv.scheme == S::Scheme::paper;
  const S::StepLength length = sv.step_length ? *sv.step_length
                               : paper        ? S::StepLength::spacing
                                              : S::StepLength::cell;
  m.step_on_cell = length == S::StepLength::cell;
  m.step_sound_local = sv.step_sound ? *sv.step_sound == S::StepSound::local : !paper;
  m.dt_acoustic = m.courant * m.step_length() / m.sound_speed;
  m.dt_contact = std::numeric_limits<double>::infinity();
  const double point_mass = m.rho0 * m.spacing * m.spacing;  // [kg/m]
  for (const BodyModel& b : m.bodies)
    if (b.contact.kn > 0)
      m.dt_contact = std::min(m.dt_contact, m.courant * std::sqrt(point_mass / b.contact.kn));
  m.dt_initial = std::min(m.dt_acoustic, m.dt_contact);
  if (m.projection) {
    // no sound: the step follows the flow and the bodies (Solver::control_dt_projection), at
    // most cfl sqrt(dx / g), the period scale of the shortest surface wave the grid holds
    m.sound_speed = 0;
    m.dt_acoustic = m.dt_contact = std::numeric_limits<double>::infinity();
    m.projection_cfl = sv.projection_cfl ? *sv.projection_cfl : 0.5;
    m.tolerance = sv.tolerance;
    m.volume_gain = sv.volume_gain;
    m.projection_flip = sv.projection_flip;
    if (m.projection_flip > 0)
      m.scheme_name = std::string("projection (MAC + flip ") + significant(m.projection_flip, 4) +
                      ", " + (m.precision_f32 ? "f32" : "f64") + ")";
    m.wave_celerity = std::sqrt(kGravity * std::max(z_flow, h));
    // the first step, before any flow: the initial waves' crest particle speed bounds it
    m.dt_initial = m.projection_cfl * std::min(h / m.wave_celerity, std::sqrt(h / kGravity));
  }
  m.r_extend = sv.r_extend > 0 ? sv.r_extend : h;
}

// End time, output interval and the number of steps to expect.
void compile_run(Model& m, const SceneDesc& desc) {
  const SourceLoc file_loc{desc.file, 0};
  const double h = m.dx;
  m.t_end = desc.output.until_t;
  m.output_every = desc.output.every;
  if (!(m.t_end > 0))
    throw InputError(
        desc.output.loc.empty() ? file_loc : desc.output.loc,
        "output.until_t: expected a positive end time, got " + significant(m.t_end, 4));
  m.steps_estimate = (long long)std::ceil(m.t_end / m.dt_initial);
  if (m.projection) {
    // steps on the flow speed: a solitary wave's crest particles move at about half the
    // long-wave celerity; output times cap the step too
    const double dt = std::min({m.output_every, m.projection_cfl * std::sqrt(h / kGravity),
                                m.projection_cfl * h / (0.5 * m.wave_celerity)});
    m.steps_estimate = (long long)std::ceil(m.t_end / dt);
  }
}

// Points and memory to expect, against what this machine has.
void compile_memory(Model& m, const FlumeDef& fl, const Extent& e) {
  const mpm::EngineConfig& ec = m.engine;
  const double h = m.dx;
  const int B = mpm::Engine<double>::B;
  const double T = m.precision_f32 ? 4 : 8;
  double scalars = 2 * 2 + 5;  // x, v, mass, vol0, J, pressure, vorticity
  if (ec.transfer == mpm::TransferKind::apic) scalars += 4;
  if (m.viscous) scalars += 3;
  const double grid_fields =
      (ec.transfer == mpm::TransferKind::flip ? 5 : 3) + (ec.smooth_j ? 1 : 0);
  // per point: its fields, keys/order/sort scratch, and its share of the active grid (blocks
  // around the water hold about 2 nodes per cell of water)
  // (+ 56 for the lattice positions, areas, waves and flows held while the points are made)
  m.bytes_per_point = scalars * T + 4 + 4 + T + 4 + 2.0 / fl.ppc * grid_fields * T + 56;
  m.points_estimate = (long long)std::llround(e.area / (m.spacing * m.spacing));
  m.bytes_estimate = double(m.points_estimate) * m.bytes_per_point + e.nodes / (B * B) * 4.0;
  if (double(m.points_estimate) > 4.0e9)
    throw InputError(fl.loc, "flume.dx: " + significant(h, 4) + " m needs about " +
                                 significant(double(m.points_estimate), 4) +
                                 " points, more than flume can index (4e9): use a coarser dx");
  const double avail = available_memory_bytes();
  if (m.bytes_estimate > 0.85 * avail)
    throw InputError(fl.loc, "flume.dx: " + significant(h, 4) + " m needs about " +
                                 significant(double(m.points_estimate), 4) + " points and " +
                                 bytes_text(m.bytes_estimate) +
                                 " of memory, but this machine has " + bytes_text(avail) +
                                 " available: use a coarser dx or fewer points per cell");
}

}  // namespace

Model compile(const SceneDesc& desc) {
  Model m;
  m.desc = desc;
  const SourceLoc file_loc{desc.file, 0};
  if (!desc.flume) throw InputError(file_loc, "flume: the scene has no flume{} call");
  if (desc.water.empty()) throw InputError(file_loc, "water: the scene has no water{} call");
  Extent e;
  compile_resolution(m, *desc.flume);
  compile_scheme(m, desc.solver, desc.contact);
  compile_water(m, desc, e);
  compile_bodies(m, desc, e);
  compile_grid(m, *desc.flume, e);
  compile_time_step(m, desc.solver, e);
  compile_run(m, desc);
  compile_memory(m, *desc.flume, e);
  return m;
}

double Model::InitialWave::celerity() const {
  return exact ? exact->celerity() : third->celerity(wave::Order::third);
}

double Model::InitialWave::eta(double xi) const {
  return exact ? exact->eta(xi) : third->eta(xi, wave::Order::third);
}

wave::ExactSolitaryWave::Flow Model::InitialWave::flow(double xi, double z) const {
  if (exact) return exact->flow(xi, z);
  // third order: the series' velocity, and the pressure from Bernoulli's equation in the frame
  // moving with the wave, where the flow is steady: p/rho = g (d - z) + c^2/2 - |u - c, w|^2/2
  const Vec2 v = third->velocity(xi, z, wave::Order::third);
  const double c = celerity();
  const double q2 = (v.x() - c) * (v.x() - c) + v.y() * v.y();
  return {v, kGravity * (third->depth() - z) + 0.5 * (c * c - q2)};
}

}  // namespace flume
