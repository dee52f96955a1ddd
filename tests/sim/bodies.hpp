// A box floating in still water (scenes/floating_box.lua), run in process: Archimedes' draft and
// buoyancy of its dilated shape, and the box's heave series (read as `flume validate bodies`
// reads it: app/validate/heave.hpp).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "app/validate/heave.hpp"
#include "probe/probes.hpp"
#include "scene/load.hpp"
#include "sim/solver.hpp"

namespace flume::test {

// The scene's box: a b x h core polygon dilated by r [m].
struct BoxShape {
  double b = 0.2, h = 0.1, r = 2e-3;
  double width() const { return b + 2 * r; }
  double height() const { return h + 2 * r; }
  double area() const { return width() * height() - (4 - kPi) * r * r; }
  // area below z [m] above its dilated bottom (two rounded corners below, z >= r)
  double area_below(double z) const { return width() * z - 2 * (1 - kPi / 4) * r * r; }
  // Archimedes: the draft at which a box of density rho_b floats in water of density rho
  double draft(double rho_b, double rho = 1000) const {
    return (rho_b / rho * area() + 2 * (1 - kPi / 4) * r * r) / width();
  }
};

// The heave decay analysis and its linear-theory reference (the validate case's).
using app::heave_decay;
using app::HeaveDecay;

struct BoxRun {
  Model model;
  State<double> state;
  Solver<double> solver;
  explicit BoxRun(const SceneDesc& d)
      : model(compile(d)), state(make_state<double>(model)), solver(model, state) {
    solver.prime();
  }
  static SceneDesc scene(const std::vector<std::pair<std::string, std::string>>& set) {
    return scene::load_scene(std::string(FLUME_SOURCE_DIR) + "/scenes/floating_box.lua", set);
  }
  void run_until(double t) {
    solver.set_stop(t);
    while (state.t < t - 1e-12) solver.step();
    solver.sense();
  }
  const dem::RigidBody& box() const { return state.world.body(model.body_index("box")); }
  // the water's force on the box [N/m]
  Vec2 force() const { return state.loads[std::size_t(model.body_index("box"))].force; }
  // the still level away from the box [m]: the mean of the scene's two gauges, less `gauge0`
  // (their reading of the compressed still column at t = 0: a gauge measures mass)
  double level(double gauge0) const {
    const double d = model.still_level, hw = kGaugeHalfWidth * model.dx;
    double sum = 0;
    for (const GaugeDef& g : model.desc.gauges) sum += gauge_elevation(state, g.x, hw, d);
    return d + sum / double(model.desc.gauges.size()) - gauge0;
  }
};

// The heave decay `flume validate bodies` runs: the box of density 500 released 10 mm below its
// draft in a 4 m flume (the radiated long waves come back from the end walls after about 2.2
// s), its centroid every 5 ms to 2 s, read by the decay analysis.
struct HeaveSeries {
  std::vector<double> t, z;  // [s], [m]
};
inline HeaveSeries box_heave_series(const std::string& dx, const std::string& scheme = "paper") {
  BoxRun r(BoxRun::scene(
      {{"L", "4.0"}, {"dx", dx}, {"offset", "0.01"}, {"every", "0.005"}, {"scheme", scheme}}));
  HeaveSeries s{{0}, {r.box().position().y()}};
  for (int i = 1; i <= 400; ++i) {
    r.run_until(0.005 * i);
    s.t.push_back(r.state.t);
    s.z.push_back(r.box().position().y());
  }
  return s;
}
inline std::optional<HeaveDecay> box_heave(const std::string& dx,
                                           const std::string& scheme = "paper") {
  const HeaveSeries s = box_heave_series(dx, scheme);
  return heave_decay(s.t, s.z);
}

// Its reference: linear potential theory's free decay of the 0.204 x 0.052 m rectangle in 0.3 m
// of water (Cummins' equation with Black, Mei & Bray's coefficients), read the same way; the
// coarse truncation (20 modes, 0.1 rad/s) is within 0.1 % of the validate case's
inline HeaveDecay box_heave_reference() {
  const BoxShape box;
  app::HeavingRectangle rect{0.5 * box.width(), box.draft(500), 0.3};
  rect.modes = 20;
  const app::DecaySeries d = app::cummins_decay(rect, 500 * box.area(), -0.01, 2.0, 1e-3, 60, 0.1);
  return *heave_decay(d.t, d.z);
}

}  // namespace flume::test
