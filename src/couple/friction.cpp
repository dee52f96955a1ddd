#include "couple/friction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flume::couple {

// The highest upward-facing edge of the frictional fixed bodies over each column's centre.
template <class T>
void BedFriction<T>::configure(double x0, double x1, double cell, double spacing,
                               std::span<const dem::RigidBody> bodies,
                               std::span<const ContactParams> params) {
  x0_ = x0, cell_ = cell, spacing_ = spacing;
  nx_ = std::max(1, int(std::ceil((x1 - x0) / cell - 1e-9)));
  top_.assign(std::size_t(nx_), 0.0);
  k_.assign(std::size_t(nx_), 0.0);
  bed_.assign(std::size_t(nx_), Bed{});
  any_ = false;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!(params[b].manning > 0) || bodies[b].motion() != dem::Motion::fixed) continue;
    const dem::PosedShape& shape = bodies[b].posed();
    const std::span<const Vec2> v = shape.vertices();
    const double rs = shape.sphero_radius();
    for (std::size_t e = 0; e < v.size(); ++e) {
      const Vec2 n = shape.edge_normal(int(e));
      if (!(n.y() > 1e-6)) continue;  // vertical faces and undersides
      const Vec2 a = v[e], c = v[(e + 1) % v.size()];
      const double lo = std::min(a.x(), c.x()), hi = std::max(a.x(), c.x());
      for (int i = 0; i < nx_; ++i) {
        const double xc = x0_ + (i + 0.5) * cell_;
        if (xc < lo || xc > hi || hi == lo) continue;
        // the dilated surface lies rs along n from the core's edge: rs / n_z above it
        const double z = a.y() + (c.y() - a.y()) * (xc - a.x()) / (c.x() - a.x()) + rs / n.y();
        Bed& bd = bed_[std::size_t(i)];
        if (z > bd.z) bd = Bed{z, n.y(), -n.x(), params[b].manning}, any_ = true;
      }
    }
  }
}

template <class T>
long BedFriction<T>::apply(mpm::Particles<T, 2>& p, double dt) {
  const std::size_t n = p.size();
  const double s = spacing_;
  auto column = [&](double x) { return std::clamp(int((x - x0_) / cell_), 0, nx_ - 1); };
  // a point belongs to its column's bed if its centre is above the bed less half a spacing (the
  // guard and the projection keep centres a quarter spacing off the surface)
  auto over = [&](const Bed& b, double z) { return b.n > 0 && z > b.z - 0.5 * s; };
  // the water's top over each column's bed (serial: the same for any thread count), and from
  // its depth h (at least one spacing) the column's coefficient
  std::fill(top_.begin(), top_.end(), -std::numeric_limits<double>::infinity());
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t c = std::size_t(column(double(p.x[0][q])));
    const double z = double(p.x[1][q]);
    if (over(bed_[c], z)) top_[c] = std::max(top_[c], z + 0.5 * s);
  }
  for (std::size_t c = 0; c < k_.size(); ++c) {
    const Bed& b = bed_[c];
    const double h = std::max(s, top_[c] - b.z);                          // [m] the column's depth
    k_[c] = b.n > 0 ? kGravity * b.n * b.n / std::pow(h, 4.0 / 3) : 0.0;  // [1/m]
  }
  long pts = 0;
#pragma omp parallel for schedule(static) reduction(+ : pts)
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t c = std::size_t(column(double(p.x[0][q])));
    const Bed& b = bed_[c];
    if (!over(b, double(p.x[1][q]))) continue;
    const double vx = double(p.v[0][q]), vz = double(p.v[1][q]);
    const double ut = vx * b.tx + vz * b.tz;  // [m/s] along the bed
    if (ut == 0) continue;
    // backward Euler, u' = u - dt k |u'| u', solved for |u'| (the positive root)
    const double a = std::abs(ut), u1 = 2 * a / (1 + std::sqrt(1 + 4 * dt * k_[c] * a));
    const double du = std::copysign(a - u1, ut);  // the loss along the bed
    p.v[0][q] = T(vx - du * b.tx);
    p.v[1][q] = T(vz - du * b.tz);
    ++pts;
  }
  return pts;
}

template class BedFriction<float>;
template class BedFriction<double>;

}  // namespace flume::couple
