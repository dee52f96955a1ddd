// P2G then G2P conserves mass and linear momentum to round-off: a free-flying block of water
// without gravity, far from every wall, with random velocities and a random pressure field.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "mpm/engine.hpp"
#include "mpm/kernel.hpp"

using namespace flume;
using namespace flume::mpm;

namespace {

template <class T>
Engine<T> make_block(ShapeKind shape, TransferKind transfer, bool viscous, unsigned seed,
                     ContactSpread spread = ContactSpread::surface) {
  EngineConfig cfg;
  cfg.contact_spread = spread;
  cfg.h = 0.01;
  cfg.origin = Vec2(-0.04, -0.04);
  cfg.blocks = {8, 8};  // 64 x 64 nodes: 0.64 m square
  cfg.shape = shape;
  cfg.transfer = transfer;
  cfg.flip = 0.95;
  cfg.gravity = Vec2(0, 0);
  cfg.walls = {-10, 10, -10, 10, false};  // far away: no wall acts
  cfg.viscosity = viscous ? 1e-3 : 0;
  cfg.sound_speed = 20;
  Particles<T, 2> p;
  p.has_affine = transfer == TransferKind::apic;
  p.has_tau = viscous;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n1 = 40;  // 20 cells with 2 x 2 points
  p.resize(std::size_t(n1 * n1));
  const double s = cfg.h / 2;
  for (int a = 0; a < n1; ++a)
    for (int b = 0; b < n1; ++b) {
      const std::size_t i = std::size_t(a * n1 + b);
      p.x[0][i] = T(0.2 + (a + 0.5) * s);
      p.x[1][i] = T(0.2 + (b + 0.5) * s);
      p.v[0][i] = T(0.5 * u(rng));
      p.v[1][i] = T(0.5 * u(rng));
      p.mass[i] = T(1000 * s * s);
      p.vol0[i] = T(s * s);
      p.dJ[i] = T(0.01 * u(rng));
      if (p.has_affine)
        for (int c = 0; c < 4; ++c) p.C[std::size_t(c)][i] = T(u(rng));
    }
  Engine<T> e;
  e.configure(cfg, std::move(p));
  for (std::size_t i = 0; i < e.points().size(); ++i)
    e.points().pressure[i] = e.pressure_of(e.points().dJ[i]);
  return e;
}

template <class T>
std::array<double, 3> totals(const Engine<T>& e) {
  const auto& p = e.points();
  double m = 0, px = 0, pz = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    m += double(p.mass[i]);
    px += double(p.mass[i]) * double(p.v[0][i]);
    pz += double(p.mass[i]) * double(p.v[1][i]);
  }
  return {m, px, pz};
}

template <class T>
void check_conservation(ShapeKind shape, TransferKind transfer, bool viscous) {
  Engine<T> e = make_block<T>(shape, transfer, viscous, 7);
  const auto before = totals(e);
  const double dt = 1e-4;
  double grid_mass = 0, grid_px = 0;
  for (int step = 0; step < 20; ++step) {
    e.bin();
    e.p2g(dt);
    if (step == 0) {
      // the grid holds exactly the points' mass and momentum after P2G
      const auto& g = e.grid();
      for (int id : g.active())
        for (int n = 0; n < BlockGrid<T, 2>::kBlockNodes; ++n) {
          grid_mass += double(g.field(g.slot(id), 0)[n]);
          grid_px += double(g.field(g.slot(id), 1)[n]);
        }
    }
    e.grid_update(dt);
    e.g2p(dt);
  }
  const auto after = totals(e);
  const double tol = std::is_same_v<T, float> ? 2e-5 : 1e-12;
  const double pscale = before[0] * 0.5;  // mass times the velocity scale
  MESSAGE("mass " << before[0] << " -> " << after[0] << ", momentum x " << before[1] << " -> "
                  << after[1] << ", z " << before[2] << " -> " << after[2]);
  CHECK(std::abs(grid_mass - before[0]) < tol * before[0]);
  CHECK(std::abs(grid_px - before[1]) < tol * pscale);
  CHECK(std::abs(after[0] - before[0]) < tol * before[0]);
  CHECK(std::abs(after[1] - before[1]) < tol * pscale);
  CHECK(std::abs(after[2] - before[2]) < tol * pscale);
}

}  // namespace

TEST_CASE("P2G/G2P conserve mass and momentum: paper scheme (GIMP + FLIP), f64") {
  check_conservation<double>(ShapeKind::gimp, TransferKind::flip, true);
}
TEST_CASE("P2G/G2P conserve mass and momentum: quadratic FLIP and cubic FLIP, f64") {
  check_conservation<double>(ShapeKind::quadratic, TransferKind::flip, false);
  check_conservation<double>(ShapeKind::cubic, TransferKind::flip, true);
}
TEST_CASE("P2G/G2P conserve mass and momentum: APIC/MLS quadratic and cubic, f64") {
  check_conservation<double>(ShapeKind::quadratic, TransferKind::apic, true);
  check_conservation<double>(ShapeKind::cubic, TransferKind::apic, false);
}
TEST_CASE("P2G/G2P conserve mass and momentum in f32 to f32 round-off") {
  check_conservation<float>(ShapeKind::gimp, TransferKind::flip, false);
  check_conservation<float>(ShapeKind::quadratic, TransferKind::apic, false);
}

