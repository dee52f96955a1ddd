#include "flow/solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flume::flow {
namespace {

// The part of the segment from a to b (signed distances phi_a, phi_b, linear between) that lies
// outside the solid (phi > 0).
double open_part(double pa, double pb) {
  if (pa > 0 && pb > 0) return 1;
  if (pa <= 0 && pb <= 0) return 0;
  const double pos = std::max(pa, pb), neg = std::min(pa, pb);
  return pos / (pos - neg);
}

// Signed distance [m] from q to the body's dilated surface (< 0 inside the solid).
double phi(const dem::RigidBody& b, const Vec2& q) {
  return b.posed().query(q).distance - b.posed().sphero_radius();
}

// Open fraction of the segment a -> b, of length h: 4 pieces, or one sample when the whole
// segment is certainly on one side.
double segment_open(const dem::RigidBody& b, const Vec2& a, const Vec2& e, double h) {
  const Vec2 mid = 0.5 * (a + e);
  const double pm = phi(b, mid);
  if (pm > 0.51 * h) return 1;
  if (pm < -0.51 * h) return 0;
  double p[5];
  for (int s = 0; s < 5; ++s) p[s] = s == 2 ? pm : phi(b, a + (0.25 * s) * (e - a));
  double open = 0;
  for (int s = 0; s < 4; ++s) open += 0.25 * open_part(p[s], p[s + 1]);
  return open;
}

// The part of a triangle inside the solid where phi is linear between its vertices' values
// (the area fraction below the zero of a linear function: one vertex's corner triangle, or the
// rest of the triangle, scaled by the ratios along its two edges).
double triangle_cover(double p0, double p1, double p2) {
  const int in = (p0 <= 0) + (p1 <= 0) + (p2 <= 0);
  if (in == 3) return 1;
  if (in == 0) return 0;
  // the vertex alone on its side and the other two
  double a = p0, b = p1, c = p2;
  const bool lone_inside = in == 1;
  if ((p1 <= 0) == lone_inside) a = p1, b = p2, c = p0;
  if ((p2 <= 0) == lone_inside) a = p2, b = p0, c = p1;
  const double corner = (a / (a - b)) * (a / (a - c));
  return lone_inside ? corner : 1 - corner;
}

// The solid fraction [-] of the rectangle with lower-left corner lo and sides wx, wz: the four
// triangles between its centre and its sides (a quarter of its area each), phi linear on each
// (exact for a straight boundary, as the faces' open fractions are); one sample where the
// rectangle is certainly on one side.
double rect_cover(const dem::RigidBody& b, const Vec2& lo, double wx, double wz) {
  const Vec2 c = lo + Vec2(0.5 * wx, 0.5 * wz);
  const double pc = phi(b, c), reach = 0.71 * std::max(wx, wz);
  if (pc > reach) return 0;
  if (pc < -reach) return 1;
  const double q[4] = {phi(b, lo), phi(b, lo + Vec2(wx, 0)), phi(b, lo + Vec2(wx, wz)),
                       phi(b, lo + Vec2(0, wz))};
  double cover = 0;
  for (int s = 0; s < 4; ++s) cover += 0.25 * triangle_cover(pc, q[s], q[(s + 1) % 4]);
  return cover;
}

double cell_cover(const dem::RigidBody& b, const Vec2& lo, double h) {
  return rect_cover(b, lo, h, h);
}

}  // namespace

void Solids::Layer::resize(const MacGrid& g) {
  u_blocked.assign(std::size_t(g.ufaces()), 0);
  w_blocked.assign(std::size_t(g.wfaces()), 0);
  u_sv.assign(std::size_t(g.ufaces()), 0);
  w_sv.assign(std::size_t(g.wfaces()), 0);
  u_body.assign(std::size_t(g.ufaces()), -1);
  w_body.assign(std::size_t(g.wfaces()), -1);
  u_best.assign(std::size_t(g.ufaces()), 0);
  w_best.assign(std::size_t(g.wfaces()), 0);
  u_facing.assign(std::size_t(g.ufaces()), 1);
  w_facing.assign(std::size_t(g.wfaces()), 1);
  cell.assign(std::size_t(g.cells()), 0);
  cut.at.assign(std::size_t(g.cells()), -1);
  cut.slices.clear();
}

