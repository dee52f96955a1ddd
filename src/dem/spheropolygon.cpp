#include "dem/spheropolygon.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/segments.hpp"

namespace flume::dem {

namespace {

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  Vec2 e = b - a;
  double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - a - t * e).norm();
}

// distance between two segments that do not intersect
double segment_distance(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  return std::min({point_segment_distance(p1, q1, q2), point_segment_distance(p2, q1, q2),
                   point_segment_distance(q1, p1, p2), point_segment_distance(q2, p1, p2)});
}

std::string fmt(const Vec2& p) {
  return format("(%g, %g)", p.x(), p.y());
}

[[noreturn]] void fail(const std::string& what) {
  throw InputError("spheropolygon: " + what);
}

// Integrals over a region, accumulated piece by piece: area, first moment, polar second moment,
// all about the same origin.
struct Moments {
  double a = 0;  // [m^2]
  Vec2 s{0, 0};  // [m^3]
  double j = 0;  // [m^4]

  // the signed fan triangle (origin, p, q)
  void add_fan(const Vec2& p, const Vec2& q) {
    double c = cross(p, q);
    a += 0.5 * c;
    s += c / 6.0 * (p + q);
    j += c / 12.0 * (p.squaredNorm() + p.dot(q) + q.squaredNorm());
  }

  // the circular sector centred at v, radius r, swept counter-clockwise by `angle` from the
  // direction n0 to the direction n1 (unit vectors)
  void add_sector(const Vec2& v, double r, double angle, const Vec2& n0, const Vec2& n1) {
    double r2 = r * r;
    // integral of the unit direction over the swept angles: (sin a1 - sin a0, cos a0 - cos a1)
    Vec2 e_int(n1.y() - n0.y(), n0.x() - n1.x());
    double area = 0.5 * angle * r2;
    a += area;
    s += area * v + (r2 * r / 3.0) * e_int;
    j += area * v.squaredNorm() + (2.0 * r2 * r / 3.0) * v.dot(e_int) + 0.25 * angle * r2 * r2;
  }
};

// The input: a finite radius >= 0 and at least 3 finite vertices.
void check_input(std::span<const Vec2> vertices, double sphero_radius) {
  if (!std::isfinite(sphero_radius) || sphero_radius < 0)
    fail("sphero-radius must be finite and >= 0, got " + std::to_string(sphero_radius));
  const int n = static_cast<int>(vertices.size());
  if (n < 3) fail("needs at least 3 vertices, got " + std::to_string(n));
  for (int i = 0; i < n; ++i)
    if (!vertices[i].allFinite()) fail("vertex " + std::to_string(i) + " is not finite");
}

// A simple outline: consecutive vertices distinct, neighbouring edges meeting only at their
// shared vertex (no fold-back), other edges not at all; a triangle cannot cross itself (a
// degenerate one fails the area test). p: the vertices relative to their mean; scale [m]: the
// polygon's size, for relative tolerances; messages quote the input vertices.
void check_simple(const std::vector<Vec2>& p, std::span<const Vec2> vertices, double scale) {
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    int k = (i + 1) % n;
    if ((p[k] - p[i]).norm() <= 1e-12 * scale)
      fail("vertices " + std::to_string(i) + " " + fmt(vertices[i]) + " and " + std::to_string(k) +
           " " + fmt(vertices[k]) + " coincide");
  }
  if (n <= 3) return;
  for (int i = 0; i < n; ++i) {
    Vec2 e0 = p[i] - p[(i + n - 1) % n], e1 = p[(i + 1) % n] - p[i];
    if (std::abs(cross(e0, e1)) <= 1e-12 * e0.norm() * e1.norm() && e0.dot(e1) < 0)
      fail("the outline folds back on itself at vertex " + std::to_string(i) + " " +
           fmt(vertices[i]) + ": the polygon must be simple");
  }
  for (int i = 0; i < n; ++i)
    for (int k = i + 2; k < n; ++k) {
      if (i == 0 && k == n - 1) continue;  // neighbours through the wrap-around
      if (segments_touch(p[i], p[(i + 1) % n], p[k], p[(k + 1) % n]))
        fail("edges " + std::to_string(i) + " " + fmt(vertices[i]) + "-" +
             fmt(vertices[(i + 1) % n]) + " and " + std::to_string(k) + " " + fmt(vertices[k]) +
             "-" + fmt(vertices[(k + 1) % n]) +
             " intersect: the polygon must be simple (self-intersecting outline)");
    }
}

