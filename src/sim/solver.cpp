#include "sim/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/log.hpp"

namespace flume {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::sort:
      return "sort";
    case Phase::drivers:
      return "drivers";
    case Phase::contacts:
      return "contacts";
    case Phase::p2g:
      return "p2g";
    case Phase::grid:
      return "grid";
    case Phase::solve:
      return "solve";
    case Phase::g2p:
      return "g2p";
    case Phase::bodies:
      return "bodies";
    case Phase::dt:
      return "dt";
    case Phase::count:
      break;
  }
  return "?";
}

double Profile::total() const {
  double t = 0;
  for (double s : seconds) t += s;
  return t;
}

std::string Profile::table() const {
  std::string out = "phase        seconds   share   us/step\n";
  const double tot = total();
  char buf[128];
  for (int p = 0; p < int(Phase::count); ++p) {
    const double s = seconds[std::size_t(p)];
    std::snprintf(buf, sizeof buf, "%-10s %9.3f  %5.1f %%  %8.1f\n", phase_name(Phase(p)), s,
                  tot > 0 ? 100 * s / tot : 0.0, steps > 0 ? 1e6 * s / double(steps) : 0.0);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "%-10s %9.3f  100.0 %%  %8.1f\n", "total", tot,
                steps > 0 ? 1e6 * tot / double(steps) : 0.0);
  out += buf;
  if (solves > 0) {
    std::snprintf(buf, sizeof buf,
                  "pressure solve: %.1f PCG iterations per step (pressure + volume correction), "
                  "at most %d, over %.0f water cells on average\n",
                  double(solve_iterations) / double(solves), solve_iterations_max,
                  water_cells / double(solves));
    out += buf;
  }
  return out;
}

template <class T>
Solver<T>::Solver(const Model& model, State<T>& state)
    : model_(model),
      s_(state),
      coupler_(model.spacing / std::sqrt(kPi), model.r_extend, 0.5 * model.spacing, model.spacing) {
  dt_floor_ = 1e-3 * model.dt_initial;
  friction_.configure(model.engine.walls.x0, model.engine.walls.x1, model.dx, model.spacing,
                      state.world.bodies(), state.contact);
}

// The beds' friction on the points' velocities after G2P (couple/friction.hpp).
template <class T>
void Solver<T>::apply_bed_friction(double dt) {
  if (friction_.any()) friction_.apply(s_.mpm.points(), dt);
}

template <class T>
void Solver<T>::set_stop(double t_stop) {
  stop_ = t_stop;
  fit_dt_to_stop();
}

namespace {

// Times the phases of a step into the profile: lap(p) books the time since the last lap to p.
struct PhaseClock {
  using clock = std::chrono::steady_clock;
  explicit PhaseClock(Profile& p) : profile(p), t0(clock::now()) {}
  void operator()(Phase p) {
    const auto t1 = clock::now();
    profile.seconds[std::size_t(p)] += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  }
  Profile& profile;
  clock::time_point t0;
};

}  // namespace

