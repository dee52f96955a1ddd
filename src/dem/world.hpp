// The SDEM world: bodies, the contacts between them, and the step of the free bodies.
//
// Contact between two spheropolygons follows Alonso-Marroquin (2008, EPL 83:14001) and
// Galindo-Torres et al. (2012): it is measured between vertices of one core polygon and edges of
// the other. A vertex q of body A touches body B where its distance d to a feature of B's core is
// below the sum of the sphero-radii; the overlap is delta = r_A + r_B - d. The features
// (PosedShape::each_contact_feature) are B's edges, each by its distance to q as a segment, as in
// Alonso-Marroquin's sum over vertex-edge pairs, with one change: where q's nearest point on two
// edges is their shared convex vertex, that vertex counts once instead of twice. So a vertex on a
// face is one contact, a vertex in a concave corner touches both walls, a face lying on a face
// touches at its two end vertices (each its own spring: the rest overlap under a weight W is
// W / (2 k_n)), and a vertex against a vertex is seen from both bodies. The distances are
// continuous as bodies slide (an edge hands over to its convex vertex at the same distance), so
// the elastic part is conservative: its energy is sum 1/2 k_n delta^2.
// A vertex that has gone through B's core polygon (overlap beyond the sphero-radii, a failure of
// the time step) gets one contact against the nearest point of the boundary, pushing it out.
//
// Each contact is a linear spring-dashpot normal force and a viscous tangential force limited by
// Coulomb friction (the paper's form, Eqs. 28-29, with a Coulomb cap):
//     F_n = max(0, k_n delta - g_n v_n) n,   F_t = -g_t v_t, |F_t| <= mu |F_n|,
// v the velocity of A relative to B at the contact point (midway through the overlap), n pointing
// from B to A. A receives F and B receives -F at the same point, so linear and angular momentum are
// conserved by the contacts. Pairs of two non-free bodies are skipped; the broad phase is the
// bounding circles of the dilated shapes, over pairs in index order (a handful of bodies; a sweep
// would be the next step for many). Everything runs in a fixed order on one thread, so the same
// inputs give the same results bit for bit.
#pragma once

#include <span>
#include <vector>

#include "core/vec.hpp"
#include "dem/rigid_body.hpp"

namespace flume::dem {

// Body-body contact constants, per metre of out-of-plane width.
struct CollisionParams {
  double kn = 1e6;  // [N/m^2] normal stiffness: force per metre of width per metre of overlap
  double gn = 1e3;  // [N s/m^2] normal dashpot (about 10 % of critical for 20 kg/m bodies)
  double gt = 1e3;  // [N s/m^2] tangential dashpot on the sliding velocity
  double mu = 0.5;  // [-] Coulomb limit on the tangential force; 0 = frictionless
};

// One contact of the last collide(): a vertex of body `a` against body `b`.
struct Collision {
  int a = 0, b = 0;    // body indices; the vertex belongs to a
  Vec2 point{0, 0};    // [m] where the force acts: midway through the overlap
  Vec2 normal{0, 1};   // [-] unit normal from b towards a
  double overlap = 0;  // [m] delta = r_a + r_b - distance
  Vec2 force{0, 0};    // [N/m] force on a (b receives the opposite)
};

class World {
 public:
  // Throws flume::InputError for a non-positive stiffness or a negative dashpot or friction.
  explicit World(CollisionParams params = {}, Vec2 gravity = Vec2(0, -kGravity));

  // Adds a body and returns its index (bodies keep their index for the life of the world).
  int add(RigidBody body);
  int size() const { return static_cast<int>(bodies_.size()); }
  RigidBody& body(int i) { return bodies_[i]; }
  const RigidBody& body(int i) const { return bodies_[i]; }
  std::span<RigidBody> bodies() { return bodies_; }
  std::span<const RigidBody> bodies() const { return bodies_; }
  const CollisionParams& params() const { return params_; }
  const Vec2& gravity() const { return gravity_; }  // [m/s^2]

  // The body phase of a time step: clear_forces(), collide(), then whatever else acts on the
  // bodies (the MPM coupling adds its forces here), then integrate(dt).
  void clear_forces();
  void collide();             // body-body contact forces into the accumulators
  void integrate(double dt);  // free bodies, dt [s] > 0
  void step(double dt) {
    clear_forces();
    collide();
    integrate(dt);
  }

  // The body-body collisions found by the last collide().
  std::span<const Collision> collisions() const { return collisions_; }

  // Time step for the body contacts [s]: sqrt(m / k_n) (paper Eq. 30's form, the caller applies
  // its safety factor), m the smallest effective mass of a free body at a contact point on its
  // bounding circle, 1 / (1/m + R^2/I), halved when two free bodies can meet, and shortened by
  // the dashpot: * (sqrt(1 + zeta^2) - zeta), zeta = g_n / (2 sqrt(k_n m)). The leapfrog limit
  // for one undamped contact is 2 sqrt(m/k); this leaves room for a few contacts at once.
  // Infinity when no body is free.
  double stable_dt() const;

  // Energies per metre of width [J/m], for checks: kinetic energy of the free bodies at the
  // current time level (valid after collide(), before integrate()), their potential in gravity
  // (-m g . x), and the elastic energy of the last collide's contacts (sum 1/2 k_n delta^2).
  double kinetic_energy() const;
  double potential_energy() const;
  double contact_energy() const;

  // Restart files: every body's state in index order (RigidBody::save); the contacts are
  // found again by the next collide().
  void save(ByteWriter& w) const;
  void load(ByteReader& r);

 private:
  void collide_vertices(int a, int b);
  void add_contact(int a, int b, const Vec2& vertex, const Vec2& closest, const Vec2& normal,
                   double overlap);

  CollisionParams params_;
  Vec2 gravity_;
  std::vector<RigidBody> bodies_;
  std::vector<Collision> collisions_;
};

}  // namespace flume::dem
