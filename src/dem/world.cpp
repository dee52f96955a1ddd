#include "dem/world.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace flume::dem {

World::World(CollisionParams params, Vec2 gravity) : params_(params), gravity_(gravity) {
  auto check = [](bool ok, const std::string& what, double v) {
    if (!ok) throw InputError("dem contact: " + what + ", got " + std::to_string(v));
  };
  check(std::isfinite(params_.kn) && params_.kn > 0, "kn must be > 0 [N/m^2]", params_.kn);
  check(std::isfinite(params_.gn) && params_.gn >= 0, "gn must be >= 0 [N s/m^2]", params_.gn);
  check(std::isfinite(params_.gt) && params_.gt >= 0, "gt must be >= 0 [N s/m^2]", params_.gt);
  check(params_.mu >= 0, "mu must be >= 0", params_.mu);
  if (!gravity_.allFinite()) throw InputError("dem: gravity must be finite");
}

int World::add(RigidBody body) {
  bodies_.push_back(std::move(body));
  return size() - 1;
}

void World::clear_forces() {
  for (RigidBody& b : bodies_) b.clear_forces();
}

void World::collide() {
  collisions_.clear();
  const int n = size();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const RigidBody& a = bodies_[i];
      const RigidBody& b = bodies_[j];
      // two bodies that cannot move do not need their contact
      if (!a.is_free() && !b.is_free()) continue;
      // broad phase: bounding circles of the dilated shapes
      double reach = a.posed().bounding_radius() + b.posed().bounding_radius();
      if ((a.position() - b.position()).squaredNorm() > reach * reach) continue;
      collide_vertices(i, j);
      collide_vertices(j, i);
    }
}

void World::collide_vertices(int ia, int ib) {
  const PosedShape& a = bodies_[ia].posed();
  const PosedShape& b = bodies_[ib].posed();
  const double reach = a.sphero_radius() + b.sphero_radius();
  for (const Vec2& q : a.vertices()) {
    // nearest point of b's core, with the bounding-circle early-out
    PointQuery nearest;
    if (!b.query(q, reach, nearest) || nearest.distance >= reach) continue;
    if (nearest.distance < 0) {
      // through the core: push out along the nearest way
      add_contact(ia, ib, q, nearest.closest, nearest.normal, reach - nearest.distance);
      continue;
    }
    // outside the core: one contact per touched feature (header essay)
    b.each_contact_feature(q, reach, [&](const PointQuery& f) {
      add_contact(ia, ib, q, f.closest, f.normal, reach - f.distance);
    });
  }
}

void World::add_contact(int ia, int ib, const Vec2& vertex, const Vec2& closest, const Vec2& normal,
                        double overlap) {
  RigidBody& a = bodies_[ia];
  RigidBody& b = bodies_[ib];
  // the force acts midway between the two shell surfaces along the normal
  Vec2 p = 0.5 * (vertex + closest) +
           0.5 * (b.shape().sphero_radius() - a.shape().sphero_radius()) * normal;
  // relative velocity of a's material against b's at that point
  Vec2 v = a.velocity_at(p) - b.velocity_at(p);
  double vn = v.dot(normal);
  Vec2 vt = v - vn * normal;
  // spring-dashpot normal force, never pulling
  double fn = std::max(0.0, params_.kn * overlap - params_.gn * vn);
  // viscous tangential force, Coulomb-limited
  Vec2 ft = -params_.gt * vt;
  double ft_norm = ft.norm(), limit = params_.mu * fn;
  if (ft_norm > limit) ft *= ft_norm > 0 ? limit / ft_norm : 0.0;
  Vec2 f = fn * normal + ft;
  a.add_force_at(f, p);
  b.add_force_at(-f, p);
  collisions_.push_back(Collision{ia, ib, p, normal, overlap, f});
}

void World::integrate(double dt) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw Error("dem: time step must be finite and > 0, got " + std::to_string(dt));
  for (RigidBody& b : bodies_) b.integrate(dt, gravity_);
}

double World::stable_dt() const {
  double m_min = std::numeric_limits<double>::infinity();
  int free = 0;
  for (const RigidBody& b : bodies_) {
    if (!b.is_free()) continue;
    ++free;
    // a contact at distance R from the centroid also turns the body
    double rr = b.posed().bounding_radius();
    m_min = std::min(m_min, 1.0 / (1.0 / b.mass() + rr * rr / b.inertia()));
  }
  if (free == 0) return std::numeric_limits<double>::infinity();
  if (free > 1) m_min *= 0.5;
  double zeta = params_.gn / (2.0 * std::sqrt(params_.kn * m_min));
  return std::sqrt(m_min / params_.kn) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

double World::kinetic_energy() const {
  double e = 0;
  for (const RigidBody& b : bodies_) {
    if (!b.is_free()) continue;
    double w = b.synced_omega();
    e += 0.5 * b.mass() * b.synced_velocity(gravity_).squaredNorm() + 0.5 * b.inertia() * w * w;
  }
  return e;
}

double World::potential_energy() const {
  double e = 0;
  for (const RigidBody& b : bodies_)
    if (b.is_free()) e -= b.mass() * gravity_.dot(b.position());
  return e;
}

double World::contact_energy() const {
  double e = 0;
  for (const Collision& c : collisions_) e += 0.5 * params_.kn * c.overlap * c.overlap;
  return e;
}

void World::save(ByteWriter& w) const {
  w.put(std::uint32_t(bodies_.size()));
  for (const RigidBody& b : bodies_) b.save(w);
}

void World::load(ByteReader& r) {
  if (r.get<std::uint32_t>() != bodies_.size()) r.fail("another number of bodies");
  for (RigidBody& b : bodies_) b.load(r);
}

}  // namespace flume::dem
