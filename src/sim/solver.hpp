// Solver::step(): one time step of the coupled MPM-SDEM flume.
#pragma once

#include <array>
#include <string>

#include "couple/coupling.hpp"
#include "couple/friction.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"

namespace flume {

// The phases of a step, in order (see Solver::step() in solver.cpp).
enum class Phase : int { sort, drivers, contacts, p2g, grid, solve, g2p, bodies, dt, count };
const char* phase_name(Phase p);

struct Profile {
  std::array<double, std::size_t(Phase::count)> seconds{};  // [s] wall time per phase
  long long steps = 0;
  // the projection scheme's pressure solves
  long long solves = 0, solve_iterations = 0;
  int solve_iterations_max = 0;
  double water_cells = 0;  // summed over the solves
  double total() const;
  // "phase  seconds  share  us/step" table
  std::string table() const;
};

template <class T>
class Solver {
 public:
  Solver(const Model& model, State<T>& state);

  // Advances the state by state.dt and chooses the next dt. Throws NumericalError (exit 3)
  // naming the step, time, point and phase when the state leaves its valid range. It senses
  // nothing itself: the contacts it found (State::loads, at State::loads_t) are there for the
  // probes after it (Probes::sense).
  void step();

  // Before the first step: sort the points, pose the bodies, find the contacts and fill the grid
  // with the state at t, so probes and sensors read the initial state like any other.
  void prime();
  // Bring the body loads up to the current time (poses and contacts at t), for the sensors.
  void sense();

  // The next time the run must land on exactly (an output time): steps shorten to hit it.
  void set_stop(double t_stop);
  // Record which points touch a body each step (State::in_contact), for frames and VTK.
  void track_contacts(bool on) { track_contacts_ = on; }

  const Profile& profile() const { return profile_; }
  // After a restart: the time per phase of the run so far, so the profile counts the whole run.
  void restore_profile(const Profile& p) { profile_ = p; }
  const Model& model() const { return model_; }

 private:
  void step_projection();
  void project(double dt);
  void fit_dt_to_stop();
  void set_dt(double dt, double v);
  void drive_bodies();
  void contacts();
  void integrate_bodies();
  // the incompressible scheme's free bodies (step_projection): their velocity without the water,
  // and after the projection their velocity with it and their new pose
  struct FreeStart {
    Vec2 v{0, 0};
    double omega = 0;
  };
  std::vector<FreeStart> predict_free_bodies(double dt);
  void move_free_bodies(double dt);
  bool free_body_near(double margin) const;
  void control_dt();
  void check_health();
  void control_dt_projection();
  void check_health_projection();

  const Model& model_;
  State<T>& s_;
  couple::Coupler<T> coupler_;
  couple::BedFriction<T> friction_;  // the beds' Manning friction
  void apply_bed_friction(double dt);
  std::vector<flow::FlowLoad> flow_loads_;  // pressure loads of the last projection, per body
  Profile profile_;
  double dt_floor_ = 0;  // [s] below this the time step has collapsed
  double stop_ = 0;      // [s]
  bool track_contacts_ = false;
};

extern template class Solver<float>;
extern template class Solver<double>;

}  // namespace flume