// One time step (DESIGN "The time step"); every phase is timed into the profile.
template <class T>
void Solver<T>::step() {
  const double dt = s_.dt;
  if (model_.projection) return step_projection();
  PhaseClock lap(profile_);
  mpm::Engine<T>& mpm = s_.mpm;

  // 0. sort the points into grid blocks and activate the blocks their stencils reach
  mpm.bin();
  lap(Phase::sort);
  // 1. kinematic drivers: the paddle's pose and velocity at t (Goring trajectory)
  drive_bodies();
  lap(Phase::drivers);
  // 2-3. contact detection and spring-dashpot forces between water points and bodies
  contacts();
  s_.leaks_step = 0;
  for (const couple::BodyContact& c : s_.loads) s_.leaks_step += c.leaks;
  s_.leaks += s_.leaks_step;
  // the loads (forces, run-up, contacts) at t stay in the state for the probes after the step
  lap(Phase::contacts);
  // 4. P2G: mass, momentum, internal force; the contact forces as external point forces
  mpm.p2g(dt);
  mpm.add_point_forces(s_.point_forces, dt);
  lap(Phase::p2g);
  // 5. grid update: nodal velocities, gravity, the flume's walls
  mpm.grid_update(dt);
  lap(Phase::grid);
  // 6-7. G2P and the point update (strain rate, density, pressure, viscous stress)
  mpm.g2p(dt);
  // the contact's guard: no point left inside a body (couple/coupling.hpp); it re-keys the
  // points it moves for the next step's sort and gives the bodies the reaction
  if (s_.world.size() > 0) {
    // where each point was put back only matters to the pressure sensors
    const bool hits = !model_.desc.pressures.empty();
    coupler_.guard(mpm, s_.world.bodies(), s_.contact, dt, s_.guard_loads,
                   hits ? &s_.guard_hits : nullptr);
    s_.guard_impulse.resize(s_.guard_loads.size());
    for (std::size_t b = 0; b < s_.guard_loads.size(); ++b) {
      const couple::BodyContact& g = s_.guard_loads[b];
      if (g.guarded == 0) continue;
      GuardImpulse& sum = s_.guard_impulse[b];
      sum.impulse += dt * g.force, sum.angular += dt * g.torque, sum.points += g.guarded;
    }
  }
  apply_bed_friction(dt);
  lap(Phase::g2p);
  // 8. SDEM: body contacts and integration of the free bodies
  integrate_bodies();
  lap(Phase::bodies);
  s_.t += dt;
  ++s_.step;
  ++profile_.steps;
  // 9. health checks and the next time step
  check_health();
  control_dt();
  lap(Phase::dt);
}

// One step of the incompressible scheme (DESIGN "The next layer"; flow/projection.hpp): the same
// table of contents, with the pressure solve in place of the equation of state.
template <class T>
void Solver<T>::step_projection() {
  const double dt = s_.dt;
  PhaseClock lap(profile_);
  flow::Projection<T>& flow = s_.flow;
  // 0. (the points are sorted at the end of each step, for its contacts, and in prime())
  // 1. kinematic drivers, free bodies at their velocity without the water, then the bodies as
  // solid faces at their pose and that velocity
  drive_bodies();
  if (model_.free_bodies) predict_free_bodies(dt);
  flow.solids(s_.world.bodies());
  flow.couple(s_.world.bodies());
  lap(Phase::drivers);
  // 2. P2G: APIC momentum onto the staggered faces, the points' volume onto the cells
  flow.transfer_to_grid(s_.mpm.points());
  lap(Phase::p2g);
  // 3. grid forces: gravity and viscosity
  flow.add_forces(dt);
  lap(Phase::grid);
  // 4. pressure solve and projection; the bodies' pressure loads
  project(dt);
  lap(Phase::solve);
  // 5. the free bodies moved with their velocity at t + dt; G2P: velocities back to the points,
  // points moved and kept out of the solids at their new poses
  if (model_.free_bodies) move_free_bodies(dt);
  flow.transfer_to_points(s_.mpm.points(), dt, s_.world.bodies());
  apply_bed_friction(dt);
  s_.mpm.moved();
  lap(Phase::g2p);
  s_.t += dt;
  ++s_.step;
  ++profile_.steps;
  // 6. the contacts at the new positions (the bodies' poses at t + dt), sorted; the probes read
  // the run-up and forces from these loads after the step
  s_.mpm.bin();
  lap(Phase::sort);
  drive_bodies();
  contacts();
  s_.leaks_step = 0;
  for (const couple::BodyContact& c : s_.loads) s_.leaks_step += c.leaks;
  s_.leaks += s_.leaks_step;
  lap(Phase::contacts);
  // 7. health checks and the next time step
  check_health();
  control_dt();
  lap(Phase::dt);
}