// The counter-clockwise core with its edges and corners, and the sphero-radius r [m].
struct Core {
  std::vector<Vec2> p;                // vertices [m]
  std::vector<Vec2> t, nrm;           // edge i (p[i] -> p[i+1]): direction, outward normal
  std::vector<double> len;            // [m] edge lengths
  std::vector<double> turn;           // [rad] turning angle at vertex i (edge i-1 to edge i)
  std::vector<unsigned char> convex;  // turn >= 0
  double r = 0;

  int size() const { return static_cast<int>(p.size()); }
  const Vec2& normal_before(int i) const { return nrm[(i + size() - 1) % size()]; }
  // where the two trimmed offset edges at concave vertex i meet
  Vec2 trim_point(int i) const {
    const Vec2 &n0 = normal_before(i), &n1 = nrm[i];
    return Vec2(p[i] + r / (1.0 + n0.dot(n1)) * (n0 + n1));
  }
};

// Edge directions and outward normals (right of the counter-clockwise direction of travel), and
// the turning angle at each vertex: > 0 convex, < 0 concave.
void add_edges_and_turns(Core& k) {
  const int n = k.size();
  k.t.resize(n), k.nrm.resize(n), k.len.resize(n), k.turn.resize(n);
  for (int i = 0; i < n; ++i) {
    Vec2 e = k.p[(i + 1) % n] - k.p[i];
    k.len[i] = e.norm();
    k.t[i] = e / k.len[i];
    k.nrm[i] = Vec2(k.t[i].y(), -k.t[i].x());
  }
  k.convex.assign(n, 1);
  for (int i = 0; i < n; ++i) {
    const Vec2& ta = k.t[(i + n - 1) % n];
    k.turn[i] = std::atan2(cross(ta, k.t[i]), ta.dot(k.t[i]));
    k.convex[i] = cross(ta, k.t[i]) >= 0 ? 1 : 0;
  }
}

// Mass properties from the outline of the dilated shape (header: triangle fan + sectors); the
// outline visits, per vertex, either the arc ends and the centre (convex) or the meeting point
// of the two trimmed offset edges (concave).
Moments dilated_moments(const Core& k) {
  const int n = k.size();
  Moments dil;
  std::vector<Vec2> outline;
  outline.reserve(3 * n);
  for (int i = 0; i < n; ++i) {
    const Vec2& n0 = k.normal_before(i);
    const Vec2& n1 = k.nrm[i];
    if (k.convex[i]) {
      outline.push_back(k.p[i] + k.r * n0);
      outline.push_back(k.p[i]);
      outline.push_back(k.p[i] + k.r * n1);
      dil.add_sector(k.p[i], k.r, k.turn[i], n0, n1);
    } else {
      outline.push_back(k.p[i] + k.r / (1.0 + n0.dot(n1)) * (n0 + n1));
    }
  }
  for (std::size_t i = 0; i < outline.size(); ++i)
    dil.add_fan(outline[i], outline[(i + 1) % outline.size()]);
  return dil;
}

