// World: body-body contacts (geometry, forces), resting, bouncing, momentum, determinism.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "dem/test_helpers.hpp"
#include "dem/world.hpp"

using flume::kGravity;
using flume::Vec2;
using flume::dem::Collision;
using flume::dem::CollisionParams;
using flume::dem::Motion;
using flume::dem::RigidBody;
using flume::dem::Spheropolygon;
using flume::dem::World;
using namespace dem_test;

namespace {

constexpr double kR = 0.002;  // [m] sphero-radius of every body here; contact reach 2 kR

// a wide fixed slab whose top face is z = 0
RigidBody slab(Motion motion = Motion::fixed) {
  return RigidBody(Spheropolygon(rect(-1, -0.2, 1, 0), kR), 2000, motion, "slab");
}

// a square standing on a vertex, the lowest vertex at (0, z)
RigidBody diamond(double z, Motion motion = Motion::free, double half = 0.05) {
  return RigidBody(
      Spheropolygon({{0, z}, {half, z + half}, {0, z + 2 * half}, {-half, z + half}}, kR), 2000,
      motion, "diamond");
}

// a 0.2 x 0.1 box centred on x = 0 with its bottom face at z
RigidBody box(double z, Motion motion = Motion::free) {
  return RigidBody(Spheropolygon(rect(-0.1, z, 0.1, z + 0.1), kR), 2000, motion, "box");
}

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// total linear and angular momentum (about the origin) of the free bodies, from the stored state
Vec2 momentum(const World& w) {
  Vec2 p = Vec2::Zero();
  for (const RigidBody& b : w.bodies())
    if (b.is_free()) p += b.mass() * b.velocity();
  return p;
}
double angular_momentum(const World& w) {
  double l = 0;
  for (const RigidBody& b : w.bodies())
    if (b.is_free()) l += b.inertia() * b.omega() + b.mass() * cross(b.position(), b.velocity());
  return l;
}

}  // namespace

TEST_CASE("contact geometry: vertex on face, face on face, notch, vertex on vertex") {
  CollisionParams cp;
  cp.gn = cp.gt = 0;
  const double delta = 1e-3;  // [m] the overlap each case is built with
  const double reach = 2 * kR;

  SUBCASE("a vertex on a face: one contact, the spring force at mid-overlap") {
    World w(cp);
    w.add(slab());
    w.add(diamond(reach - delta));
    w.collide();
    REQUIRE(w.collisions().size() == 1);
    const Collision& c = w.collisions()[0];
    CHECK(c.a == 1);
    CHECK(c.overlap == doctest::Approx(delta).epsilon(1e-12));
    CHECK((c.normal - Vec2(0, 1)).norm() < 1e-15);
    CHECK((c.point - Vec2(0, 0.5 * (reach - delta))).norm() < 1e-15);
    CHECK((c.force - Vec2(0, cp.kn * delta)).norm() < 1e-6);
    CHECK((w.body(1).force() - c.force).norm() < 1e-12);
    CHECK((w.body(0).force() + c.force).norm() < 1e-12);
    CHECK(w.contact_energy() == doctest::Approx(0.5 * cp.kn * delta * delta));
  }
  SUBCASE("a face on a face: its two end vertices") {
    World w(cp);
    w.add(slab());
    w.add(box(reach - delta));
    w.collide();
    REQUIRE(w.collisions().size() == 2);
    for (const Collision& c : w.collisions()) {
      CHECK(c.overlap == doctest::Approx(delta).epsilon(1e-12));
      CHECK(std::abs(std::abs(c.point.x()) - 0.1) < 1e-15);
    }
    CHECK(w.body(1).force().y() == doctest::Approx(2 * cp.kn * delta).epsilon(1e-12));
    CHECK(std::abs(w.body(1).torque()) < 1e-12);
  }
  SUBCASE("a vertex in a concave corner touches both walls") {
    World w(cp);
    w.add(RigidBody(Spheropolygon(l_shape(0.5), kR), 2000, Motion::fixed));
    const double d = reach - delta;  // from each wall of the corner at (0.5, 0.5)
    w.add(RigidBody(Spheropolygon({{0.5 + d, 0.5 + d}, {0.6, 0.55}, {0.55, 0.6}}, kR), 2000,
                    Motion::free));
    w.collide();
    REQUIRE(w.collisions().size() == 2);
    Vec2 f = w.body(1).force();
    CHECK(f.x() == doctest::Approx(cp.kn * delta).epsilon(1e-9));
    CHECK(f.y() == doctest::Approx(cp.kn * delta).epsilon(1e-9));
  }
  SUBCASE("a vertex on a vertex is seen from both bodies") {
    World w(cp);
    w.add(RigidBody(Spheropolygon({{0, -0.1}, {0.05, -0.05}, {0, 0}, {-0.05, -0.05}}, kR), 2000,
                    Motion::fixed));
    w.add(diamond(reach - delta));
    w.collide();
    REQUIRE(w.collisions().size() == 2);
    CHECK(w.collisions()[0].a != w.collisions()[1].a);
    CHECK(w.body(1).force().y() == doctest::Approx(2 * cp.kn * delta).epsilon(1e-9));
  }
  SUBCASE("a vertex through the other core is pushed out the nearest way") {
    World w(cp);
    w.add(slab());
    w.add(box(-0.01));  // bottom face 1 cm inside the slab
    w.collide();
    REQUIRE(w.collisions().size() == 2);
    for (const Collision& c : w.collisions()) {
      CHECK((c.normal - Vec2(0, 1)).norm() < 1e-15);
      CHECK(c.overlap == doctest::Approx(reach + 0.01));
    }
  }
  SUBCASE("no contact out of reach, none between bodies that cannot move") {
    World w(cp);
    w.add(slab());
    w.add(box(reach + 1e-9));
    w.add(box(-0.05, Motion::kinematic));  // overlaps the fixed slab: not a pair
    w.add(box(3.0));                       // far: the broad phase drops it
    w.collide();
    CHECK(w.collisions().empty());
    CHECK(w.body(2).force().isZero());
  }
}