template <class T>
void Solver<T>::project(double dt) {
  flow::Projection<T>& flow = s_.flow;
  flow.project(dt);
  const flow::FlowStats& st = flow.stats();
  profile_.solves += 1;
  profile_.solve_iterations += st.solve.iterations + st.volume_solve.iterations;
  profile_.solve_iterations_max =
      std::max(profile_.solve_iterations_max, st.solve.iterations + st.volume_solve.iterations);
  profile_.water_cells += st.water_cells;
  flow.extrapolate();
  if (!flow.stats().solve.converged && !s_.warned_solve) {
    s_.warned_solve = true;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "step %lld, t = %.6f s: the pressure solve stopped at %d iterations with "
                  "residual %.2g (solver.tolerance %.2g)",
                  s_.step, s_.t, flow.stats().solve.iterations, flow.stats().solve.residual,
                  model_.tolerance);
    log_warn(buf);
  }
  flow.loads(s_.world.bodies(), flow_loads_);
}

template <class T>
void Solver<T>::prime() {
  s_.guard_loads.clear();  // no step has been taken from here
  s_.guard_impulse.clear();
  s_.guard_hits.clear();
  s_.guard_hits_reported.clear();
  s_.guard_interval = 0;
  s_.guard_since = s_.t;
  if (model_.projection) {
    s_.mpm.bin();
    drive_bodies();
    s_.flow.solids(s_.world.bodies());
    s_.flow.couple(s_.world.bodies());
    s_.flow.transfer_to_grid(s_.mpm.points());
    // the pressure at t = 0: the projection of the first step (the points are not moved), after
    // a projection of the transferred velocity alone, so that the initial field's own discrete
    // divergence (a placed wave's) does not show as a pressure impulse on the bodies
    const double dt = s_.dt;
    s_.flow.project(dt);
    s_.flow.extrapolate();
    // the free bodies enter the second as in a step, at their velocity without the water (their
    // support at t = 0 is part of the pressure), but keep their own velocity: this takes no step
    const std::vector<FreeStart> start =
        model_.free_bodies ? predict_free_bodies(dt) : std::vector<FreeStart>{};
    if (model_.free_bodies) {
      s_.flow.solids(s_.world.bodies());
      s_.flow.couple(s_.world.bodies());
    }
    s_.flow.add_forces(dt);
    project(dt);
    for (std::size_t b = 0; b < start.size(); ++b) {
      dem::RigidBody& body = s_.world.body(int(b));
      if (body.is_free()) body.set_velocity(start[b].v, start[b].omega);
    }
    contacts();
    return;
  }
  s_.mpm.bin();
  drive_bodies();
  contacts();
  s_.mpm.p2g(0.0);
  s_.mpm.add_point_forces(s_.point_forces, 0.0);
  s_.mpm.grid_update(0.0);
}

template <class T>
void Solver<T>::sense() {
  drive_bodies();
  contacts();
  // the water's load at t: the contact at t, and the guard's impulses since the last report as
  // their mean force over that interval (State::guard_impulse)
  const double interval = s_.t - s_.guard_since;
  if (interval > 0 && s_.guard_impulse.size() == s_.loads.size())
    for (std::size_t b = 0; b < s_.loads.size(); ++b) {
      const GuardImpulse& g = s_.guard_impulse[b];
      if (g.points == 0) continue;
      const Vec2 f = g.impulse / interval;
      s_.loads[b].force += f;
      s_.loads[b].torque += g.angular / interval;
      s_.loads[b].guarded = g.points;
      dem::RigidBody& body = s_.world.body(int(b));
      body.add_force(f);
      body.add_torque(g.angular / interval);
    }
  s_.guard_impulse.assign(s_.guard_impulse.size(), {});
  s_.guard_hits_reported.swap(s_.guard_hits);
  s_.guard_hits.assign(s_.guard_hits_reported.size(), {});
  s_.guard_interval = interval;
  s_.guard_since = s_.t;
  // the body-body contacts too, so a free body's forces at t are complete (its velocity at the
  // time level, RigidBody::synced_velocity, for bodies.csv); the next step recomputes them all
  if (model_.free_bodies) s_.world.collide();
}

