#include "couple/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/bspline.hpp"

namespace flume::couple {

template <class T>
void Coupler<T>::select_blocks(const mpm::Engine<T>& mpm, double x0, double x1, double z0,
                               double z1) {
  // blocks whose points can lie in the box: a block's points have their first stencil node
  // in the block, so their positions span [(i0 + 0.5) h, (i0 + B + 1.5) h) from the origin
  const auto& blocks = mpm.point_blocks();
  const auto& grid = mpm.grid();
  const int B = mpm::Engine<T>::B;
  const double h = mpm.config().h, ox = mpm.config().origin.x(), oz = mpm.config().origin.y();
  candidates_.clear();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const int id = blocks[k].id;
    const double bx0 = ox + (grid.block_x(id) * B + 0.5) * h, bx1 = bx0 + (B + 1) * h;
    const double bz0 = oz + (grid.block_z(id) * B + 0.5) * h, bz1 = bz0 + (B + 1) * h;
    if (bx1 < x0 || bx0 > x1 || bz1 < z0 || bz0 > z1) continue;
    candidates_.push_back(int(k));
  }
}

template <class T>
void Coupler<T>::compute(const mpm::Engine<T>& mpm, std::span<dem::RigidBody> bodies,
                         const std::vector<ContactParams>& params,
                         std::vector<mpm::PointForce>& point_forces, std::vector<BodyContact>& out,
                         std::vector<std::uint8_t>* touch) {
  point_forces.clear();
  out.assign(bodies.size(), BodyContact{});
  const auto& pts = mpm.points();
  const auto& blocks = mpm.point_blocks();
  const auto& order = mpm.order();
  if (touch) touch->assign(pts.size(), 0);

  for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
    dem::RigidBody& body = bodies[bi];
    const dem::PosedShape& shape = body.posed();
    const ContactParams& cp = params[bi];
    const double rs = shape.sphero_radius();
    // contact when d < r_sphero + r_mpm; water within r_sphero + wet of the core counts as
    // touching the body for its run-up
    const double cutoff = rs + std::max(r_point_, wet_);

    // the body's box, grown by the contact reach and the search margin
    double x0 = std::numeric_limits<double>::max(), x1 = std::numeric_limits<double>::lowest();
    double z0 = x0, z1 = x1;
    for (const Vec2& v : shape.vertices()) {
      x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x());
      z0 = std::min(z0, v.y()), z1 = std::max(z1, v.y());
    }
    const double reach = cutoff + r_extend_;
    const double contact_reach = rs + r_point_, wet_reach = rs + wet_;
    x0 -= reach, x1 += reach, z0 -= reach, z1 += reach;
    // ... and the bounding circle R = r_dem + r_sphero + r_extend (Sec. 3.3.1)
    const Vec2 c = shape.position();
    const double R = shape.core_radius() + reach;
    x0 = std::max(x0, c.x() - R), x1 = std::min(x1, c.x() + R);
    z0 = std::max(z0, c.y() - R), z1 = std::min(z1, c.y() + R);

    select_blocks(mpm, x0, x1, z0, z1);
    if (per_block_.size() < candidates_.size()) per_block_.resize(candidates_.size());
    const int nc = int(candidates_.size());
    const double kn = cp.kn, gn = cp.gn, gt = cp.gt, rp = r_point_, half = half_;

