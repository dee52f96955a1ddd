// Bed friction: the shear stress of a fixed body's surface on the water sliding over it, for
// every scheme (contact key `manning`, Manning's n [s m^-1/3]; 0, the default, is the paper's
// frictionless bed: its tangential dashpot g_t = 5e-6 kg/s holds no measurable stress).
//
// The law is Manning's (Chow 1959, "Open-channel hydraulics", Eq. 5-6, written as a bed stress;
// the bed-friction term of the nonlinear shallow-water equations used for run-up, e.g. Kobayashi
// et al. 1987, J. Waterway Port Coastal Ocean Eng. 113(5)):
//     tau_b = rho g n^2 |u| u / h^(1/3),
// u the water's velocity along the bed relative to it, h the local depth of water over the bed.
// A laminar or log-law wall function would need the boundary layer resolved or its thickness
// modelled; the quadratic law needs only the depth, holds from the flat bed into the thin uprush
// of a beach (the flow a run-up limit depends on), and n is tabulated for real surfaces (Chow
// 1959, Table 5-6: glass 0.009-0.013, finished concrete 0.011-0.013, smooth wood 0.010-0.012).
//
// The stress acts on the whole water column over the bed, as the depth-averaged (shallow-water)
// law it is: each point in a cell column over a frictional bed has its velocity along the bed
// change by dv/dt = -g n^2 |u| u / h^(4/3), h the column's depth of water over the bed (the top
// of its highest point, centre plus s/2, less the bed; at least one point spacing s), so the
// column of mass rho h loses tau_b per unit of bed. A stress on the bottom layer of points alone
// does not converge: the layers above it slide on over the braked one (the model has no
// turbulent shear to pass the stress up), and the finer the points, the more of a film runs on
// (at H/d 0.3 on the 1:19.85 beach, R/d 0.45 / 0.48 / 0.57 at dx 0.02 / 0.01 / 0.005 with the
// bottom layer braked). In the uprush the film is boundary layer through its depth; in deep
// water the law's deceleration is negligible (1e-2 m/s^2 at 1 m/s under 0.2 m, n = 0.01).
//
// The bed is the upward-facing surface (n_z > 0) of a fixed body with n > 0, the highest over
// the column's centre, dilated by the body's sphero radius: beds and slopes, a seawall's crest.
// Vertical faces and undersides take no friction. The step solves the law implicitly (backward
// Euler, exactly for |u|), so it never reverses u and stays stable however thin the film. It
// applies after G2P, to the points' velocities, which the next P2G hands to the grid; the bed's
// reaction is not added to the body's loads (forces.csv): at n = 0.01 and 1 m/s under 0.1 m of
// water it is 2 Pa, against the thousands of Pascals of the pressure. Free bodies take no
// friction (scene error), nor does a piston (its beds would move).
#pragma once

#include <span>
#include <vector>

#include "couple/coupling.hpp"
#include "dem/rigid_body.hpp"
#include "mpm/particles.hpp"

namespace flume::couple {

template <class T>
class BedFriction {
 public:
  // x0, x1 [m]: the flume's ends; cell [m]: the column width the depth is read over; spacing
  // [m]: the point spacing s. The beds are the fixed bodies' (params per body): they never move.
  void configure(double x0, double x1, double cell, double spacing,
                 std::span<const dem::RigidBody> bodies, std::span<const ContactParams> params);
  // false when no fixed body has n > 0: apply() has nothing to do
  bool any() const { return any_; }
  // the step's friction on the points' velocities; returns the points it slowed
  long apply(mpm::Particles<T, 2>& p, double dt);

 private:
  double x0_ = 0, cell_ = 1, spacing_ = 1;
  int nx_ = 1;
  bool any_ = false;
  struct Bed {
    double z = -1e300;      // [m] the bed's surface over the column's centre (none: -1e300)
    double tx = 1, tz = 0;  // its tangent, pointing +x
    double n = 0;           // [s/m^(1/3)] its Manning n
  };
  std::vector<Bed> bed_;     // per column
  std::vector<double> top_;  // [m] per column: the highest point's top over the bed
  std::vector<double> k_;    // [1/m] per column: g n^2 / h^(4/3), du/dt = -k |u| u
};

extern template class BedFriction<float>;
extern template class BedFriction<double>;

}  // namespace flume::couple