template <class T>
void Solver<T>::drive_bodies() {
  for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
    const BodyModel& bm = model_.bodies[i];
    if (!bm.trajectory) continue;
    dem::RigidBody& b = s_.world.body(int(i));
    // a piston translates along +x by its trajectory from its rest pose
    const double tau = s_.t - bm.start;
    const Vec2 rest = b.shape().centroid();
    b.set_pose(rest + Vec2(bm.trajectory->position(tau), 0), 0);
    b.set_velocity(Vec2(bm.trajectory->velocity(tau), 0), 0);
  }
}

template <class T>
void Solver<T>::contacts() {
  if (s_.world.size() == 0) return;
  s_.world.clear_forces();
  coupler_.compute(s_.mpm, s_.world.bodies(), s_.contact, s_.point_forces, s_.loads,
                   track_contacts_ ? &s_.in_contact : nullptr);
  s_.loads_t = s_.t;
  if (model_.projection) {
    // incompressible water loads the bodies through its pressure, not through contact springs;
    // the contact search still gives the run-up, the wet points and the leak count
    s_.point_forces.clear();
    for (std::size_t b = 0; b < s_.loads.size() && b < flow_loads_.size(); ++b) {
      s_.loads[b].force = flow_loads_[b].force;
      s_.loads[b].torque = flow_loads_[b].torque;
    }
  }
}

// Whether a free body's dilated surface comes within `margin` [m] of another body's: a vertex of
// either within margin of the other's dilated surface (the contact test of dem::World).
template <class T>
bool Solver<T>::free_body_near(double margin) const {
  const int n = s_.world.size();
  auto close = [&](const dem::PosedShape& a, const dem::PosedShape& b) {
    const double reach = a.sphero_radius() + b.sphero_radius() + margin;
    for (const Vec2& q : a.vertices()) {
      dem::PointQuery near;
      if (b.query(q, reach, near) && near.distance < reach) return true;
    }
    return false;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const dem::RigidBody &a = s_.world.body(i), &b = s_.world.body(j);
      if (!a.is_free() && !b.is_free()) continue;  // the pairs dem::World::collide() tests
      if (close(a.posed(), b.posed()) || close(b.posed(), a.posed())) return true;
    }
  return false;
}

// v* = v + dt (g + F/m), omega* = omega + dt M/I with F, M the body-body contacts at t
// (symplectic Euler; the water's pressure impulse is added by the coupled projection). Returns
// every body's velocity before the prediction.
template <class T>
std::vector<typename Solver<T>::FreeStart> Solver<T>::predict_free_bodies(double dt) {
  std::vector<FreeStart> before(std::size_t(s_.world.size()));
  s_.world.clear_forces();
  s_.world.collide();
  const Vec2 g = s_.world.gravity();
  for (int b = 0; b < s_.world.size(); ++b) {
    dem::RigidBody& body = s_.world.body(b);
    before[std::size_t(b)] = {body.velocity(), body.omega()};
    if (!body.is_free()) continue;
    body.set_velocity(body.velocity() + dt * (g + body.force() * body.inv_mass()),
                      body.omega() + dt * body.torque() * body.inv_inertia());
  }
  return before;
}

