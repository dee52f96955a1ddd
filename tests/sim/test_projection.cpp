// The incompressible projection scheme (src/flow), short and coarse for every CI run:
// hydrostatic still water against a wall, the projected velocity's divergence, the water's
// volume and a placed solitary wave that keeps its height over a short flume.
#include <doctest/doctest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "dem/rigid_body.hpp"
#include "flow/solids.hpp"
#include "probe/probes.hpp"
#include "scene/load.hpp"
#include "scenes.hpp"
#include "sim/solver.hpp"

using namespace flume;

namespace {

SceneDesc still_against_wall(double L, double d, double dx, double until) {
  SceneDesc desc = test::still_water(L, d, dx, SolverDef::Scheme::projection, until);
  WallDef w;
  w.x = L;
  w.name = "wall";
  desc.walls.push_back(w);
  ForceDef f;
  f.body = "wall";
  desc.forces.push_back(f);
  return desc;
}

}  // namespace

TEST_CASE("projection: still water is hydrostatic and loads its wall with rho g d^2 / 2") {
  const double d = 0.2, L = 0.6, dx = 0.02, until = 2.0;
  const Model m = compile(still_against_wall(L, d, dx, until));
  REQUIRE(m.projection);
  State<double> s = make_state<double>(m);
  Solver<double> solver(m, s);
  solver.prime();
  solver.set_stop(until);
  double max_speed = 0, worst_force = 0;
  const double F0 = 0.5 * m.rho0 * kGravity * d * d;
  while (s.t < until - 1e-12) {
    solver.step();
    max_speed = std::max(max_speed, s.flow.stats().max_speed);
    worst_force = std::max(worst_force, std::abs(s.loads[0].force.x() - F0) / F0);
  }
  // pressure at the centres of the water cells below the surface's own cells
  const flow::MacGrid& g = s.flow.grid();
  double worst = 0;
  int n = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      const double z = g.z0 + (k + 0.5) * g.h;
      const std::size_t c = std::size_t(g.cell(i, k));
      if (!s.flow.water()[c] || z > d - g.h) continue;
      const double exact = m.rho0 * kGravity * (d - z);
      worst =
          std::max(worst, std::abs(s.flow.cell_pressure()[c] - exact) / (m.rho0 * kGravity * d));
      ++n;
    }
  MESSAGE("projection still water: " << n << " cells, pressure error max " << worst
                                     << " of rho g d; wall force error max " << worst_force
                                     << " of rho g d^2/2; max speed " << max_speed << " m/s; "
                                     << s.step << " steps");
  CHECK(n > 100);
  CHECK(worst < 0.01);
  CHECK(worst_force < 0.01);
  CHECK(max_speed < 0.01);
  CHECK(s.leaks == 0);
}

TEST_CASE("projection: a placed solitary wave runs divergence free, keeps its volume and height") {
  const double d = 0.2, H = 0.06, dx = 0.02;
  SceneDesc desc = scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/flat_flume.lua",
                                     {{"dx", "0.02"},
                                      {"H", "0.06"},
                                      {"length", "6"},
                                      {"until_t", "1.6"},
                                      {"incident", "wave"},
                                      {"scheme", "projection"}});
  const Model m = compile(desc);
  State<double> s = make_state<double>(m);
  Solver<double> solver(m, s);
  solver.prime();
  const double area0 = s.flow.stats().water_area;
  // the crest starts 2.1 m from the paddle end (where its front tail is 1e-3 H) and passes
  // x = 3 and 4 m
  double worst_div = 0, worst_area = 0, crest[2] = {0, 0};
  const double c = std::sqrt(kGravity * (d + H));
  for (double t = 0.02; t <= 1.6 + 1e-9; t += 0.02) {
    solver.set_stop(t);
    while (s.t < t - 1e-12) {
      solver.step();
      worst_div = std::max(worst_div, s.flow.stats().max_div);
      worst_area = std::max(worst_area, std::abs(s.flow.stats().water_area - area0) / area0);
    }
    for (int g = 0; g < 2; ++g)
      crest[g] = std::max(crest[g], gauge_elevation(s, 3.0 + g, kGaugeHalfWidth * dx, d));
  }
  // the divergence left by the solve, against the flow's own rate c / dx
  MESSAGE("projection placed wave H/d = 0.3, dx = "
          << dx << ": crest " << crest[0] << " m at 3 m (" << 100 * (crest[0] - H) / H << " %), "
          << crest[1] << " m at 4 m (" << 100 * (crest[1] - H) / H << " %), max |div u| "
          << worst_div << " 1/s, water area drift " << 100 * worst_area << " %, " << s.step
          << " steps");
  CHECK(worst_div * dx / c < 1e-4);
  CHECK(worst_area < 0.005);
  // 10 cells over the depth: the wave's loss there is the coarse grid's; validate judges the
  // paper's resolution
  CHECK(std::abs(crest[0] - H) / H < 0.04);
  CHECK(std::abs(crest[1] - H) / H < 0.04);
  CHECK(s.leaks == 0);
}