#pragma omp parallel for schedule(dynamic, 4)
    for (int ci = 0; ci < nc; ++ci) {
      std::vector<Hit>& hits = per_block_[std::size_t(ci)];
      hits.clear();
      const mpm::PointBlock& pb = blocks[std::size_t(candidates_[std::size_t(ci)])];
      dem::PointQuery q;
      for (std::uint32_t k = pb.begin; k < pb.end; ++k) {
        const std::uint32_t i = order[k];
        const Vec2 p(double(pts.x[0][i]), double(pts.x[1][i]));
        if (p.x() < x0 || p.x() > x1 || p.y() < z0 || p.y() > z1) continue;
        if (!shape.query(p, cutoff, q)) continue;
        const bool wet = q.distance < wet_reach;
        // the highest point of the body's surface this point wets: its foot on the surface,
        // raised by half its extent along the surface (half its height, its volume over the
        // spacing 2 half: half itself for a lattice point, less for a placed wave's partial top
        // point) times the surface's slope |n_x|. On a vertical face (n = (+-1, 0)) that is the
        // point's top, p_z + half; on a beach it is the bed at the water's edge, the shoreline
        // whose highest elevation a laboratory reads as the run-up, not the film's top above it
        const double hh = double(pts.vol0[i] * (T(1) + pts.dJ[i])) / (4 * half);
        const double top = p.y() - (q.distance - rs) * q.normal.y() + hh * std::abs(q.normal.x());
        if (q.distance >= contact_reach) {
          if (wet)
            hits.push_back({i, 0, 0, 0, 0, 0, 0, top, top - hh * std::abs(q.normal.x()),
                            q.normal.x(), q.normal.y(), false, false});
          continue;
        }
        // overlap delta = r_sphero + r_mpm - d (Sec. 3.3.1)
        const double delta = rs + rp - q.distance;
        const Vec2 v(double(pts.v[0][i]), double(pts.v[1][i]));
        const Vec2 vrel = v - body.velocity_at(q.closest);
        const double vn = vrel.dot(q.normal);
        const Vec2 vt = vrel - vn * q.normal;
        // Eqs. (28)-(29): spring-dashpot normal force (never pulling), tangential dashpot
        const double fn = std::max(0.0, kn * delta - gn * vn);
        const Vec2 f = fn * q.normal - gt * vt;
        // the traction acts where the water meets the body: its dilated surface
        const Vec2 at = q.closest + rs * q.normal;
        hits.push_back({i, f.x(), f.y(), q.closest.x(), q.closest.y(), at.x(), at.y(), top,
                        top - hh * std::abs(q.normal.x()), q.normal.x(), q.normal.y(),
                        q.distance < 0, true});
      }
    }

    // gather in block order: forces and sums are the same for any thread count
    BodyContact& bc = out[bi];
    bc.top = std::numeric_limits<double>::lowest();
    bc.first = point_forces.size();
    for (int ci = 0; ci < nc; ++ci)
      for (const Hit& hit : per_block_[std::size_t(ci)]) {
        bc.top = std::max(bc.top, hit.top);
        if (!hit.contact) continue;
        point_forces.push_back({hit.point, hit.fx, hit.fz, hit.ax, hit.az});
        const Vec2 f(-hit.fx, -hit.fz), at(hit.cx, hit.cz);
        body.add_force_at(f, at);
        bc.force += f;
        const Vec2 d = at - body.position();
        bc.torque += d.x() * f.y() - d.y() * f.x();
        ++bc.contacts;
        if (hit.leak) ++bc.leaks;
        if (touch) (*touch)[hit.point] = 1;
      }
    bc.count = point_forces.size() - bc.first;
    if (!(bc.top > std::numeric_limits<double>::lowest())) {
      bc.top = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    // The highest points' tops again, from where the water's volume ends above them. Half the
    // spacing is a point's extent only while the points keep their lattice: water rising at a
    // wall stretches it, at H/d 0.3 to 1.9 spacings between rows and 0.6 across, and the top
    // row then stands 0.9 spacings below the surface, not 0.5 (the run-up read 1.7 % low at
    // dx 0.01 m). The points' volume says where the surface is, however they are arranged.
    // Points more than a spacing below the highest keep their reading.
    const double old_top = bc.top, band = 2 * half_;
    bc.top = std::numeric_limits<double>::lowest();
    for (int ci = 0; ci < nc; ++ci)
      for (const Hit& hit : per_block_[std::size_t(ci)]) {
        double top = hit.top;
        const double slope = std::abs(hit.nx);
        if (top >= old_top - band && slope >= 1e-3) {
          const Vec2 p(double(pts.x[0][hit.point]), double(pts.x[1][hit.point]));
          const Vec2 t = hit.nx > 0 ? Vec2(-hit.nz, hit.nx) : Vec2(hit.nz, -hit.nx);  // upwards
          const double e = volume_top(mpm, shape, p, t);
          if (std::isfinite(e)) top = hit.foot + e * slope;
        }
        bc.top = std::max(bc.top, top);
      }
  }
}