void Solids::rasterise(const MacGrid& g, const dem::RigidBody& b, int index, Layer& out) {
  const double h = g.h, r = b.posed().sphero_radius();
  double bx0 = std::numeric_limits<double>::max(), bx1 = -bx0, bz0 = bx0, bz1 = -bx0;
  for (const Vec2& v : b.posed().vertices()) {
    bx0 = std::min(bx0, v.x()), bx1 = std::max(bx1, v.x());
    bz0 = std::min(bz0, v.y()), bz1 = std::max(bz1, v.y());
  }
  const int i0 = std::max(0, int(std::floor((bx0 - r - g.x0) / h)) - 1);
  const int i1 = std::min(g.nx, int(std::ceil((bx1 + r - g.x0) / h)) + 1);
  const int k0 = std::max(0, int(std::floor((bz0 - r - g.z0) / h)) - 1);
  const int k1 = std::min(g.nz, int(std::ceil((bz1 + r - g.z0) / h)) + 1);
  if (i0 > i1 || k0 > k1) return;
  // the face's share of the body (cover), its velocity component v and how nearly the face
  // faces the body's surface there, |n_face . n| (n the body's normal at the face's centre c)
  auto add = [&](std::vector<double>& blocked, std::vector<double>& sv, std::vector<int>& who,
                 std::vector<double>& best, std::vector<double>& facing, int f, double cover,
                 double v, const Vec2& c, int axis) {
    if (cover <= 0) return;
    blocked[std::size_t(f)] += cover;
    sv[std::size_t(f)] += cover * v;
    if (cover > best[std::size_t(f)]) {
      best[std::size_t(f)] = cover, who[std::size_t(f)] = index;
      const Vec2 n = b.posed().query(c).normal;
      facing[std::size_t(f)] = std::abs(axis == 0 ? n.x() : n.y());
    }
  };
#pragma omp parallel for schedule(static)
  for (int k = k0; k <= k1; ++k) {
    for (int i = i0; i <= i1; ++i) {
      const double x = g.x0 + i * h, z = g.z0 + k * h;
      if (k < g.nz) {  // x-face (i, k): from (x, z) to (x, z + h)
        const double cover = 1 - segment_open(b, Vec2(x, z), Vec2(x, z + h), h);
        const Vec2 c(x, z + 0.5 * h);
        add(out.u_blocked, out.u_sv, out.u_body, out.u_best, out.u_facing, g.uface(i, k), cover,
            b.velocity_at(c).x(), c, 0);
      }
      if (i < g.nx) {  // z-face (i, k): from (x, z) to (x + h, z)
        const double cover = 1 - segment_open(b, Vec2(x, z), Vec2(x + h, z), h);
        const Vec2 c(x + 0.5 * h, z);
        add(out.w_blocked, out.w_sv, out.w_body, out.w_best, out.w_facing, g.wface(i, k), cover,
            b.velocity_at(c).y(), c, 1);
      }
    }
  }
  // the cells: their solid fraction, and those this body cuts slice by slice (in order, so a
  // cut cell's slices are appended once)
  constexpr int ns = CutSlices::kSubLayers;
  const double hs = h / ns;
  for (int k = k0; k < std::min(k1 + 1, g.nz); ++k)
    for (int i = i0; i < std::min(i1 + 1, g.nx); ++i) {
      const Vec2 lo(g.x0 + i * h, g.z0 + k * h);
      const double cover = cell_cover(b, lo, h);
      out.cell[std::size_t(g.cell(i, k))] += cover;
      if (cover <= 1e-12 || cover >= 1 - 1e-12) continue;
      int& at = out.cut.at[std::size_t(g.cell(i, k))];
      if (at < 0) {
        at = int(out.cut.slices.size() / ns);
        out.cut.slices.resize(out.cut.slices.size() + ns, 0.0);
      }
      for (int j = 0; j < ns; ++j)
        out.cut.slices[std::size_t(at * ns + j)] += rect_cover(b, lo + Vec2(0, j * hs), h, hs);
    }
}

void Solids::update(const MacGrid& g, std::span<const dem::RigidBody> bodies, FaceField& u,
                    FaceField& w, std::vector<double>& cell_solid, CutSlices& cut) {
  if (!fixed_done_ || nbodies_ != int(bodies.size())) {
    fixed_.resize(g);
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].motion() == dem::Motion::fixed) rasterise(g, bodies[b], int(b), fixed_);
    fixed_done_ = true;
    nbodies_ = int(bodies.size());
  } else {
    bool moving = false;
    for (const dem::RigidBody& b : bodies) moving = moving || b.motion() != dem::Motion::fixed;
    if (!moving) return;  // nothing changed since the last call
  }
  work_ = fixed_;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].motion() != dem::Motion::fixed) rasterise(g, bodies[b], int(b), work_);
  auto finish = [](FaceField& f, const std::vector<double>& blocked, const std::vector<double>& sv,
                   const std::vector<int>& who, const std::vector<double>& best,
                   const std::vector<double>& facing) {
    for (std::size_t i = 0; i < blocked.size(); ++i) {
      const double c = std::min(1.0, blocked[i]);
      // tiny openings carry no flux (Ng, Min & Gibou 2009 treat them the same way)
      f.open[i] = c > 1 - 1e-3 ? 0.0 : 1 - c;
      f.solid_v[i] = blocked[i] > 0 ? sv[i] / blocked[i] : 0.0;
      f.body[i] = who[i];
      f.blocked[i] = std::min(1.0, best[i]);
      f.facing[i] = facing[i];
    }
  };
  finish(u, work_.u_blocked, work_.u_sv, work_.u_body, work_.u_best, work_.u_facing);
  finish(w, work_.w_blocked, work_.w_sv, work_.w_body, work_.w_best, work_.w_facing);
  cell_solid.resize(work_.cell.size());
  for (std::size_t c = 0; c < cell_solid.size(); ++c) cell_solid[c] = std::min(1.0, work_.cell[c]);
  // bodies that overlap a cell add their slices' covers; a cell that one body fills (its total
  // at least 1) is solid in every slice, whichever body cut it
  cut = work_.cut;
  for (std::size_t c = 0; c < cell_solid.size(); ++c) {
    if (cut.at[c] < 0) continue;
    double* sl = &cut.slices[std::size_t(cut.at[c]) * CutSlices::kSubLayers];
    for (int j = 0; j < CutSlices::kSubLayers; ++j)
      sl[j] = cell_solid[c] >= 1 ? 1.0 : std::min(1.0, sl[j]);
  }
  // the flume box: its walls are closed faces, each facing the box's own wall (whatever body
  // also covers it: a wall's foot below the bed)
  for (int k = 0; k < g.nz; ++k)
    for (const int i : {0, g.nx}) {
      u.open[std::size_t(g.uface(i, k))] = 0;
      u.facing[std::size_t(g.uface(i, k))] = 1;
    }
  for (int i = 0; i < g.nx; ++i)
    for (const int k : {0, g.nz}) {
      w.open[std::size_t(g.wface(i, k))] = 0;
      w.facing[std::size_t(g.wface(i, k))] = 1;
    }
}

}  // namespace flume::flow