TEST_CASE("projection: a weakly compressible key is refused by name") {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / "flume_projection_key.lua";
  {
    std::ofstream out(f);
    out << "flume { length = 1, height = 0.4, dx = 0.02 }\nwater { depth = 0.2 }\n"
           "output { until_t = 0.1 }\nsolver { scheme = \"projection\", sound_speed = 30 }\n";
  }
  CHECK_THROWS_WITH_AS(scene::load_scene(f.string(), {}),
                       doctest::Contains(":4: solver.sound_speed: only the weakly compressible"),
                       InputError);
  std::filesystem::remove(f);
}

TEST_CASE("projection: the same scene gives the same numbers whatever the thread count") {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    SceneDesc desc = scene::load_scene(
        std::string(FLUME_SOURCE_DIR) + "/scenes/runup_wall.lua",
        {{"dx", "0.02"}, {"incident", "wave"}, {"until_t", "0.6"}, {"scheme", "projection"}});
    const Model m = compile(desc);
    State<double> s = make_state<double>(m);
    Solver<double> solver(m, s);
    solver.prime();
    solver.set_stop(0.6);
    while (s.t < 0.6 - 1e-12) solver.step();
    return s;
  };
  const int was = omp_get_max_threads();
  const State<double> a = run(1), b = run(2);
  omp_set_num_threads(was);
  REQUIRE(a.mpm.points().size() == b.mpm.points().size());
  CHECK(a.step == b.step);
  CHECK(a.mpm.points().x[0] == b.mpm.points().x[0]);
  CHECK(a.mpm.points().x[1] == b.mpm.points().x[1]);
  CHECK(a.mpm.points().v[0] == b.mpm.points().v[0]);
  CHECK(a.loads[0].force.x() == b.loads[0].force.x());
}

TEST_CASE("projection: the run-up on a wall does not depend on where the grid cuts the wall") {
  // The wall's face at 0, 1/4, 1/2 and 3/4 of a cell short of a cell boundary: the cut cells'
  // solid area and the free surface beside them are exact for a straight face (flow/solids.cpp,
  // Projection::theta), so the run-up changes with the placement by the points' noise only. At
  // dx 0.02 m, with the cell area from 3 x 3 samples and the surface's distances averaged, the
  // four runs spread over 5.2 % of R/d (-7.4 % to -2.1 % from Su & Mirie); with the exact cut
  // cells over 1.2 %. Since the points in open water beside the air keep no affine part
  // (Projection::transfer_to_points) the crest arrives whole and R/d rises by about 1 % there
  // (0.8-1.8 % run as `flume run`, whose steps also stop at every output time), but at three
  // cells per wave height the tip's few points spread it over 2.8 % (1.0 % as `flume run`); at
  // dx 0.01 m over 1.1 %, -1.4 to -2.5 % from Su & Mirie.
  const double d = 0.2, eps = 0.3, dx = 0.01;
  const double R_sm = d * (2 * eps + eps * eps / 2 + 0.75 * eps * eps * eps);  // Su & Mirie 1980
  double lo = 1e9, hi = -1e9;
  for (double setback : {0.0, 0.25, 0.5, 0.75}) {
    const SceneDesc desc =
        scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/runup_wall.lua",
                          {{"dx", "0.01"},
                           {"incident", "wave"},
                           {"scheme", "projection"},
                           {"setback", std::to_string(setback * dx)}});
    const Model m = compile(desc);
    State<double> s = make_state<double>(m);
    Solver<double> solver(m, s);
    solver.prime();
    solver.set_stop(m.t_end);
    const std::size_t wall = std::size_t(m.body_index("seawall"));
    double top = -1e9;
    while (s.t < m.t_end - 1e-12) {
      solver.step();
      if (std::isfinite(s.loads[wall].top)) top = std::max(top, s.loads[wall].top);
    }
    const double R = top - d;
    MESSAGE("setback " << setback << " dx: R/d " << R / d << " (" << 100 * (R - R_sm) / R_sm
                       << " % from Su & Mirie)");
    CHECK(std::abs(R - R_sm) / R_sm < 0.1);
    CHECK(s.leaks == 0);
    lo = std::min(lo, R), hi = std::max(hi, R);
  }
  MESSAGE("run-up spread over the four placements: " << 100 * (hi - lo) / R_sm << " % of R");
  CHECK((hi - lo) / R_sm < 0.02);
}