// The density phi(y) = sum_q V_q B((x_q - y_x)/k) B((z_q - y_z)/k) / k^2 over the open share of
// the kernel, F(delta / k) with delta the distance of y to the body's dilated surface (exact for
// a face along a grid axis): 1 inside uniform water up to the face, 1/2 on a plane surface across
// it (the B-spline is symmetric). k = 2 spacings keeps phi smooth for rows up to two spacings
// apart. Scanned from p along t in 1/16 spacings, up to 4 spacings.
template <class T>
double Coupler<T>::volume_top(const mpm::Engine<T>& mpm, const dem::PosedShape& shape,
                              const Vec2& p, const Vec2& t) {
  const double sp = 2 * half_, k = 2 * sp, reach = 1.5 * k, span = 4 * sp;
  const auto& pts = mpm.points();
  const auto& blocks = mpm.point_blocks();
  const auto& order = mpm.order();
  const Vec2 end = p + span * t;
  const double x0 = std::min(p.x(), end.x()) - reach, x1 = std::max(p.x(), end.x()) + reach;
  const double z0 = std::min(p.y(), end.y()) - reach, z1 = std::max(p.y(), end.y()) + reach;
  select_blocks(mpm, x0, x1, z0, z1);
  near_.clear();
  for (const int c : candidates_) {
    const mpm::PointBlock& pb = blocks[std::size_t(c)];
    for (std::uint32_t j = pb.begin; j < pb.end; ++j) {
      const std::uint32_t i = order[j];
      const double x = double(pts.x[0][i]), z = double(pts.x[1][i]);
      if (x <= x0 || x >= x1 || z <= z0 || z >= z1) continue;
      near_.push_back(x), near_.push_back(z);
      near_.push_back(double(pts.vol0[i] * (T(1) + pts.dJ[i])));
    }
  }
  const double rs = shape.sphero_radius();
  auto phi = [&](const Vec2& y) {
    const double open = quadratic_bspline_cdf((shape.query(y).distance - rs) / k);
    if (!(open > 1e-3)) return 0.0;
    double sum = 0;
    for (std::size_t n = 0; n < near_.size(); n += 3)
      sum += near_[n + 2] * quadratic_bspline((near_[n] - y.x()) / k) *
             quadratic_bspline((near_[n + 1] - y.y()) / k);
    return sum / (k * k * open);
  };
  const double step = sp / 16;
  double s0 = 0, f0 = phi(p);
  if (!(f0 >= 0.5)) return std::numeric_limits<double>::quiet_NaN();
  for (int n = 1; n <= 64; ++n) {
    const double s1 = n * step, f1 = phi(p + s1 * t);
    if (f1 < 0.5) return s0 + (f0 - 0.5) / (f0 - f1) * step;
    s0 = s1, f0 = f1;
  }
  return span;
}

