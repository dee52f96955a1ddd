// scenes/beach.lua, the 1:19.85 beach of Synolakis (1987), starts under every scheme: its exact
// wave placed in the water next to a slope whose core reaches below the bed (the contact's
// settled layer samples the wave's flow on the slope's face, clamped to the water column).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scene/load.hpp"
#include "sim/solver.hpp"

using namespace flume;

TEST_CASE("a wave placed in front of a beach starts under every scheme") {
  for (const char* scheme : {"paper", "apic", "projection"}) {
    CAPTURE(scheme);
    const SceneDesc d = scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/beach.lua",
                                          {{"dx", "0.04"}, {"eps", "0.3"}, {"scheme", scheme}});
    const Model m = compile(d);
    State<double> s = make_state<double>(m);
    Solver<double> solver(m, s);
    solver.prime();
    // at rest but for the wave: no point faster than the crest's water, u = c H / (d + H) in
    // the shallow-water limit, 0.35 m/s here; the exact wave's crest is about 10 % faster
    const double c = m.initial_waves.at(0).celerity(), u_crest = c * 0.3 / 1.3;
    const auto& p = s.mpm.points();
    double fastest = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      fastest = std::max(fastest, std::hypot(double(p.v[0][i]), double(p.v[1][i])));
    MESSAGE(std::string(scheme) << ": fastest point at t = 0 " << fastest << " m/s, crest "
                                << u_crest);
    CHECK(fastest > 0.9 * u_crest);
    CHECK(fastest < 1.3 * u_crest);
    for (int k = 0; k < 20; ++k) solver.step();
    CHECK(s.leaks == 0);
  }
}

TEST_CASE("a gentle slope whose core reaches the flume's end under the bed leaves the end wall") {
  // 1:19.85 from x0 = 1 m: the slope's core, drawn 0.05 m below the bed, starts at x = 0.01 m.
  // Only a body that holds water at an end moves the hard wall behind it (model.cpp
  // compile_grid); here the flume's wall holds it, and no water runs out past x = 0
  const SceneDesc d = scene::load_scene_string(
      "flume  { length = 3.0, height = 0.4, dx = 0.02 }\n"
      "water  { depth = 0.2 }\n"
      "slope  { x0 = 1.0, gradient = 1 / 19.85, name = \"beach\" }\n"
      "output { until_t = 0.3, every = 0.1 }\n",
      "gentle.lua");
  const Model m = compile(d);
  CHECK(m.engine.walls.x0 == 0);
  CHECK(m.engine.walls.x1 > 3.0);  // the slope holds the water at the far end
  State<double> s = make_state<double>(m);
  Solver<double> solver(m, s);
  solver.prime();
  while (s.t < 0.3 - 1e-9) solver.step();
  const auto& p = s.mpm.points();
  double x_min = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i) x_min = std::min(x_min, double(p.x[0][i]));
  CHECK(x_min > -0.5 * m.spacing);
}

TEST_CASE("bed friction lowers the run-up on the beach; a free body refuses it") {
  auto runup = [](const char* manning) {
    const SceneDesc d = scene::load_scene(
        std::string(FLUME_SOURCE_DIR) + "/scenes/beach.lua",
        {{"dx", "0.04"}, {"eps", "0.3"}, {"scheme", "projection"}, {"manning", manning}});
    const Model m = compile(d);
    State<double> s = make_state<double>(m);
    Solver<double> solver(m, s);
    solver.prime();
    const int beach = m.body_index("beach");
    double top = -1;
    while (s.t < d.output.until_t - 1e-9) {
      solver.step();
      const double z = s.loads[std::size_t(beach)].top;
      if (std::isfinite(z)) top = std::max(top, z);
    }
    return top - m.still_level;
  };
  const double smooth = runup("0"), rough = runup("0.02");
  MESSAGE("run-up at dx 0.04: " << smooth << " m frictionless, " << rough << " m with n = 0.02");
  CHECK(rough < smooth - 0.005);
  CHECK(rough > 0.3 * smooth);
  CHECK_THROWS_WITH_AS(
      compile(scene::load_scene_string(
          "flume { length = 2, height = 0.5, dx = 0.04 }\n"
          "water { depth = 0.2 }\n"
          "output { until_t = 0.1 }\n"
          "body  { polygon = {{0.8, 0.15}, {1.0, 0.15}, {1.0, 0.3}, {0.8, 0.3}},\n"
          "        name = \"box\", fixed = false, density = 500, manning = 0.01 }\n",
          "free.lua")),
      doctest::Contains("body.manning: bed friction acts on fixed bodies only"), InputError);
}