// v_{n+1} = v* + dt F_water / m (the projection's kick), x_{n+1} = x_n + dt v_{n+1}.
template <class T>
void Solver<T>::move_free_bodies(double dt) {
  const std::vector<flow::BodyKick>& kicks = s_.flow.kicks();
  for (int b = 0; b < s_.world.size(); ++b) {
    dem::RigidBody& body = s_.world.body(b);
    if (!body.is_free() || std::size_t(b) >= kicks.size()) continue;
    const flow::BodyKick& k = kicks[std::size_t(b)];
    const Vec2 v = body.velocity() + k.dv;
    const double w = body.omega() + k.domega;
    const Vec2 x = body.position() + dt * v;
    const double a = body.angle() + dt * w;
    if (!x.allFinite() || !std::isfinite(a) || !v.allFinite() || !std::isfinite(w)) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "step %lld, t = %.6f s: body \"%s\": its state is no longer finite in phase "
                    "solve (the water's impulse %.3g, %.3g m/s); likely cause: the step is too "
                    "long for the flow: lower solver.cfl (now %.3g)",
                    s_.step, s_.t, body.name().c_str(), k.dv.x(), k.dv.y(), model_.projection_cfl);
      throw NumericalError(buf);
    }
    body.set_velocity(v, w);
    body.set_pose(x, a);
  }
}

template <class T>
void Solver<T>::integrate_bodies() {
  if (!model_.free_bodies) return;
  s_.world.collide();
  s_.world.integrate(s_.dt);
}

template <class T>
void Solver<T>::check_health_projection() {
  const flow::FlowStats& st = s_.flow.stats();
  s_.max_speed_seen = std::max(s_.max_speed_seen, st.max_speed);
  if (st.bad_point < 0) return;
  const auto& p = s_.mpm.points();
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "step %lld, t = %.6f s: point %ld at (%.4g, %.4g) m: %s in phase g2p; likely "
                "cause: the step is too long for the flow: lower solver.cfl (now %.3g)",
                s_.step, s_.t, st.bad_point, double(p.x[0][std::size_t(st.bad_point)]),
                double(p.x[1][std::size_t(st.bad_point)]), st.bad_what.c_str(),
                model_.projection_cfl);
  throw NumericalError(buf);
}

template <class T>
void Solver<T>::control_dt_projection() {
  // CFL on the fastest point and the fastest body, and sqrt(dx / g), the period scale of the
  // shortest surface wave the grid holds (model.cpp). The surface's long-wave celerity needs no
  // limit of its own: the pressure carries the wave implicitly (a placed H/d = 0.3 wave's run-up
  // at dx 0.01 m: R/d 0.64194 with steps on the flow speed, 0.64167 with 4 times as many on the
  // celerity)
  double v = s_.flow.stats().max_speed;
  for (const dem::RigidBody& b : s_.world.bodies()) {
    const double r = b.shape().bounding_radius();
    v = std::max(v, b.velocity().norm() + std::abs(b.omega()) * r);
  }
  double dt = model_.projection_cfl * std::sqrt(model_.dx / kGravity);
  if (v > 0) dt = std::min(dt, model_.projection_cfl * model_.dx / v);
  // the body-body contacts are explicit: their spring's period bounds the step while a free body
  // is within reach of another (two cells, or two steps at their speeds)
  if (model_.free_bodies && free_body_near(2 * model_.dx + 2 * dt * v))
    dt = std::min(dt, model_.courant * s_.world.stable_dt());
  set_dt(dt, v);
}