template <class T>
long long Coupler<T>::guard(mpm::Engine<T>& mpm, std::span<dem::RigidBody> bodies,
                            const std::vector<ContactParams>& params, double dt,
                            std::vector<BodyContact>& out,
                            std::vector<std::vector<GuardHit>>* hits) {
  auto& pts = mpm.points();
  const auto& blocks = mpm.point_blocks();
  const auto& order = mpm.order();
  // the points were sorted into their blocks before G2P moved them, by at most cfl h: the
  // blocks' spans are taken that much wider
  const double h = mpm.config().h;
  out.assign(bodies.size(), BodyContact{});
  if (hits) hits->resize(bodies.size());
  moved_.clear();
  for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
    if (!params[bi].guard) continue;
    dem::RigidBody& body = bodies[bi];
    const dem::PosedShape& shape = body.posed();
    // the surface: the core dilated by r_sphero (never closer to the core than a small fraction
    // of a point's radius, so that a guarded point is never counted as a leak)
    const double surface = std::max(shape.sphero_radius(), 1e-3 * r_point_);
    double x0 = std::numeric_limits<double>::max(), x1 = std::numeric_limits<double>::lowest();
    double z0 = x0, z1 = x1;
    for (const Vec2& v : shape.vertices()) {
      x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x());
      z0 = std::min(z0, v.y()), z1 = std::max(z1, v.y());
    }
    const double grow = surface + h;
    x0 -= grow, x1 += grow, z0 -= grow, z1 += grow;
    select_blocks(mpm, x0, x1, z0, z1);
    if (pushes_.size() < candidates_.size()) pushes_.resize(candidates_.size());
    const int nc = int(candidates_.size());
    const double bx0 = x0 + h, bx1 = x1 - h, bz0 = z0 + h, bz1 = z1 - h;

#pragma omp parallel for schedule(dynamic, 4)
    for (int ci = 0; ci < nc; ++ci) {
      std::vector<Push>& pushes = pushes_[std::size_t(ci)];
      pushes.clear();
      const mpm::PointBlock& pb = blocks[std::size_t(candidates_[std::size_t(ci)])];
      dem::PointQuery q;
      for (std::uint32_t k = pb.begin; k < pb.end; ++k) {
        const std::uint32_t i = order[k];
        const Vec2 p(double(pts.x[0][i]), double(pts.x[1][i]));
        if (p.x() < bx0 || p.x() > bx1 || p.y() < bz0 || p.y() > bz1) continue;
        if (!shape.query(p, surface, q) || q.distance >= surface) continue;
        // back onto the surface along the normal
        const Vec2 x = p + (surface - q.distance) * q.normal;
        // no inward normal velocity relative to the body's material there
        const Vec2 v(double(pts.v[0][i]), double(pts.v[1][i]));
        const double vn = (v - body.velocity_at(q.closest)).dot(q.normal);
        const Vec2 dv = vn < 0 ? Vec2(-vn * q.normal) : Vec2(0, 0);
        const Vec2 imp = double(pts.mass[i]) * dv;
        pushes.push_back({i, x.x(), x.y(), v.x() + dv.x(), v.y() + dv.y(), imp.x(), imp.y(),
                          q.closest.x(), q.closest.y()});
      }
    }

    // apply in block order: the same numbers for any thread count
    BodyContact& bc = out[bi];
    for (int ci = 0; ci < nc; ++ci)
      for (const Push& u : pushes_[std::size_t(ci)]) {
        pts.x[0][u.point] = T(u.x), pts.x[1][u.point] = T(u.z);
        pts.v[0][u.point] = T(u.vx), pts.v[1][u.point] = T(u.vz);
        // the reaction: the impulse -m dv over the step, at the contact point
        const Vec2 f(-u.ix / dt, -u.iz / dt), at(u.cx, u.cz);
        body.add_force_at(f, at);
        bc.force += f;
        const Vec2 d = at - body.position();
        bc.torque += d.x() * f.y() - d.y() * f.x();
        ++bc.guarded;
        moved_.push_back(u.point);
        if (hits) (*hits)[bi].push_back({u.x, u.z, u.ix, u.iz});
      }
  }
  if (!moved_.empty()) mpm.moved_after_g2p(moved_);
  return (long long)moved_.size();
}

template class Coupler<float>;
template class Coupler<double>;

}  // namespace flume::couple