TEST_CASE("contact forces: dashpot on the approach, never pulling, Coulomb-limited friction") {
  CollisionParams cp;
  cp.kn = 1e6;
  cp.gn = 2e3;
  cp.gt = 1e5;  // so the Coulomb limit binds
  cp.mu = 0.4;
  const double delta = 1e-3;
  World w(cp);
  w.add(slab());
  w.add(box(2 * kR - delta));

  // sliding in +x while approaching at 0.1 m/s
  w.body(1).set_velocity(Vec2(0.5, -0.1), 0);
  w.collide();
  double fn = cp.kn * delta + cp.gn * 0.1;
  for (const Collision& c : w.collisions()) {
    CHECK(c.force.y() == doctest::Approx(fn).epsilon(1e-12));
    CHECK(c.force.x() == doctest::Approx(-cp.mu * fn).epsilon(1e-12));
  }
  // equal and opposite: no net force or torque (about the origin) on the pair
  Vec2 net = w.body(0).force() + w.body(1).force();
  double torque = w.body(0).torque() + cross(w.body(0).position(), w.body(0).force()) +
                  w.body(1).torque() + cross(w.body(1).position(), w.body(1).force());
  CHECK(net.norm() < 1e-9);
  CHECK(std::abs(torque) < 1e-9);

  // separating fast: the dashpot would pull, the contact gives nothing
  w.clear_forces();
  w.body(1).set_velocity(Vec2(0, 10), 0);
  w.collide();
  CHECK(w.collisions().size() == 2);
  CHECK(w.body(1).force().isZero());

  // a kinematic body's velocity enters the dashpot the same way
  World k(cp);
  k.add(slab(Motion::kinematic));
  k.add(box(2 * kR - delta));
  k.body(0).set_velocity(Vec2(0, 0.1), 0);
  k.collide();
  CHECK(k.body(1).force().y() == doctest::Approx(2 * (cp.kn * delta + cp.gn * 0.1)));
}