// The straight pieces of the exact outline (header): (a) every edge is at least as long as the
// trims at its concave ends, and (b) no trimmed offset edge comes nearer than r to an edge other
// than its own and their neighbours.
bool offset_edges_clear(const Core& k) {
  const int n = k.size();
  const double r = k.r, tol = 1e-12 * r;
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    double trim = 0;
    if (!k.convex[i]) trim += r * std::tan(0.5 * std::abs(k.turn[i]));
    if (!k.convex[j]) trim += r * std::tan(0.5 * std::abs(k.turn[j]));
    if (!(trim <= k.len[i])) return false;
    Vec2 a = k.convex[i] ? Vec2(k.p[i] + r * k.nrm[i]) : k.trim_point(i);
    Vec2 b = k.convex[j] ? Vec2(k.p[j] + r * k.nrm[i]) : k.trim_point(j);
    for (int e = 0; e < n; ++e) {
      if (e == i || e == j || e == (i + n - 1) % n) continue;  // the edge and its neighbours
      const Vec2 &c = k.p[e], &d = k.p[(e + 1) % n];
      const double dist = segments_touch(a, b, c, d) ? 0.0 : segment_distance(a, b, c, d);
      if (dist < r - tol) return false;
    }
  }
  return true;
}

// The arcs of the exact outline (header, condition b): no arc of a convex vertex comes nearer
// than r to an edge other than the two at its vertex, checked at 17 points per arc.
bool arcs_clear(const Core& k) {
  const int n = k.size();
  const double r = k.r, tol = 1e-12 * r;
  for (int i = 0; i < n; ++i) {
    if (!k.convex[i]) continue;
    const Vec2& n0 = k.normal_before(i);
    for (int e = 0; e < n; ++e) {
      if (e == i || e == (i + n - 1) % n) continue;  // the two edges at the vertex
      if (point_segment_distance(k.p[i], k.p[e], k.p[(e + 1) % n]) >= 2 * r) continue;
      for (int s = 0; s <= 16; ++s) {
        double phi = k.turn[i] * s / 16.0;
        Vec2 dir = std::cos(phi) * n0 + std::sin(phi) * Vec2(-n0.y(), n0.x());
        Vec2 q = k.p[i] + r * dir;
        if (point_segment_distance(q, k.p[e], k.p[(e + 1) % n]) < r - tol) return false;
      }
    }
  }
  return true;
}

}  // namespace

Spheropolygon::Spheropolygon(std::span<const Vec2> vertices, double sphero_radius)
    : r_(sphero_radius) {
  check_input(vertices, sphero_radius);
  const int n = static_cast<int>(vertices.size());

  // work relative to the vertex mean, so the integrals do not lose digits far from the origin
  Vec2 ref = Vec2::Zero();
  for (const Vec2& v : vertices) ref += v;
  ref /= n;
  Core core;
  core.p.assign(vertices.begin(), vertices.end());
  core.r = r_;
  std::vector<Vec2>& p = core.p;
  for (Vec2& v : p) v -= ref;
  Vec2 lo = p[0], hi = p[0];
  for (const Vec2& v : p) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double scale = (hi - lo).norm();  // [m] size of the polygon, for relative tolerances
  check_simple(p, vertices, scale);

  // orientation and area of the core
  Moments fan;
  for (int i = 0; i < n; ++i) fan.add_fan(p[i], p[(i + 1) % n]);
  if (std::abs(fan.a) <= 1e-12 * scale * scale)
    fail("the polygon has zero area (are its vertices collinear?)");
  if (fan.a < 0) std::reverse(p.begin(), p.end());
  core_area_ = std::abs(fan.a);

  add_edges_and_turns(core);
  for (int i = 0; i < n; ++i) perimeter_ += core.len[i];
  convex_ = core.convex;
  all_convex_ = std::all_of(convex_.begin(), convex_.end(), [](unsigned char c) { return c; });

  const Moments dil = dilated_moments(core);
  area_ = dil.a;
  Vec2 c = dil.s / dil.a;
  polar_ = dil.j - dil.a * c.squaredNorm();
  centroid_ = ref + c;

  // the outline integral is exact when the outline is the boundary of the dilation: always for a
  // convex core; otherwise when conditions (a) and (b) of the header hold
  if (r_ > 0 && !all_convex_) exact_ = offset_edges_clear(core) && arcs_clear(core);

  // core vertices about the centroid, and the bounding circle
  local_.resize(n);
  for (int i = 0; i < n; ++i) {
    local_[i] = p[i] - c;
    core_radius_ = std::max(core_radius_, local_[i].norm());
  }
}

}  // namespace flume::dem
