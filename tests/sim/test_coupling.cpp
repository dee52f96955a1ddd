// The MPM-SDEM coupling as the shipped scenes use it: a seawall holds still water with exactly
// the hydrostatic force, no water point passes through the paddle or the wall, and a generated
// wave runs up the wall close to theory even on a coarse grid.
#include <doctest/doctest.h>

#include <cmath>

#include "choices.hpp"
#include "probe/probes.hpp"
#include "scene/load.hpp"
#include "sim/solver.hpp"

using namespace flume;

namespace {

std::string scene_path(const char* name) {
  return std::string(FLUME_SOURCE_DIR) + "/scenes/" + name;
}

template <class T>
struct Runner {
  Model model;
  State<T> state;
  Solver<T> solver;
  Probes<T> probes;  // sensing after every step, as `flume run` does (no series written)
  explicit Runner(const SceneDesc& d)
      : model(compile(d)), state(make_state<T>(model)), solver(model, state), probes(model) {
    solver.prime();
  }
  void run_until(double t) {
    solver.set_stop(t);
    while (state.t < t - 1e-12) solver.step(), probes.sense(state);
    solver.sense();
  }
};

}  // namespace

TEST_CASE("a seawall holds still water with rho g d^2 / 2 and nothing leaks through it") {
  // the seawall scene with the wave removed: a piston at rest (start after the end) and the wall
  // at the paper's resolution (dx = 0.01 m); at dx = 0.02 m the force wanders by ~2 %. flume's
  // surface spread of the contact forces holds it within 2 %; the paper's shape-function spread
  // (scheme paper's default) lets it wander 2.4 % (measured), held to 3 %
  using Spread = ContactDef::Spread;
  for (const Spread spread : {Spread::surface, Spread::shape}) {
    SceneDesc d = scene::load_scene(scene_path("seawall.lua"), {{"dx", "0.01"}});
    d.pistons.front().start = 10;
    d.output.until_t = 0.6;
    d.contact.spread = spread;
    Runner<double> r(d);
    const int wall = r.model.body_index("seawall");
    const double expected = 0.5 * 1000 * kGravity * 0.2 * 0.2;  // rho g d^2 / 2 [N/m]
    double worst = 0;
    for (double t = 0.05; t <= 0.6 + 1e-9; t += 0.05) {
      r.run_until(t);
      const double F = r.state.loads[std::size_t(wall)].force.x();
      worst = std::max(worst, std::abs(F - expected) / expected);
    }
    const bool surface = spread == Spread::surface;
    const std::string name = surface ? "surface" : "shape";
    MESSAGE("still-water force on the seawall, "
            << name << " spread: worst deviation " << 100 * worst
            << " % of rho g d^2/2 = " << expected << " N/m over 0.6 s; leaks " << r.state.leaks);
    CHECK(worst < (surface ? 0.02 : 0.03));
    CHECK(r.state.leaks == 0);
  }
}

TEST_CASE("a generated wave runs up the seawall; no point passes the paddle or the wall") {
  // coarse (dx = 0.02 m, 10 cells over the depth): R/d within 10 % of Su & Mirie for H/d = 0.3
  // with flume's choices; the paper's own (scheme paper's defaults) give -16.4 % here (measured;
  // flume validate's fidelity table splits such a loss into its causes)
  SceneDesc d = scene::load_scene(scene_path("seawall.lua"), {{"dx", "0.02"}, {"eps", "0.3"}});
  test::use_flume_choices(d);
  d.output.until_t = 3.0;
  Runner<double> r(d);
  r.run_until(3.0);
  REQUIRE(r.model.desc.runups.size() == 1);
  REQUIRE(r.model.desc.runups[0].body == "seawall");
  const double R = (r.probes.runup_top_max()[0] - 0.2) / 0.2;
  const double eps = 0.3, su_mirie = 2 * eps + eps * eps / 2 + 0.75 * eps * eps * eps;
  MESSAGE("run-up R/d = " << R << " (Su & Mirie " << su_mirie << ", deviation "
                          << 100 * (R - su_mirie) / su_mirie << " %); leaks " << r.state.leaks);
  CHECK(std::abs(R - su_mirie) / su_mirie < 0.10);
  CHECK(r.state.leaks == 0);
}

TEST_CASE("a wall's run-up is where the water's volume ends, however its points are arranged") {
  // a block of still water 0.2 m deep against a wall at x = 1 m, its points then stretched as
  // water rising at a wall stretches them: rows lambda spacings apart, columns 1/lambda apart
  // (the same area each). The surface stands at lambda 0.2 m; the top row lambda / 2 spacings
  // below it, so "top point + half a spacing" reads (lambda - 1) / 2 spacings low
  for (const double lambda : {1.0, 1.4, 1.8}) {
    CAPTURE(lambda);
    const SceneDesc d = scene::load_scene_string(
        "flume  { length = 1.0, height = 0.6, dx = 0.02 }\n"
        "water  { polygon = {{0.6, 0}, {1.0, 0}, {1.0, 0.2}, {0.6, 0.2}} }\n"
        "wall   { x = 1.0, name = \"wall\" }\n"
        "runup  { body = \"wall\" }\n"
        "solver { scheme = \"projection\" }\n"
        "output { until_t = 0.01, every = 0.01 }\n",
        "stretched.lua");
    const Model m = compile(d);
    State<double> s = make_state<double>(m);
    auto& p = s.mpm.points();
    double z_top = -1;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.x[0][i] = 1.0 - (1.0 - p.x[0][i]) / lambda;
      p.x[1][i] *= lambda;
      z_top = std::max(z_top, p.x[1][i]);
    }
    s.mpm.moved();
    Solver<double> solver(m, s);
    solver.prime();
    const double top = s.loads[std::size_t(m.body_index("wall"))].top, surface = lambda * 0.2;
    const double sp = m.spacing, lattice = z_top + 0.5 * sp;
    MESSAGE("stretch " << lambda << ": run-up reads " << (top - surface) / sp
                       << " spacings from the surface; top point + half a spacing "
                       << (lattice - surface) / sp);
    CHECK(std::abs(top - surface) < 0.1 * sp);
    if (lambda > 1.5) CHECK(lattice < surface - 0.35 * sp);
  }
}