TEST_CASE("a box dropped on a fixed slab comes to rest with each of its two contacts at m g / 2k") {
  CollisionParams cp;
  cp.kn = 1e6;
  cp.gn = 3e3;  // about 0.35 of critical for the two springs in parallel
  cp.gt = 1e3;
  World w(cp);
  w.add(slab());
  int b = w.add(box(2 * kR + 0.01));  // 1 cm above touching
  const double dt = 0.2 * w.stable_dt();
  for (double t = 0; t < 1.5; t += dt) w.step(dt);
  w.clear_forces();
  w.collide();
  const double m = w.body(b).mass();
  const double rest = m * kGravity / (2 * cp.kn);
  REQUIRE(w.collisions().size() == 2);
  for (const Collision& c : w.collisions()) CHECK(c.overlap == doctest::Approx(rest).epsilon(1e-6));
  // the geometry says the same: the gap between the cores
  double gap = w.body(b).posed().vertices()[0].y() - 0.0;
  CHECK(2 * kR - gap == doctest::Approx(rest).epsilon(1e-6));
  CHECK(w.body(b).synced_velocity(w.gravity()).norm() < 1e-6);
  // the slab carries the weight: a force sensor on it reads -m g
  CHECK(w.body(0).force().y() == doctest::Approx(-m * kGravity).epsilon(1e-6));
}

TEST_CASE("an undamped bounce conserves energy to O((w dt)^2)") {
  // A tilted box falls corner first onto the slab, rocks onto its other corner, and leaves.
  // Leapfrog conserves a shadow energy that differs from E by O((w dt)^2) of the energy in the
  // contact, w the contact frequency; stable_dt() is 1/w for the stiffest contact of the box
  // (undamped), so the error against the impact energy m g h must stay below (dt/stable_dt)^2,
  // and fall ~4x when the step halves.
  double omega_dt2 = 0;  // (dt / stable_dt)^2 at the larger step
  auto run = [&](double dt, double* rebound) {
    CollisionParams cp;
    cp.kn = 1e6;
    cp.gn = cp.gt = 0;
    World w(cp);
    w.add(slab());
    int b = w.add(box(0));
    const double h = 0.05;
    w.body(b).set_pose(Vec2(0, 0.12 + h), 0.3);
    w.clear_forces();
    w.collide();
    const double e0 = w.kinetic_energy() + w.potential_energy() + w.contact_energy();
    if (omega_dt2 == 0) omega_dt2 = std::pow(dt / w.stable_dt(), 2);
    const double mgh = w.body(b).mass() * kGravity * h;
    double worst = 0, peak = 0;
    bool touched = false;
    for (int k = 0; k * dt < 0.4; ++k) {
      w.integrate(dt);
      w.clear_forces();
      w.collide();
      touched = touched || !w.collisions().empty();
      double e = w.kinetic_energy() + w.potential_energy() + w.contact_energy();
      worst = std::max(worst, std::abs(e - e0));
      if (touched && w.collisions().empty()) peak = std::max(peak, w.body(b).velocity().y());
    }
    CHECK(touched);
    *rebound = peak;
    return worst / mgh;
  };
  double up1 = 0, up2 = 0;
  double e1 = run(2e-5, &up1), e2 = run(1e-5, &up2);
  INFO("relative energy error " << e1 << " at dt 2e-5, " << e2 << " at 1e-5; (w dt)^2 "
                                << omega_dt2);
  CHECK(e1 < omega_dt2);
  CHECK(e1 / e2 > 3.0);
  CHECK(up1 > 0.05);  // it did bounce back up
}

