// A coarse flat-flume check for every CI run: the Goring piston and the exact (fully nonlinear)
// flux piston make the solitary wave they are programmed for, and it travels at its celerity
// (full case: flume validate flat).
#include <doctest/doctest.h>

#include <cmath>

#include "choices.hpp"
#include "probe/probes.hpp"
#include "scene/load.hpp"
#include "sim/solver.hpp"
#include "wave/exact_solitary.hpp"
#include "wave/simpson.hpp"
#include "wave/solitary.hpp"

using namespace flume;
using flume::test::simpson;

namespace {

struct Crests {
  double eta[2];  // [m] crest at x = 2.5 and 5 m
  double c;       // [m/s] crest speed between them
};

Crests run_flat(const std::string& theory, const std::string& incident = "piston",
                const std::string& ppc = "4", const std::string& sound_speed = "0") {
  const double d = 0.2, dx = 0.02;
  SceneDesc desc = scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/flat_flume.lua",
                                     {{"dx", "0.02"},
                                      {"length", "7"},
                                      {"until_t", "4.5"},
                                      {"theory", theory},
                                      {"incident", incident},
                                      {"ppc", ppc},
                                      {"sound_speed", sound_speed}});
  // the bounds below were measured with flume's choices; the paper's own lose more of the
  // paddle's wave in generation at this resolution (exact paddle: -6.8 % and -8.3 % of H)
  test::use_flume_choices(desc);
  const Model m = compile(desc);
  State<double> s = make_state<double>(m);
  Solver<double> solver(m, s);
  // crest passage at gauges x = 2.5 and 5.0 m from the column-mass surface elevation
  const double xs[2] = {2.5, 5.0};
  double best[2] = {-1, -1}, t_best[2] = {0, 0};
  for (double t = 0.02; t <= 4.5 + 1e-9; t += 0.01) {
    solver.set_stop(t);
    while (s.t < t - 1e-12) solver.step();
    for (int g = 0; g < 2; ++g) {
      const double eta = gauge_elevation(s, xs[g], kGaugeHalfWidth * dx, d);
      if (eta > best[g]) best[g] = eta, t_best[g] = s.t;
    }
  }
  CHECK(s.leaks == 0);
  MESSAGE(theory << " " << incident << ": crest " << best[0] << " m at x = 2.5, " << best[1]
                 << " m at x = 5, " << s.mpm.points().size() << " points, dx = " << dx);
  return {{best[0], best[1]}, (xs[1] - xs[0]) / (t_best[1] - t_best[0])};
}

}  // namespace

TEST_CASE("flat flume (coarse): crest height and celerity of the generated wave") {
  const double d = 0.2, H = 0.1;
  const double c3 = wave::SolitaryWave(H, d).celerity(wave::Order::third);
  SUBCASE("Goring's paddle (KdV pulse): it reshapes and sinks") {
    const Crests r = run_flat("goring");
    MESSAGE("celerity " << r.c << " m/s vs third order " << c3 << " (" << 100 * (r.c - c3) / c3
                        << " %)");
    // bounds for 10 cells over the depth (measured: -4.4 % and -6.8 %, celerity -1.6 %); the
    // paper's resolution is judged by flume validate flat
    CHECK(std::abs(r.eta[0] - H) / H < 0.06);
    CHECK(std::abs(r.eta[1] - H) / H < 0.12);
    CHECK(std::abs(r.c - c3) / c3 < 0.04);
  }
  SUBCASE("the exact paddle: the Euler solitary wave, kept") {
    const Crests r = run_flat("exact");
    const double c = wave::ExactSolitaryWave(H, d).celerity();
    MESSAGE("celerity " << r.c << " m/s vs exact " << c << " (" << 100 * (r.c - c) / c << " %)");
    // measured at 10 cells over the depth: -4.4 % and -5.4 %, celerity -0.8 %: the loss is
    // the coarse grid's, made at once, not a pulse reshaping on the way
    CHECK(std::abs(r.eta[0] - H) / H < 0.06);
    CHECK(std::abs(r.eta[1] - H) / H < 0.06);
    CHECK(std::abs(r.eta[1] - r.eta[0]) / H < 0.015);
    CHECK(std::abs(r.c - c) / c < 0.015);
  }
  SUBCASE("the exact wave placed in the water: propagation alone") {
    const Crests r = run_flat("exact", "wave");
    const double c = wave::ExactSolitaryWave(H, d).celerity();
    MESSAGE("celerity " << r.c << " m/s vs exact " << c << " (" << 100 * (r.c - c) / c << " %)");
    // measured at 10 cells over the depth: -0.7 % and -3.4 %, celerity +0.55 % (the largest
    // sample of a gauge jitters by 1-2 % of H at this resolution); the paddle runs lose their
    // 4.4-5.4 % in generation
    CHECK(std::abs(r.eta[0] - H) / H < 0.04);
    CHECK(std::abs(r.eta[1] - H) / H < 0.04);
    CHECK(std::abs(r.c - c) / c < 0.01);
  }
}

