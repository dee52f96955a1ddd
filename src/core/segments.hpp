// Exact predicates on points and segments in the plane: signs of cross products, no tolerance.
// For the polygon checks of the scene reader (scene/args.cpp) and of the body shapes
// (dem/spheropolygon.cpp), and the renderer's outlines (render/geometry.cpp).
#pragma once

#include <algorithm>

#include "core/vec.hpp"

namespace flume {

// a_x b_y - a_y b_x: > 0 when b turns left from a
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// twice the signed area of the triangle (a, b, c): > 0 when c lies left of a->b
inline double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(b - a, c - a);
}

// c is on the closed segment a-b, given that the three are collinear
inline bool on_segment(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

// the closed segments a-b and c-d share at least one point
inline bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

}  // namespace flume