TEST_CASE("contacts conserve linear and angular momentum, with damping and friction") {
  CollisionParams cp;
  cp.kn = 1e5;
  cp.gn = 200;
  cp.gt = 500;
  cp.mu = 0.3;
  World w(cp, Vec2(0, 0));  // no gravity
  int a = w.add(box(-0.05));
  w.body(a).set_velocity(Vec2(1.0, 0.1), 3.0);
  int b = w.add(RigidBody(Spheropolygon({{0.25, -0.02}, {0.4, 0.0}, {0.3, 0.12}}, kR), 1000,
                          Motion::free, "wedge"));
  w.body(b).set_velocity(Vec2(-0.2, 0), -1.0);
  const Vec2 p0 = momentum(w);
  const double l0 = angular_momentum(w);
  int touched = 0;
  const double dt = 0.1 * w.stable_dt();
  for (int k = 0; k * dt < 0.5; ++k) {
    w.step(dt);
    touched += !w.collisions().empty();
  }
  CHECK(touched > 10);
  CHECK(std::abs(w.body(a).omega() - 3.0) > 0.1);  // the contact changed the spins
  CHECK((momentum(w) - p0).norm() < 1e-12 * p0.norm());
  CHECK(std::abs(angular_momentum(w) - l0) < 1e-12 * (std::abs(l0) + w.body(a).inertia() * 3));
}

TEST_CASE("stable time step: sqrt(m_eff / k_n), shorter with two free bodies") {
  CollisionParams cp;
  cp.gn = 0;
  World w(cp);
  w.add(slab());
  CHECK(std::isinf(w.stable_dt()));
  int b = w.add(box(0.5));
  const RigidBody& body = w.body(b);
  double rr = body.posed().bounding_radius();
  double m_eff = 1 / (1 / body.mass() + rr * rr / body.inertia());
  CHECK(w.stable_dt() == doctest::Approx(std::sqrt(m_eff / cp.kn)).epsilon(1e-14));
  double one = w.stable_dt();
  w.add(box(2.0));
  CHECK(w.stable_dt() == doctest::Approx(one / std::sqrt(2.0)).epsilon(1e-14));
  // a dashpot shortens it
  CollisionParams damped = cp;
  damped.gn = 1e3;
  World d(damped);
  d.add(box(0.5));
  CHECK(d.stable_dt() < one);
  CHECK_THROWS_AS(World(CollisionParams{0.0, 0, 0, 0}), flume::InputError);
  CHECK_THROWS_AS(World(CollisionParams{1e6, -1, 0, 0}), flume::InputError);
  CHECK_THROWS_AS(w.integrate(0.0), flume::Error);
}

TEST_CASE("determinism: two identical runs give identical bits") {
  auto run = []() {
    World w;
    w.add(slab());
    // a kinematic paddle pushing from the left, and a heap of free bodies falling in
    int paddle = w.add(
        RigidBody(Spheropolygon(rect(-0.6, 0, -0.55, 0.4), kR), 2000, Motion::kinematic, "paddle"));
    std::mt19937_64 rng(42);
    for (int i = 0; i < 5; ++i) {
      auto p = random_star(rng, 5 + i);
      for (Vec2& v : p) v = 0.05 * v + Vec2(-0.3 + 0.12 * i, 0.08 + 0.06 * (i % 2));
      w.add(RigidBody(Spheropolygon(p, kR), 2000, Motion::free));
    }
    const double dt = 0.2 * w.stable_dt();
    std::size_t contacts = 0;
    for (int k = 0; k < 3000; ++k) {
      double t = k * dt;
      w.body(paddle).set_pose(w.body(paddle).shape().centroid() + Vec2(0.2 * t, 0), 0);
      w.body(paddle).set_velocity(Vec2(0.2, 0), 0);
      w.step(dt);
      contacts += w.collisions().size();
    }
    std::vector<double> state;
    for (const RigidBody& b : w.bodies())
      state.insert(state.end(),
                   {b.position().x(), b.position().y(), b.angle(), b.velocity().x(),
                    b.velocity().y(), b.omega(), b.force().x(), b.force().y(), b.torque()});
    state.push_back(static_cast<double>(contacts));
    return state;
  };
  auto s1 = run(), s2 = run();
  REQUIRE(s1.size() == s2.size());
  CHECK(std::memcmp(s1.data(), s2.data(), s1.size() * sizeof(double)) == 0);
  CHECK(s1.back() > 100);  // the bodies did meet
}
