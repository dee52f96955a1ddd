// Bed friction (couple/friction.hpp): Manning's law on the water column over a bed.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "couple/friction.hpp"

using namespace flume;

namespace {

// A fixed plate whose top face is z = 0, from x = 0 to 2 m.
dem::RigidBody plate() {
  return dem::RigidBody(
      dem::Spheropolygon({Vec2(0, -0.1), Vec2(2, -0.1), Vec2(2, 0), Vec2(0, 0)}, 0), 1000,
      dem::Motion::fixed, "bed");
}

// `layers` rows of points at spacing s over the plate, from x = 0.5 to 1.5 m, all moving at u0.
mpm::Particles<double, 2> sheet(int layers, double s, double u0) {
  mpm::Particles<double, 2> p;
  const int nx = int(1.0 / s);
  p.resize(std::size_t(nx * layers));
  std::size_t q = 0;
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < nx; ++i, ++q) {
      p.x[0][q] = 0.5 + (i + 0.5) * s, p.x[1][q] = (k + 0.5) * s;
      p.v[0][q] = u0, p.v[1][q] = 0;
      p.mass[q] = 1000 * s * s, p.vol0[q] = s * s;
    }
  return p;
}

// The plate as the only body, with Manning's n, and the friction over it: columns `cell` wide,
// points `s` apart.
struct Bed {
  std::vector<dem::RigidBody> bodies{plate()};
  std::vector<couple::ContactParams> params;
  couple::BedFriction<double> f;
  Bed(double n, double cell, double s) {
    couple::ContactParams cp;
    cp.manning = n;
    params.push_back(cp);
    f.configure(0, 2, cell, s, bodies, params);
  }
  long apply(mpm::Particles<double, 2>& p, double dt) { return f.apply(p, dt); }
};

}  // namespace

TEST_CASE("bed friction decelerates a sheet of water as Manning's law says") {
  const double s = 0.005, n = 0.012, u0 = 1.0, dt = 1e-3;
  const int layers = 10;  // 0.05 m of water
  Bed bed(n, 0.01, s);
  mpm::Particles<double, 2> p = sheet(layers, s, u0);
  // du/dt = -k u^2, k = g n^2 / h^(4/3) (tau_b = rho g n^2 u^2 / h^(1/3) on a column rho h):
  // u(t) = u0 / (1 + k u0 t)
  const double h = layers * s, k = kGravity * n * n / std::pow(h, 4.0 / 3);
  const int steps = 500;
  for (int i = 0; i < steps; ++i) bed.apply(p, dt);
  const double t = steps * dt, exact = u0 / (1 + k * u0 * t);
  const std::size_t row = std::size_t(int(1.0 / s)), mid = row / 2;
  MESSAGE("sheet u " << p.v[0][mid] << " m/s after " << t << " s, Manning " << exact);
  CHECK(p.v[0][mid] == doctest::Approx(exact).epsilon(1e-3));  // backward Euler, k u0 dt 3e-4
  CHECK(p.v[0][mid] < 0.995 * u0);                             // it did decelerate
  for (int layer = 1; layer < layers; ++layer)  // the whole column, as the depth-mean law
    CHECK(p.v[0][mid + std::size_t(layer) * row] == doctest::Approx(p.v[0][mid]));
  CHECK(p.v[1][mid] == 0);  // along the bed only
}

TEST_CASE("a film on a slope reaches Manning's normal velocity") {
  // gravity along a 1:20 bed against the friction of a film h = 4 s deep:
  // g S = g n^2 U^2 / h^(4/3)  ->  U = h^(2/3) sqrt(S) / n  (Manning's formula, R = h)
  const double s = 0.004, n = 0.01, S = 0.05, dt = 5e-3;
  Bed bed(n, 0.02, s);
  mpm::Particles<double, 2> p = sheet(4, s, 0.0);
  for (int i = 0; i < 6000; ++i) {  // 30 s: the time scale 1 / (k U) is 3 s
    for (std::size_t q = 0; q < p.size(); ++q) p.v[0][q] += dt * kGravity * S;
    bed.apply(p, dt);
  }
  const double U = std::pow(4 * s, 2.0 / 3) * std::sqrt(S) / n;
  MESSAGE("film velocity " << p.v[0][10] << " m/s, Manning's " << U);
  CHECK(p.v[0][10] == doctest::Approx(U).epsilon(0.01));
}

TEST_CASE("bed friction never reverses the flow, however long the step") {
  Bed rough(1.0, 0.01, 0.005);  // a very rough bed
  mpm::Particles<double, 2> p = sheet(1, 0.005, 2.0);
  CHECK(rough.apply(p, 10.0) == long(p.size()));
  for (std::size_t q = 0; q < p.size(); ++q) {
    CHECK(p.v[0][q] > 0);
    CHECK(p.v[0][q] < 0.01);  // 4.2e-3 m/s: the root of u + dt k u^2 = u0
  }
  // no friction where n = 0
  Bed smooth(0.0, 0.01, 0.005);
  mpm::Particles<double, 2> r = sheet(1, 0.005, 2.0);
  CHECK_FALSE(smooth.f.any());
  CHECK(smooth.apply(r, 1e-3) == 0);
  CHECK(r.v[0][0] == 2.0);
}