TEST_CASE("projection: a cell cut by a straight face has its solid area exactly") {
  // a 1:3 slope (its dilated face z = x / 3 + r sqrt(10) / 3) and a wall whose dilated face
  // stands at x = 0.573 m, on a 0.1 m grid: every cell the face cuts, away from the polygons'
  // corners, against its area below (or beyond) the line, integrated here by 20,000 strips;
  // and so each of its horizontal slices, and each covered face's facing
  const double h = 0.1, r = 0.002;
  flow::MacGrid g;
  g.nx = 10, g.nz = 10, g.h = h;
  const dem::Spheropolygon slope_shape({{-1, -1}, {3, -1}, {3, 1}, {-1, -1.0 / 3}}, r);
  const dem::Spheropolygon wall_shape({{0.575, -1}, {2, -1}, {2, 2}, {0.575, 2}}, r);
  for (int which = 0; which < 2; ++which) {
    CAPTURE(which);
    std::vector<dem::RigidBody> bodies;
    bodies.emplace_back(which == 0 ? slope_shape : wall_shape, 2000.0, dem::Motion::fixed, "b");
    flow::FaceField u, w;
    u.resize(g.ufaces());
    w.resize(g.wfaces());
    std::vector<double> cell;
    flow::CutSlices slices;
    flow::Solids solids;
    solids.update(g, bodies, u, w, cell, slices);
    const double lift = r * std::sqrt(10.0) / 3;
    constexpr int ns = flow::CutSlices::kSubLayers;
    // the solid part of the rectangle [x0, x0 + h] x [z0, z0 + hz], over its area
    auto exact = [&](double x0, double z0, double hz) {
      double e = 0;
      const int n = 20000;
      for (int q = 0; q < n; ++q) {
        const double x = x0 + (q + 0.5) * h / n;
        if (which == 0)
          e += std::clamp(x / 3 + lift - z0, 0.0, hz) / (hz * n);
        else
          e += x >= 0.575 - r ? 1.0 / n : 0.0;
      }
      return e;
    };
    double worst = 0, worst_slice = 0;
    int cut = 0;
    for (int k = 0; k < g.nz; ++k)
      for (int i = 0; i < g.nx; ++i) {
        const double x0 = i * h, z0 = k * h;
        const double e = exact(x0, z0, h);
        const std::size_t c = std::size_t(g.cell(i, k));
        if (e < 1e-9 || e > 1 - 1e-9) continue;
        ++cut;
        worst = std::max(worst, std::abs(cell[c] - e));
        REQUIRE(slices.at[c] >= 0);
        for (int j = 0; j < ns; ++j)
          worst_slice =
              std::max(worst_slice, std::abs(slices.slices[std::size_t(slices.at[c] * ns + j)] -
                                             exact(x0, z0 + j * h / ns, h / ns)));
      }
    // each covered face: how nearly it faces the body, |n_face . n| (the slope's normal is
    // (-1, 3) / sqrt(10), the wall's (-1, 0))
    const double fu = which == 0 ? 1 / std::sqrt(10.0) : 1.0;
    const double fw = which == 0 ? 3 / std::sqrt(10.0) : 0.0;
    double worst_facing = 0;
    int covered = 0;
    // faces (i0..i1-1, k0..k1-1) of one component against the facing they must have
    auto check_facing = [&](const flow::FaceField& F, auto index, int i0, int i1, int k0, int k1,
                            double expected) {
      for (int k = k0; k < k1; ++k)
        for (int i = i0; i < i1; ++i) {
          const std::size_t f = std::size_t(index(i, k));
          if (F.body[f] < 0) continue;
          worst_facing = std::max(worst_facing, std::abs(F.facing[f] - expected));
          ++covered;
        }
    };
    // (the flume box's own faces face its walls, whatever body covers them: left out)
    check_facing(
        u, [&](int i, int k) { return g.uface(i, k); }, 1, g.nx, 0, g.nz, fu);
    check_facing(
        w, [&](int i, int k) { return g.wface(i, k); }, 0, g.nx, 1, g.nz, fw);
    MESSAGE(std::string(which == 0 ? "slope" : "wall")
            << ": " << cut << " cut cells, worst solid fraction " << worst << " off, worst slice "
            << worst_slice << " off; " << covered << " covered faces, worst facing " << worst_facing
            << " off");
    CHECK(covered > 20);
    CHECK(worst_facing < 1e-9);
    CHECK(cut >= 10);
    CHECK(worst < 1e-3);
    CHECK(worst_slice < 1e-3);
  }
}
