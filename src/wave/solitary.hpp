// Solitary-wave theory on a flat bed: profile, celerity and particle velocities.
//
// A solitary wave of height H [m] on still water of depth d [m] is one hump of permanent form
// moving at celerity c. Everything here is a function of xi = x - c t - x0, the signed distance
// from the crest [m] (xi > 0 ahead of the crest), and of z, the height above the bed [m].
//
// Three orders of the same expansion in eps = H/d are offered:
//   first  - KdV / Boussinesq: eta = H sech^2(k xi), k = sqrt(3H/(4d^3)), c = sqrt(gd)(1 + eps/2);
//            depth-uniform u = c eta/(d+eta) (Goring 1978, the flux of a permanent wave) and w from
//            continuity with w(0) = 0. This is the wave a piston paddle is programmed to make.
//   second - Laitone (1960): the eps^2 truncation of the third-order series below.
//   third  - Grimshaw (1971), celerity also Fenton (1972), the series exactly as Grimshaw states
//            it (continuity and kinematic surface residuals ~eps^4.5; measured 2-3
//            eps^4.5). The vertical velocity carries a factor sqrt(3 eps) Z q in front of its
//            bracket; a widely copied implementation drops it and flips a sign, so tests check
//            continuity.
// The Boussinesq celerity sqrt(g(d+H)) is the one Goring's paddle trajectory uses.
//
// Crest height: all three profiles give eta(0) = H exactly (at A = 0, sech = 1 and tanh = 0
// make every correction term vanish); the higher orders differ from the first in the decay rate
// alpha and in the shape of the flanks: they are broader and hold more water (third order: 1-8 %
// more than 4 sqrt(H d^3/3) for eps = 0.1-0.7).
//
// Validity: above eps ~ 0.3 the series lose accuracy; the fully nonlinear solution (Tanaka 1986;
// flume computes it in exact_solitary.hpp) is then the reference: at eps = 0.5 the third-order
// celerity is 0.14 % high and its volume 2.4 % low. The series are evaluated as given at any
// allowed eps; at eps = 0.5 the third-order u at still-water level already peaks off the crest
// and, under the crest, is lower there than at the bed, a sign that the series is past its range.
#pragma once

#include <string_view>

#include "core/vec.hpp"

namespace flume::wave {

// Highest H/d a scene may ask for [-]. The limiting solitary wave (a 120-degree crest) has
// H/d = 0.833 (Longuet-Higgins & Fenton 1974; Williams 1981), but the family's mass, energy and
// celerity peak below it, near H/d ~ 0.78-0.80 (Longuet-Higgins & Fenton 1974), and waves past
// the energy maximum are unstable (Tanaka 1986), so a steady wave higher than ~0.78 cannot be
// generated and kept. 0.78 is also McCowan's (1894) breaking criterion, the classic figure.
inline constexpr double kMaxHeightToDepth = 0.78;

// Order of the solitary-wave expansion in eps = H/d.
enum class Order { first, second, third };

// "first", "second", "third".
std::string_view to_string(Order order);

class SolitaryWave {
 public:
  // Throws flume::InputError for height <= 0, depth <= 0 or height/depth > kMaxHeightToDepth.
  SolitaryWave(double height, double depth);

  double height() const { return height_; }        // H [m]
  double depth() const { return depth_; }          // d [m]
  double eps() const { return height_ / depth_; }  // H/d [-]
  // First-order wavenumber k = sqrt(3H/(4d^3)) [1/m] (KdV).
  double k() const { return k_; }
  // Decay rate of the profile with xi [1/m]: k at first order, alpha/d at higher orders
  // (Grimshaw 1971: alpha = sqrt(3 eps/4)(1 - 5/8 eps + 71/128 eps^2), truncated at eps^2 for
  // second order).
  double decay(Order order) const;

  // Celerity [m/s]. first: KdV sqrt(gd)(1 + eps/2); second/third: Fenton (1972) / Grimshaw (1971)
  // c = sqrt(gd) sqrt(1 + eps - eps^2/20 - 3/70 eps^3), truncated at eps^2 for second order.
  double celerity(Order order) const;
  // Boussinesq celerity sqrt(g(d + H)) [m/s], used by Goring's (1978) paddle trajectory.
  double celerity_boussinesq() const;

  // Free-surface elevation above still water [m] at distance xi [m] from the crest.
  double eta(double xi, Order order) const;

  // Particle velocity (u, w) [m/s] in the fixed frame at distance xi [m] from the crest and height
  // z [m] above the bed; meaningful for 0 <= z <= d + eta(xi).
  Vec2 velocity(double xi, double z, Order order) const;

  // Volume above still water per unit width, the integral of eta over xi [m^2]. First order:
  // 4 sqrt(H d^3/3); higher orders: the exact integral of their profile,
  // (d^2/alpha)(2 eps - eps^2/2 + 2/25 eps^3) at third order (eps^3 term dropped at second).
  double volume(Order order) const;

  // Distance from the crest [m] at which eta has fallen to fraction * H (0 < fraction < 1), a
  // measure of the wave's half-length for sizing a flume; first order: acosh(fraction^-1/2) / k.
  // Throws flume::InputError for a fraction outside (0, 1).
  double half_length(double fraction = 0.01, Order order = Order::first) const;
  // Effective wavelength 2 half_length [m] and the time it takes to pass a point [s].
  double wavelength(double fraction = 0.01, Order order = Order::first) const;
  double period(double fraction = 0.01, Order order = Order::first) const;

  // Stroke of a piston that makes this wave, S = V/d = sqrt(16 H d/3) [m] (Goring 1978): the
  // paddle displaces the wave's volume at still-water depth.
  double piston_stroke() const;

 private:
  double height_;  // H [m]
  double depth_;   // d [m]
  double k_;       // [1/m]
};

}  // namespace flume::wave
