// Free bodies in still water (scenes/floating_box.lua): the first force on a box is its
// buoyancy, and a floating box settles at the draft Archimedes gives it.
#include <doctest/doctest.h>

#include <cmath>

#include "bodies.hpp"

using namespace flume;
using flume::test::BoxRun;
using flume::test::BoxShape;

namespace {

// forces on a box held where the scene draws it, at t = 0 and every 0.02 s to 0.2 s, against
// rho g times its area below the still level: the first within 1 %, their mean within 2 %, each
// within 5 % (the weakly compressible water settles: at dx = 0.02 m the mean is 1.0-1.3 % low
// and rows wander by up to 4 %; at 0.01 m they stay within 0.5 %)
// With the projection scheme the first force is the pressure solve's, which converges to it at
// first order in dx (-1.45, -1.10, -0.37 % at dx 0.02, 0.01, 0.005 m for the box half in the
// water): its first row is held to 2 %.
void check_buoyancy(const std::vector<std::pair<std::string, std::string>>& set,
                    double submerged_area, const char* what, double first_tol = 0.01) {
  BoxRun r(BoxRun::scene(set));
  const double expected = 1000 * kGravity * submerged_area;
  const Vec2 f0 = r.force();
  double worst = 0, mean = 0;
  for (int i = 1; i <= 10; ++i) {
    r.run_until(0.02 * i);
    worst = std::max(worst, std::abs(r.force().y() - expected) / expected);
    mean += r.force().y() / 10;
    CHECK(std::abs(r.force().x()) < 1e-3 * expected);
  }
  MESSAGE(std::string(what) << ": buoyancy " << expected << " N/m; first force " << f0.y()
                            << " N/m (" << 100 * (f0.y() - expected) / expected
                            << " %), mean to 0.2 s " << 100 * (mean - expected) / expected
                            << " %, worst " << 100 * worst << " %");
  CHECK(f0.y() == doctest::Approx(expected).epsilon(first_tol));
  CHECK(std::abs(f0.x()) < 1e-6 * expected);
  CHECK(mean == doctest::Approx(expected).epsilon(0.02));
  CHECK(worst < 0.05);
}

}  // namespace

TEST_CASE("a box in still water feels its buoyancy from the first step") {
  // dx = 0.02 m; the box drawn anywhere on the lattice (its faces cut the sub-cells); the
  // weakly compressible water through the contact springs, the incompressible water through the
  // pressure on the faces it covers
  const BoxShape box;
  const double T = box.draft(500);
  for (const std::string scheme : {"paper", "projection"}) {
    CAPTURE(scheme);
    const double tol = scheme == "projection" ? 0.02 : 0.01;
    check_buoyancy({{"L", "1.0"}, {"dx", "0.02"}, {"fixed", "true"}, {"scheme", scheme}},
                   box.area_below(T), "box half in the water", tol);
    // 0.1 m deeper: under water, its whole area
    check_buoyancy(
        {{"L", "1.0"}, {"dx", "0.02"}, {"fixed", "true"}, {"offset", "0.1"}, {"scheme", scheme}},
        box.area(), "box under water", tol);
  }
}

TEST_CASE("a floating box settles at Archimedes' draft, densities 300 to 800") {
  // dx = 0.02 m (5 cells over the box's height), 1 s from rest at the Archimedes draft: the
  // mean draft over the last 0.5 s, below the still level the gauges see, within 2 %; the
  // start is quiet (the box never moves faster than 1 cm/s). Under the projection scheme the
  // box is a moving solid boundary, two-way coupled in the pressure solve
  const BoxShape box;
  for (const char* scheme : {"paper", "projection"})
    for (double rho : {300.0, 550.0, 800.0}) {
      CAPTURE(scheme);
      BoxRun r(BoxRun::scene({{"L", "1.0"},
                              {"dx", "0.02"},
                              {"density", std::to_string(rho)},
                              {"every", "0.02"},
                              {"scheme", scheme}}));
      const double g0 = r.level(0) - r.model.still_level;
      double draft = 0, w_max = 0;
      int n = 0;
      for (int i = 1; i <= 50; ++i) {
        r.run_until(0.02 * i);
        w_max = std::max(w_max, std::abs(r.box().synced_velocity(r.state.world.gravity()).y()));
        if (r.state.t < 0.5 - 1e-9) continue;
        draft += r.level(g0) - (r.box().position().y() - 0.5 * box.height());
        ++n;
      }
      draft /= n;
      const double T = box.draft(rho);
      MESSAGE(scheme << ", density " << rho << ": draft " << draft << " m, Archimedes " << T
                     << " m, error " << 100 * (draft - T) / T << " %; fastest heave " << w_max
                     << " m/s");
      CHECK(draft == doctest::Approx(T).epsilon(0.02));
      CHECK(w_max < 0.01);
    }
}