TEST_CASE("APIC with GIMP is refused: MLS needs a constant D_p") {
  EngineConfig cfg;
  cfg.blocks = {4, 4};
  cfg.shape = ShapeKind::gimp;
  cfg.transfer = TransferKind::apic;
  Engine<double> e;
  CHECK_THROWS(e.configure(cfg, Particles<double, 2>{}));
}

TEST_CASE("a rigid translation is carried exactly by PIC and APIC") {
  // uniform velocity, no stress, no gravity: every point keeps its velocity and moves v dt
  for (auto transfer : {TransferKind::flip, TransferKind::apic}) {
    Engine<double> e = make_block<double>(ShapeKind::quadratic, transfer, false, 3);
    auto& p = e.points();
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.v[0][i] = 0.3;
      p.v[1][i] = -0.2;
      p.dJ[i] = 0;
      p.pressure[i] = 0;
      if (p.has_affine)
        for (int c = 0; c < 4; ++c) p.C[std::size_t(c)][i] = 0;
    }
    const double x0 = p.x[0][5], z0 = p.x[1][5];
    const double dt = 1e-3;
    e.bin();
    e.p2g(dt);
    e.grid_update(dt);
    e.g2p(dt);
    double worst = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      worst = std::max(worst, std::abs(p.v[0][i] - 0.3) + std::abs(p.v[1][i] + 0.2));
    CHECK(worst < 1e-12);
    CHECK(p.x[0][5] == doctest::Approx(x0 + 0.3 * dt).epsilon(1e-12));
    CHECK(p.x[1][5] == doctest::Approx(z0 - 0.2 * dt).epsilon(1e-12));
  }
}

TEST_CASE(
    "contact forces reach the grid whole under either spread, the surface one nearer the wall") {
  // the block's right column of points pressed by a wall 2 mm beyond their edge: the paper's
  // shape-function spread and flume's surface spread each put exactly the points' forces on the
  // grid (times dt for APIC's momentum field), the surface one with its centroid nearer the wall
  const double dt = 1e-4, s = 0.005;
  const int n1 = 40;
  struct Variant {
    ShapeKind shape;
    TransferKind transfer;
  };
  for (const Variant& var : {Variant{ShapeKind::gimp, TransferKind::flip},
                             Variant{ShapeKind::quadratic, TransferKind::apic}}) {
    const bool apic = var.transfer == TransferKind::apic;
    const int f = apic ? kernel::kPx : kernel::kFx;
    double centroid[2] = {0, 0};
    for (const ContactSpread spread : {ContactSpread::shape, ContactSpread::surface}) {
      Engine<double> e = make_block<double>(var.shape, var.transfer, false, 5, spread);
      e.bin();
      e.p2g(dt);
      const auto& g = e.grid();
      std::vector<double> before;
      for (int i = 0; i < 64; ++i)
        for (int k = 0; k < 64; ++k) {
          const long n = g.node_index(i, k);
          before.push_back(n < 0 ? 0.0 : g.at(n, f));
        }
      std::vector<PointForce> forces;
      double total = 0;
      for (int b = 0; b < n1; ++b) {
        const std::uint32_t i = std::uint32_t((n1 - 1) * n1 + b);
        const double x = e.points().x[0][i], z = e.points().x[1][i];
        forces.push_back({i, -2.0, 0.5, x + 0.5 * s + 0.002, z});
        total += -2.0;
      }
      e.add_point_forces(forces, dt);
      double sum = 0, moment = 0;
      std::size_t j = 0;
      for (int i = 0; i < 64; ++i)
        for (int k = 0; k < 64; ++k, ++j) {
          const long n = g.node_index(i, k);
          const double d = (n < 0 ? 0.0 : g.at(n, f)) - before[j];
          sum += d;
          moment += d * (-0.04 + 0.01 * i);
        }
      const double scale = apic ? dt : 1.0;
      CAPTURE(int(spread));
      CHECK(sum == doctest::Approx(total * scale).epsilon(1e-12));
      centroid[spread == ContactSpread::surface ? 1 : 0] = moment / sum;
    }
    MESSAGE("force centroid x: shape " << centroid[0] << " m, surface " << centroid[1]
                                       << " m (wall at " << 0.2 + n1 * s + 0.002 << " m)");
    CHECK(centroid[1] > centroid[0] + 1e-4);
  }
}