TEST_CASE("flat flume (coarse): 9 points per cell keep the placed wave's height") {
  // With 2 x 2 points per cell a wave loses 0.3-0.7 % of H per metre, at dx = 0.02 and
  // 0.01 m; with 3 x 3 it keeps its height (flume validate flat). Cs = 17 m/s is ten
  // times the crest's celerity, as validate's judged run.
  const double H = 0.1;
  const Crests r4 = run_flat("exact", "wave", "4", "17");
  const Crests r9 = run_flat("exact", "wave", "9", "17");
  const double c = wave::ExactSolitaryWave(H, 0.2).celerity();
  MESSAGE("change from 2.5 to 5 m: " << 100 * (r4.eta[1] - r4.eta[0]) / H << " % H (4 points), "
                                     << 100 * (r9.eta[1] - r9.eta[0]) / H << " % H (9 points); "
                                     << "celerity " << 100 * (r9.c - c) / c << " % (9 points)");
  // measured: -0.84 % H with 4 points, +0.55 % H with 9 (the largest sample of one gauge,
  // which jitters by up to 1 % of H here); crests 0.1003 and 0.1008 m with 9
  CHECK((r9.eta[1] - r9.eta[0]) / H > -0.005);
  CHECK(r9.eta[1] - r9.eta[0] > r4.eta[1] - r4.eta[0]);
  CHECK(std::abs(r9.eta[0] - H) / H < 0.02);
  CHECK(std::abs(r9.eta[1] - H) / H < 0.02);
  CHECK(std::abs(r9.c - c) / c < 0.01);  // measured -0.13 % (crest times 0.01 s apart)
}

TEST_CASE("a wave placed in the water starts with the theory's volume and momentum") {
  const double d = 0.2, rho = 1000, L = 4;
  struct Start {
    double volume = 0;    // [m^2] sum of the points' current volumes (their lattice areas)
    double momentum = 0;  // [kg m/s per m]
    double crest = 0;     // [m] where the scene put the crest
  };
  auto start_of = [&](const std::string& incident, const std::string& theory,
                      const std::string& height) {
    SceneDesc desc = scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/flat_flume.lua",
                                       {{"dx", "0.01"},
                                        {"H", height},
                                        {"length", "4"},
                                        {"until_t", "1"},
                                        {"incident", incident},
                                        {"theory", theory}});
    const Model m = compile(desc);
    const State<double> st = make_state<double>(m);
    Start r;
    const auto& p = st.mpm.points();
    for (std::size_t i = 0; i < p.size(); ++i) {
      r.volume += p.vol0[i] * (1 + p.dJ[i]);
      r.momentum += p.mass[i] * p.v[0][i];
    }
    if (!m.initial_waves.empty()) r.crest = m.initial_waves.front().crest;
    return r;
  };
  // the still-water run has the piston: its plate takes no water from x >= 0, so the two
  // lattices differ only by the wave; its water is at rest
  const Start still = start_of("piston", "goring", "0.1");
  CHECK(still.momentum == 0.0);
  SUBCASE("exact, H/d = 0.5") {
    const double H = 0.1;
    const Start s = start_of("wave", "exact", "0.1");
    const wave::ExactSolitaryWave w(H, d);
    // the part of the wave inside the flume (its tails beyond 0 and L are below 1e-3 H)
    const double inside = simpson([&](double x) { return w.eta(x - s.crest); }, 0, L, 4000);
    MESSAGE("wave volume " << s.volume - still.volume << " m^2 vs " << inside << " inside ("
                           << w.volume() << " in all), momentum " << s.momentum
                           << " kg m/s per m vs rho c V = " << rho * w.celerity() * w.volume());
    CHECK((s.volume - still.volume) == doctest::Approx(inside).epsilon(1e-4));
    CHECK(inside == doctest::Approx(w.volume()).epsilon(0.002));
    // Goring's identity integrated over the wave: the momentum is rho c V
    CHECK(s.momentum == doctest::Approx(rho * w.celerity() * w.volume()).epsilon(0.01));
  }
  SUBCASE("third order, H/d = 0.2, where the series holds") {
    // (at 0.5 its u is past its range: the momentum it carries is 3 % short of rho c V)
    const double H = 0.04;
    const Start s = start_of("wave", "third", "0.04");
    const wave::SolitaryWave w(H, d);
    const double inside =
        simpson([&](double x) { return w.eta(x - s.crest, wave::Order::third); }, 0, L, 4000);
    const double c = w.celerity(wave::Order::third), vol = w.volume(wave::Order::third);
    MESSAGE("third order: volume " << s.volume - still.volume << " m^2 vs " << inside
                                   << " inside, momentum " << s.momentum
                                   << " vs rho c V = " << rho * c * vol);
    CHECK((s.volume - still.volume) == doctest::Approx(inside).epsilon(1e-4));
    CHECK(s.momentum == doctest::Approx(rho * c * vol).epsilon(0.02));
  }
}

TEST_CASE("a wave placed in the water: its crest must lie in the flume") {
  try {
    SceneDesc desc = scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/flat_flume.lua",
                                       {{"length", "1"}, {"incident", "wave"}});
    (void)compile(desc);
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CAPTURE(msg);
    CHECK(msg.find("flat_flume.lua:") != std::string::npos);
    CHECK(msg.find("water.crest: expected a position inside the flume [0, 1], got 1.73") !=
          std::string::npos);
  }
}