template <class T>
void Solver<T>::check_health() {
  if (model_.projection) return check_health_projection();
  const mpm::StepStats& st = s_.mpm.stats();
  const double cs = model_.sound_speed;
  s_.max_speed_seen = std::max(s_.max_speed_seen, st.max_speed);
  char where[160];
  std::snprintf(where, sizeof where, "step %lld, t = %.6f s", s_.step, s_.t);
  // the likely cause, from what the step saw
  auto cause = [&]() -> std::string {
    char buf[256];
    if (st.max_speed > 0.1 * cs) {
      std::snprintf(
          buf, sizeof buf,
          "flow speed %.3g m/s exceeds sound_speed/10 = %.3g m/s: raise solver.sound_speed",
          st.max_speed, 0.1 * cs);
      return buf;
    }
    if (st.min_J < 0.9)
      return "water compressed by more than 10 %: raise solver.sound_speed or lower solver.courant";
    std::snprintf(
        buf, sizeof buf,
        "the step is too long for the flow: lower solver.courant (now %.3g) or solver.cfl "
        "(now %.3g)",
        model_.courant, model_.cfl);
    return buf;
  };
  // "point N at (x, z) m" for a point the check names ("" for none)
  auto point_text = [&](long k) -> std::string {
    if (k < 0) return {};
    const auto& p = s_.mpm.points();
    char buf[96];
    std::snprintf(buf, sizeof buf, "point %ld at (%.4g, %.4g) m", k, double(p.x[0][std::size_t(k)]),
                  double(p.x[1][std::size_t(k)]));
    return buf;
  };
  auto at_point = [&](long k) { return k < 0 ? std::string() : ", " + point_text(k); };
  if (st.bad_point >= 0)
    throw NumericalError(std::string(where) + ": " + point_text(st.bad_point) + ": " + st.bad_what +
                         " in phase g2p; likely cause: " + cause());
  if (st.max_speed > 0.5 * cs) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  ": flow speed %.3g m/s exceeds sound_speed/2 = %.3g m/s (phase g2p%s): raise "
                  "solver.sound_speed",
                  st.max_speed, 0.5 * cs, at_point(st.fast_point).c_str());
    throw NumericalError(std::string(where) + buf);
  }
  if (st.min_J < 0.8) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  ": water compressed to %.3g of its volume (phase g2p%s, density +%.0f %%): "
                  "raise solver.sound_speed or lower solver.courant",
                  st.min_J, at_point(st.squeezed_point).c_str(), 100 * (1 / st.min_J - 1));
    throw NumericalError(std::string(where) + buf);
  }
  if (st.max_speed > 0.1 * cs && !s_.warned_speed) {
    s_.warned_speed = true;
    log_warn(std::string(where) + ": " + cause() + " (density errors grow past 1 %)");
  }
}

template <class T>
void Solver<T>::control_dt() {
  if (model_.projection) return control_dt_projection();
  // Eq. (30) with the velocity CFL on the fastest point and the bodies' contact step
  double dt = model_.dt_initial;
  const mpm::StepStats& st = s_.mpm.stats();
  const double v = st.max_speed;
  if (v > 0) dt = std::min(dt, model_.cfl * model_.dx / v);
  // Eq. (30) takes the sound speed of water at rest (dt_initial). With step_sound = "local":
  // compressed water carries sound faster, c = Cs (rho/rho0)^((gamma-1)/2) from the Tait EOS
  // (Eq. 23), and the flow adds its own speed: the acoustic limit is kappa h_s / (c + |v|) on the
  // most compressed point (Monaghan 1992)
  if (model_.step_sound_local) {
    const double J = std::clamp(st.min_J, 0.5, 1.0);
    const double c = model_.sound_speed * std::pow(J, -0.5 * (model_.engine.gamma - 1));
    dt = std::min(dt, model_.courant * model_.step_length() / (c + v));
  }
  if (model_.free_bodies) dt = std::min(dt, model_.courant * s_.world.stable_dt());
  set_dt(dt, v);
}

// The next step dt [s] (v [m/s] the flow speed it was sized on), refused once it has collapsed.
template <class T>
void Solver<T>::set_dt(double dt, double v) {
  if (dt < dt_floor_) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "step %lld, t = %.6f s: time step collapsed to %.3g s (phase dt; flow speed %.3g "
                  "m/s): the flow has blown up",
                  s_.step, s_.t, dt, v);
    throw NumericalError(buf);
  }
  s_.dt = dt;
  fit_dt_to_stop();
}

template <class T>
void Solver<T>::fit_dt_to_stop() {
  // land exactly on the next output time without a sliver step
  const double left = stop_ - s_.t;
  if (!(left > 0)) return;
  if (s_.dt >= left * (1 - 1e-12))
    s_.dt = left;
  else if (s_.dt * 2 > left)
    s_.dt = 0.5 * left;
}

template class Solver<float>;
template class Solver<double>;

}  // namespace flume