TEST_CASE("a solitary wave carries a floating block to the seawall and lifts it with the run-up") {
  // scenes/debris_seawall.lua at dx = 0.02 m: H/d = 0.4, the block 0.05 m off the wall. The
  // crest reaches the wall at about 2.4 s; the run-up there is R = 0.93 d (Su & Mirie). Both
  // the weakly compressible scheme (contact springs) and the incompressible one (the block a
  // moving solid boundary, two-way coupled in the pressure solve)
  for (const std::string scheme : {"paper", "projection"}) {
    CAPTURE(scheme);
    SceneDesc d = scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/debris_seawall.lua",
                                    {{"dx", "0.02"}, {"frames", "false"}, {"scheme", scheme}});
    Model m = compile(d);
    State<double> s = make_state<double>(m);
    Solver<double> solver(m, s);
    solver.prime();
    const int block = m.body_index("block"), wall = m.body_index("seawall");
    const Vec2 start = s.world.body(block).position();
    double x_max = start.x(), z_max = start.y(), wall_force = 0;
    for (int i = 1; i <= 130; ++i) {  // to 2.6 s, past the highest run-up
      solver.set_stop(0.02 * i);
      while (s.t < 0.02 * i - 1e-12) solver.step();
      solver.sense();
      x_max = std::max(x_max, s.world.body(block).position().x());
      z_max = std::max(z_max, s.world.body(block).position().y());
      wall_force = std::max(wall_force, s.loads[std::size_t(wall)].force.x());
    }
    MESSAGE(scheme << ": block carried " << 1000 * (x_max - start.x())
                   << " mm towards the wall, lifted " << 1000 * (z_max - start.y())
                   << " mm; peak water force on the wall " << wall_force << " N/m; leaks "
                   << s.leaks);
    CHECK(x_max - start.x() > 0.01);
    // the block's front face never passes the wall's face
    CHECK(x_max + 0.5 * 0.104 < 2.5);
    CHECK(z_max - start.y() > 0.5 * 0.93 * 0.2);
    CHECK(s.leaks == 0);
    // the wall feels more than the still water's rho g d^2 / 2 = 196 N/m as the wave hits it
    CHECK(wall_force > 1.5 * 196.2);
  }
}

TEST_CASE("a floating box released below its draft heaves no livelier than linear theory") {
  // flume validate bodies' coarsest heave run (dx = 0.02 m, about 15 s on 2 cores). Radiation
  // is the least damping a box can have, so its first overshoot past equilibrium is at most
  // linear theory's (5.5 mm of the 10 mm release); it turns on the time scale of its natural
  // period (linear theory: 0.38 s; the box here is nearly critically damped and takes about
  // 0.7 s); and it turns near Archimedes' equilibrium, not thrown out of the water
  const test::HeaveDecay ref = test::box_heave_reference();
  const test::HeaveSeries s = test::box_heave_series("0.02");
  const double z_eq = 0.3 - 0.204 * 0.01 / 4.0;  // the still level falls as the box rises [m]
  std::size_t i1 = 0;                            // the first turn: the highest point before 1 s
  for (std::size_t i = 0; i < s.t.size() && s.t[i] < 1.0; ++i)
    if (s.z[i] > s.z[i1]) i1 = i;
  const double overshoot = s.z[i1] - z_eq, ref_overshoot = ref.extrema[1].second - ref.z_eq;
  MESSAGE("first turn at " << s.t[i1] << " s, " << 1000 * overshoot << " mm past equilibrium; "
                           << "linear theory " << ref.extrema[1].first << " s, "
                           << 1000 * ref_overshoot << " mm");
  CHECK(overshoot < ref_overshoot * 1.05);
  CHECK(std::abs(overshoot) < 0.02 * test::BoxShape{}.draft(500));
  CHECK(s.t[i1] > 0.5 * ref.extrema[1].first);
  CHECK(s.t[i1] < 2 * ref.period);
}

TEST_CASE("projection: a box released below its draft heaves with linear theory's period") {
  // the incompressible scheme's box (two-way coupled: its inertia and the water's added mass in
  // one solve) at dx = 0.01 m, about 10 s on 2 cores: period within 5 % and damping ratio within
  // 20 % of linear theory's free decay (measured: +1.2 % and +8 %; the weakly compressible
  // scheme's is +17 %, set by its sound speed), around Archimedes' equilibrium
  const test::HeaveDecay ref = test::box_heave_reference();
  const std::optional<test::HeaveDecay> h = test::box_heave("0.01", "projection");
  REQUIRE(h);
  const double z_eq = 0.3 - 0.204 * 0.01 / 4.0;  // the still level falls as the box rises [m]
  MESSAGE("period " << h->period << " s (linear theory " << ref.period << "), damping ratio "
                    << h->zeta << " (" << ref.zeta << "), equilibrium " << 1000 * (h->z_eq - 0.3)
                    << " mm from the still draft");
  CHECK(h->period == doctest::Approx(ref.period).epsilon(0.05));
  CHECK(h->zeta == doctest::Approx(ref.zeta).epsilon(0.2));
  CHECK(std::abs(h->z_eq - z_eq) < 0.02 * test::BoxShape{}.draft(500));
}
