#include "render/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/segments.hpp"

namespace flume::render {
namespace {

// the polygon counter-clockwise, without repeated consecutive points
std::vector<Vec2> ccw_clean(std::span<const Vec2> poly) {
  std::vector<Vec2> p;
  p.reserve(poly.size());
  for (const Vec2& v : poly)
    if (p.empty() || (v - p.back()).squaredNorm() > 0) p.push_back(v);
  while (p.size() > 1 && (p.front() - p.back()).squaredNorm() == 0) p.pop_back();
  if (signed_area2(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

Vec2 outward_normal(const Vec2& a, const Vec2& b) {  // of the edge a -> b of a ccw polygon
  Vec2 d = b - a;
  const double n = d.norm();
  return n > 0 ? Vec2(d.y() / n, -d.x() / n) : Vec2(0, 0);
}

int arc_pieces(double angle, double max_segment_angle) {
  return std::clamp(int(std::ceil(angle / std::max(1e-3, max_segment_angle))), 1, 64);
}

}  // namespace

double signed_area2(std::span<const Vec2> poly) {
  double a = 0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return a;
}

std::vector<std::array<int, 3>> triangulate(std::span<const Vec2> poly) {
  std::vector<std::array<int, 3>> tris;
  const int n = int(poly.size());
  if (n < 3) return tris;
  // work on a ccw list of indices
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  if (signed_area2(poly) < 0) std::reverse(idx.begin(), idx.end());

  auto inside = [&](const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    // p in the closed triangle abc (ccw)
    return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
  };
  // clip ears until a triangle is left; if a pass finds no ear (degenerate input), clip
  // the first convex-or-flat corner so the loop always ends
  bool strict = true;
  while (idx.size() > 3) {
    const int m = int(idx.size());
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i) {
      const int ia = idx[(i + m - 1) % m], ib = idx[i], ic = idx[(i + 1) % m];
      const Vec2 &a = poly[ia], &b = poly[ib], &c = poly[ic];
      const double turn = cross(b - a, c - b);
      if (strict ? turn <= 0 : turn < 0) continue;  // reflex (or flat) corner: not an ear
      bool empty = true;
      if (strict) {
        for (int j = 0; j < m && empty; ++j) {
          const int q = idx[j];
          if (q == ia || q == ib || q == ic) continue;
          const Vec2& p = poly[q];
          if ((p - a).squaredNorm() == 0 || (p - b).squaredNorm() == 0 ||
              (p - c).squaredNorm() == 0)
            continue;
          if (inside(p, a, b, c)) empty = false;
        }
      }
      if (!empty) continue;
      if (turn > 0) tris.push_back({ia, ib, ic});
      idx.erase(idx.begin() + i);
      clipped = true;
    }
    if (!clipped) {
      if (!strict) {  // only reflex corners left: not a simple polygon; drop a vertex
        idx.erase(idx.begin());
        continue;
      }
      strict = false;
    } else {
      strict = true;
    }
  }
  if (cross(poly[idx[1]] - poly[idx[0]], poly[idx[2]] - poly[idx[1]]) > 0)
    tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

void spheropolygon_triangles(std::span<const Vec2> poly_in, double r, double max_segment_angle,
                             std::vector<Vec2>& out) {
  const std::vector<Vec2> p = ccw_clean(poly_in);
  const int n = int(p.size());
  if (n == 0) return;
  // the core
  if (n >= 3)
    for (const auto& t : triangulate(p))
      for (int k : t) out.push_back(p[k]);
  if (!(r > 0)) return;
  if (n == 1) {  // a disc
    const int pieces = arc_pieces(2 * kPi, max_segment_angle);
    for (int k = 0; k < pieces; ++k) {
      const double a0 = 2 * kPi * k / pieces, a1 = 2 * kPi * (k + 1) / pieces;
      out.push_back(p[0]);
      out.push_back(p[0] + r * Vec2(std::cos(a0), std::sin(a0)));
      out.push_back(p[0] + r * Vec2(std::cos(a1), std::sin(a1)));
    }
    return;
  }
  // edge quads: each edge pushed out along its normal (both sides for a segment)
  const int edges = n == 2 ? 2 : n;
  for (int i = 0; i < edges; ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % n];
    const Vec2 o = r * outward_normal(a, b);
    out.insert(out.end(), {a, b, b + o, a, b + o, a + o});
  }
  // fans at convex corners, from the previous edge's normal to the next one's
  for (int i = 0; i < n; ++i) {
    const Vec2 &prev = p[(i + n - 1) % n], &v = p[i], &next = p[(i + 1) % n];
    const Vec2 n0 = outward_normal(prev, v), n1 = outward_normal(v, next);
    const double turn = n == 2 ? kPi : std::atan2(cross(n0, n1), n0.dot(n1));
    if (turn <= 0) continue;  // reflex: the edge quads already overlap there
    const double a0 = std::atan2(n0.y(), n0.x());
    const int pieces = arc_pieces(turn, max_segment_angle);
    for (int k = 0; k < pieces; ++k) {
      const double b0 = a0 + turn * k / pieces, b1 = a0 + turn * (k + 1) / pieces;
      out.push_back(v);
      out.push_back(v + r * Vec2(std::cos(b0), std::sin(b0)));
      out.push_back(v + r * Vec2(std::cos(b1), std::sin(b1)));
    }
  }
}

std::vector<Vec2> spheropolygon_outline(std::span<const Vec2> poly_in, double r,
                                        double max_segment_angle) {
  const std::vector<Vec2> p = ccw_clean(poly_in);
  const int n = int(p.size());
  std::vector<Vec2> out;
  if (n == 0) return out;
  if (!(r > 0)) return p;
  if (n == 1) {
    const int pieces = arc_pieces(2 * kPi, max_segment_angle);
    for (int k = 0; k < pieces; ++k) {
      const double a = 2 * kPi * k / pieces;
      out.push_back(p[0] + r * Vec2(std::cos(a), std::sin(a)));
    }
    return out;
  }
  for (int i = 0; i < n; ++i) {
    const Vec2 &prev = p[(i + n - 1) % n], &v = p[i], &next = p[(i + 1) % n];
    const Vec2 n0 = outward_normal(prev, v), n1 = outward_normal(v, next);
    const double turn = n == 2 ? kPi : std::atan2(cross(n0, n1), n0.dot(n1));
    if (turn >= 0) {
      // convex corner: arc from the previous edge's offset end to the next edge's offset start
      const double a0 = std::atan2(n0.y(), n0.x());
      const int pieces = turn > 0 ? arc_pieces(turn, max_segment_angle) : 0;
      for (int k = 0; k <= pieces; ++k) {
        const double b = a0 + (pieces ? turn * k / pieces : 0);
        out.push_back(v + r * Vec2(std::cos(b), std::sin(b)));
      }
    } else {
      // reflex corner: the offset edges meet at v + r (n0 + n1) / (1 + n0.n1)
      const double c = 1 + n0.dot(n1);
      out.push_back(c > 1e-9 ? Vec2(v + r * (n0 + n1) / c) : Vec2(v + r * n0));
    }
  }
  return out;
}

}  // namespace flume::render
