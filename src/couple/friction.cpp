#include "couple/friction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flume::couple {

template <class T>
void BedFriction<T>::configure(double x0, double x1, double cell, double spacing) {
  x0_ = x0, cell_ = cell, spacing_ = spacing;
  nx_ = std::max(1, int(std::ceil((x1 - x0) / cell - 1e-9)));
  top_.assign(std::size_t(nx_), -std::numeric_limits<double>::infinity());
}

template <class T>
bool BedFriction<T>::needed(std::span<const ContactParams> params) {
  return std::any_of(params.begin(), params.end(),
                     [](const ContactParams& c) { return c.manning > 0; });
}

template <class T>
FrictionStats BedFriction<T>::apply(mpm::Particles<T, 2>& p, std::span<const dem::RigidBody> bodies,
                                    std::span<const ContactParams> params, double dt) {
  FrictionStats st;
  const std::size_t n = p.size();
  const double s = spacing_;
  auto column = [&](double x) { return std::clamp(int((x - x0_) / cell_), 0, nx_ - 1); };
  // the water's top over each column (serial: a max per column, the same for any thread count)
  std::fill(top_.begin(), top_.end(), -std::numeric_limits<double>::infinity());
  for (std::size_t q = 0; q < n; ++q) {
    double& t = top_[std::size_t(column(double(p.x[0][q])))];
    t = std::max(t, double(p.x[1][q]) + 0.5 * s);
  }
  const double g = kGravity;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double nm = params[b].manning;
    if (!(nm > 0) || bodies[b].is_free()) continue;
    const dem::PosedShape& shape = bodies[b].posed();
    const double rs = shape.sphero_radius();
    double bx0 = 1e300, bx1 = -1e300, bz0 = 1e300, bz1 = -1e300;
    for (const Vec2& v : shape.vertices())
      bx0 = std::min(bx0, v.x()), bx1 = std::max(bx1, v.x()), bz0 = std::min(bz0, v.y()),
      bz1 = std::max(bz1, v.y());
    const double reach = rs + s;
    bx0 -= reach, bx1 += reach, bz0 -= reach, bz1 += reach;
    const double c0 = g * nm * nm / s;  // [1/m^(2/3)] times |u| u / h^(1/3): the deceleration
    long pts = 0;
    double worst = 0;
#pragma omp parallel for schedule(static) reduction(+ : pts) reduction(max : worst)
    for (std::size_t q = 0; q < n; ++q) {
      const double x = double(p.x[0][q]), z = double(p.x[1][q]);
      if (x < bx0 || x > bx1 || z < bz0 || z > bz1) continue;
      const dem::PointQuery qy = shape.query(Vec2(x, z));
      const double gap = qy.distance - rs;  // [m] centre to the body's surface
      if (!(gap < s)) continue;
      const Vec2 nrm = qy.normal;
      const Vec2 vb = bodies[b].velocity_at(qy.closest);
      const Vec2 v(double(p.v[0][q]), double(p.v[1][q]));
      const Vec2 vr = v - vb;
      const Vec2 vt = vr - vr.dot(nrm) * nrm;
      const double ut = vt.norm();
      if (!(ut > 0)) continue;
      // the depth over the bed at the point's foot (its surface point), at least one spacing
      const double foot = (qy.closest + rs * nrm).y();
      const double h = std::max(s, top_[std::size_t(column(x))] - foot);
      const double k = c0 / std::cbrt(h);  // [1/m]: dv/dt = -k |u| u
      // backward Euler, u' = u - dt k |u'| u', solved for |u'| (the positive root)
      const double a = dt * k;
      const double u1 = 2 * ut / (1 + std::sqrt(1 + 4 * a * ut));
      const Vec2 dv = (u1 / ut - 1) * vt;
      p.v[0][q] = T(v.x() + dv.x());
      p.v[1][q] = T(v.y() + dv.y());
      ++pts;
      worst = std::max(worst, (ut - u1) / dt);
    }
    st.points += pts;
    st.max_decel = std::max(st.max_decel, worst);
  }
  return st;
}

template class BedFriction<float>;
template class BedFriction<double>;

}  // namespace flume::couple