TEST_CASE("run-up on a sloping face is the shoreline: the bed at the water's edge") {
  // a film 0.04 m thick lying on a 1:2 slope (toe at x = 0.5 m), its upper edge at x = 1.1 m,
  // where the bed stands 0.3 m: the sensor reads the bed where the water ends, not the top of
  // the film 0.045 m above it (a vertical face's reading is its water's top: runup_wall.lua)
  const SceneDesc d = scene::load_scene_string(
      "flume  { length = 1.6, height = 0.6, dx = 0.02 }\n"
      "slope  { x0 = 0.5, gradient = 0.5, name = \"bank\" }\n"
      "water  { polygon = {{0.7, 0.1}, {1.1, 0.3}, {1.1 - 0.02, 0.3 + 0.04}, {0.7 - 0.02, 0.1 + "
      "0.04}} }\n"
      "runup  { body = \"bank\" }\n"
      "solver { scheme = \"projection\" }\n"
      "output { until_t = 0.01, every = 0.01 }\n",
      "film.lua");
  const Model m = compile(d);
  State<double> s = make_state<double>(m);
  Solver<double> solver(m, s);
  solver.prime();
  solver.step();
  const auto& p = s.mpm.points();
  double z_top = -1;  // the film's highest point
  for (std::size_t i = 0; i < p.size(); ++i) z_top = std::max(z_top, double(p.x[1][i]));
  const double R = s.loads[std::size_t(m.body_index("bank"))].top;
  MESSAGE("shoreline " << R << " m, the water's edge on the bed 0.3 m, film top "
                       << z_top + 0.5 * m.spacing << " m");
  CHECK(std::abs(R - 0.3) < 0.5 * m.spacing);
  CHECK(R < z_top - m.spacing);
}

TEST_CASE("projection: still water on a gentle slope stays where it is, shoreline and all") {
  // 0.2 m of still water on a 1:15 slope from x = 1 m (the shoreline at x = 4 m) at dx 0.02 m:
  // the water within half a cell of the bed near the shore lies in cells the slope cuts, and its
  // free surface must still read as level. Read against the open part of the cell alone, it
  // read low there (the surface row's cells under 1/2 full), the water ran up the slope at up to
  // 0.19 m/s and the shoreline stood 6 mm (0.3 cells) high after 0.5 s.
  const SceneDesc d = scene::load_scene_string(
      "flume  { length = 5.6, height = 0.5, dx = 0.02 }\n"
      "water  { depth = 0.2 }\n"
      "slope  { x0 = 1.0, gradient = 1 / 15, x1 = 5.5, name = \"beach\" }\n"
      "wall   { x = 5.6, bottom = 0.3 }\n"
      "runup  { body = \"beach\" }\n"
      "solver { scheme = \"projection\" }\n"
      "output { until_t = 2, every = 0.1 }\n",
      "still_beach.lua");
  const Model m = compile(d);
  State<double> s = make_state<double>(m);
  Solver<double> solver(m, s);
  solver.prime();
  const int beach = m.body_index("beach");
  solver.step();
  const double R0 = s.loads[std::size_t(beach)].top;
  double drift = 0, late_rms = 0;
  int late = 0;
  while (s.t < d.output.until_t - 1e-9) {
    solver.step();
    drift = std::max(drift, std::abs(s.loads[std::size_t(beach)].top - R0));
    if (s.t < 1) continue;
    const auto& p = s.mpm.points();
    double v2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      v2 += double(p.v[0][i]) * p.v[0][i] + double(p.v[1][i]) * p.v[1][i];
    late_rms += v2 / double(p.size());
    ++late;
  }
  late_rms = std::sqrt(late_rms / late);
  MESSAGE("still water on a 1:15 slope: shoreline " << R0 << " m, moved up to " << drift * 1e3
                                                    << " mm in 2 s; rms point speed over 1-2 s "
                                                    << late_rms << " m/s");
  CHECK(std::abs(R0 - m.still_level) < 0.25 * m.dx);
  CHECK(drift < 0.1 * m.dx);
  CHECK(late_rms < 0.005);
}

TEST_CASE("projection: a film on a frictionless slope slides down it at g sin(beta)") {
  // a film 0.04 m (2 cells) thick on a 1:5 slope, released at rest with no bed friction: free
  // slip, so its mean speed down the slope is g sin(beta) t, 0.577 m/s at 0.3 s. The slope's
  // staircase of closed cell faces once carried the bed's zero velocity to the points beside it
  // (a no-slip bed over a cell): 0.470 m/s (81 %); they now take the water's extrapolated
  // velocity (0.557, 97 %)
  const SceneDesc d = scene::load_scene_string(
      "flume  { length = 2.0, height = 0.6, dx = 0.02 }\n"
      "slope  { x0 = 0.0, gradient = 0.2, name = \"bank\" }\n"
      "water  { polygon = {{1.2, 0.24}, {1.6, 0.32}, {1.6, 0.32 + 0.04 * math.sqrt(1.04)}, "
      "{1.2, 0.24 + 0.04 * math.sqrt(1.04)}} }\n"
      "solver { scheme = \"projection\" }\n"
      "output { until_t = 0.3, every = 0.05 }\n",
      "slide.lua");
  const Model m = compile(d);
  State<double> s = make_state<double>(m);
  Solver<double> solver(m, s);
  solver.prime();
  solver.set_stop(0.3);
  while (s.t < 0.3 - 1e-12) solver.step();
  const double sb = 0.2 / std::sqrt(1.04), cb = 1 / std::sqrt(1.04);
  const auto& p = s.mpm.points();
  double down = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    down -= double(p.v[0][i]) * cb + double(p.v[1][i]) * sb;
  down /= double(p.size());
  const double expected = kGravity * sb * s.t;
  MESSAGE("film on a frictionless 1:5 slope at t = " << s.t << " s: mean speed down it " << down
                                                     << " m/s, g sin(beta) t = " << expected);
  CHECK(down > 0.93 * expected);
  CHECK(down < 1.02 * expected);
}
