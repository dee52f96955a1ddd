#include "wave/solitary.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"

namespace flume::wave {

namespace {

// sech that returns 0 instead of overflowing far from the crest.
double sech(double a) {
  const double ch = std::cosh(a);
  return std::isfinite(ch) ? 1.0 / ch : 0.0;
}

}  // namespace

std::string_view to_string(Order order) {
  switch (order) {
    case Order::first:
      return "first";
    case Order::second:
      return "second";
    case Order::third:
      return "third";
  }
  return "?";
}

SolitaryWave::SolitaryWave(double height, double depth) : height_(height), depth_(depth) {
  // the negated comparisons also reject NaN
  if (!(depth > 0) || !std::isfinite(depth))
    throw InputError("solitary.depth: expected a still-water depth > 0 m, got " +
                     format("%g", depth));
  if (!(height > 0) || !std::isfinite(height))
    throw InputError("solitary.height: expected a wave height > 0 m, got " + format("%g", height));
  // (a hair of slack so that H = kMaxHeightToDepth * d itself passes despite rounding)
  if (!(height / depth <= kMaxHeightToDepth * (1 + 1e-12)))
    throw InputError(
        "solitary.height: expected height/depth <= " + format("%g", kMaxHeightToDepth) +
        " (the highest steady solitary wave flume generates), got " + format("%g", height) +
        " m / " + format("%g", depth) + " m = " + format("%g", height / depth));
  // KdV wavenumber, k = sqrt(3H/(4d^3))
  k_ = std::sqrt(3.0 * height / (4.0 * depth * depth * depth));
}

double SolitaryWave::decay(Order order) const {
  const double e = eps();
  // Grimshaw (1971): alpha = sqrt(3 eps/4)(1 - 5/8 eps + 71/128 eps^2), A = alpha xi / d;
  // k d = sqrt(3 eps/4) is its leading term
  switch (order) {
    case Order::first:
      return k_;
    case Order::second:
      return k_ * (1.0 - 5.0 / 8.0 * e);
    case Order::third:
      return k_ * (1.0 - 5.0 / 8.0 * e + 71.0 / 128.0 * e * e);
  }
  return k_;
}

double SolitaryWave::celerity(Order order) const {
  const double e = eps();
  const double c0 = std::sqrt(kGravity * depth_);  // linear long-wave speed [m/s]
  switch (order) {
    // KdV: c = sqrt(gd)(1 + eps/2)
    case Order::first:
      return c0 * (1.0 + 0.5 * e);
    // Fenton (1972), Grimshaw (1971): c^2/(gd) = 1 + eps - eps^2/20 - 3/70 eps^3
    case Order::second:
      return c0 * std::sqrt(1.0 + e - e * e / 20.0);
    case Order::third:
      return c0 * std::sqrt(1.0 + e - e * e / 20.0 - 3.0 / 70.0 * e * e * e);
  }
  return c0;
}

double SolitaryWave::celerity_boussinesq() const {
  // Boussinesq (1872), as used by Goring (1978): c = sqrt(g (d + H))
  return std::sqrt(kGravity * (depth_ + height_));
}

double SolitaryWave::eta(double xi, Order order) const {
  const double e = eps();
  const double s = sech(decay(order) * xi);
  const double s2 = s * s;
  if (order == Order::first) return height_ * s2;  // eta = H sech^2(k xi)
  const double q2 = 1.0 - s2;                      // tanh^2 = 1 - sech^2
  // Grimshaw (1971): eta/d = eps s^2 - 3/4 eps^2 s^2 q^2 + eps^3 (5/8 s^2 q^2 - 101/80 s^4 q^2);
  // second order (Laitone 1960) stops at eps^2
  const double e3 = order == Order::third ? e * e * e : 0.0;
  const double r = e * s2 - 0.75 * e * e * s2 * q2 + e3 * (5.0 / 8.0 - 101.0 / 80.0 * s2) * s2 * q2;
  return depth_ * r;
}

Vec2 SolitaryWave::velocity(double xi, double z, Order order) const {
  const double e = eps();
  if (order == Order::first) {
    // depth-uniform u = c eta/(d+eta), the flux c eta of a permanent wave spread over the depth
    // (Goring 1978); w = -z du/dx from continuity with w = 0 on the bed, where
    // du/dx = c d/(d+eta)^2 eta' and eta' = -2 k eta tanh(k xi)
    const double c = celerity(Order::first);
    const double h = eta(xi, Order::first);
    const double u = c * h / (depth_ + h);
    const double w =
        z * c * depth_ / ((depth_ + h) * (depth_ + h)) * 2.0 * k_ * h * std::tanh(k_ * xi);
    return {u, w};
  }
  // Grimshaw (1971, J. Fluid Mech. 46, 611-622) third order; second order (Laitone 1960) drops
  // the eps^3 brackets. s = sech A, q = tanh A, A = alpha xi/d, Z = z/d.
  const double a = decay(order) * xi;
  const double s = sech(a), q = std::tanh(a);
  const double s2 = s * s, s4 = s2 * s2, s6 = s4 * s2;
  const double Z = z / depth_, Z2 = Z * Z, Z4 = Z2 * Z2;
  const double e2 = e * e;
  const double e3 = order == Order::third ? e2 * e : 0.0;
  const double c0 = std::sqrt(kGravity * depth_);

  // u/sqrt(gd) = eps s^2 - eps^2 [-1/4 s^2 + s^4 + Z^2 (3/2 s^2 - 9/4 s^4)]
  //   - eps^3 [19/40 s^2 + 1/5 s^4 - 6/5 s^6 + Z^2 (-3/2 s^2 - 15/4 s^4 + 15/2 s^6)
  //            + Z^4 (-3/8 s^2 + 45/16 s^4 - 45/16 s^6)]
  const double u2 = -0.25 * s2 + s4 + Z2 * (1.5 * s2 - 2.25 * s4);
  const double u3 = 19.0 / 40.0 * s2 + 0.2 * s4 - 1.2 * s6 +
                    Z2 * (-1.5 * s2 - 3.75 * s4 + 7.5 * s6) +
                    Z4 * (-3.0 / 8.0 * s2 + 45.0 / 16.0 * s4 - 45.0 / 16.0 * s6);
  const double u = c0 * (e * s2 - e2 * u2 - e3 * u3);

  // w/sqrt(gd) = sqrt(3 eps) Z q { eps s^2 - eps^2 [3/8 s^2 + 2 s^4 + Z^2 (1/2 s^2 - 3/2 s^4)]
  //   - eps^3 [49/640 s^2 - 17/20 s^4 - 18/5 s^6 + Z^2 (-13/16 s^2 - 25/16 s^4 + 15/2 s^6)
  //            + Z^4 (-3/40 s^2 + 9/8 s^4 - 27/16 s^6)] }
  const double w2 = 3.0 / 8.0 * s2 + 2.0 * s4 + Z2 * (0.5 * s2 - 1.5 * s4);
  const double w3 = 49.0 / 640.0 * s2 - 0.85 * s4 - 3.6 * s6 +
                    Z2 * (-13.0 / 16.0 * s2 - 25.0 / 16.0 * s4 + 7.5 * s6) +
                    Z4 * (-3.0 / 40.0 * s2 + 9.0 / 8.0 * s4 - 27.0 / 16.0 * s6);
  const double w = c0 * std::sqrt(3.0 * e) * Z * q * (e * s2 - e2 * w2 - e3 * w3);
  return {u, w};
}

double SolitaryWave::volume(Order order) const {
  const double e = eps();
  // first order: integral of H sech^2(k xi) = 2H/k = 4 sqrt(H d^3/3)
  if (order == Order::first) return 2.0 * height_ / k_;
  // higher orders, with A = alpha xi/d and the integrals over A of s^2, s^2 q^2, s^4 q^2 being
  // 2, 2/3, 4/15: V = (d^2/alpha)(2 eps - 1/2 eps^2 + 2/25 eps^3); decay() is alpha/d
  const double e3 = order == Order::third ? e * e * e : 0.0;
  return depth_ / decay(order) * (2.0 * e - 0.5 * e * e + 2.0 / 25.0 * e3);
}

double SolitaryWave::half_length(double fraction, Order order) const {
  if (!(fraction > 0 && fraction < 1))
    throw InputError("solitary wave length: expected a fraction of the height in (0, 1), got " +
                     format("%g", fraction));
  // first order in closed form: sech^2(k xi) = fraction
  const double first = std::acosh(1.0 / std::sqrt(fraction)) / k_;
  if (order == Order::first) return first;
  // higher orders: march out from the crest to the first point below fraction * H, then bisect
  const double target = fraction * height_;
  const double step = 0.05 / decay(order);
  double lo = 0.0, hi = step;
  for (int i = 0; eta(hi, order) > target; ++i) {
    if (i > 100000) throw NumericalError("solitary wave length: the profile does not decay");
    lo = hi;
    hi += step;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (eta(mid, order) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double SolitaryWave::wavelength(double fraction, Order order) const {
  return 2.0 * half_length(fraction, order);
}

double SolitaryWave::period(double fraction, Order order) const {
  return wavelength(fraction, order) / celerity(order);
}

double SolitaryWave::piston_stroke() const {
  // Goring (1978): S = 2H/(k d) = sqrt(16 H d/3), the first-order volume over the depth
  return 2.0 * height_ / (k_ * depth_);
}

}  // namespace flume::wave
