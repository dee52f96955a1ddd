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
// The stress acts on the bottom layer of points: those whose centre lies within one point spacing
// s of the body's surface, each standing for a length s of bed and a mass rho s^2 per metre of
// width, so a point's velocity along the bed changes by dv/dt = -g n^2 |u| u / (h^(1/3) s). The
// step solves that implicitly (backward Euler, solved exactly for |u|), so it never reverses u
// and stays stable however thin the film. The depth h is the water's over the bed at the point:
// the top of the highest point in its cell column (its centre plus s/2) less the bed's height at
// the point's foot, and at least s (a film one point thick). It applies after G2P, to the points'
// velocities, which the next P2G hands to the grid; the bed's reaction is not added to the body's
// loads (forces.csv): at n = 0.01 and 1 m/s over 0.1 m of water it is 2 Pa, against the
// thousands of Pascals of the pressure. Free bodies take no friction (scene error).
#pragma once

#include <span>
#include <vector>

#include "couple/coupling.hpp"
#include "dem/rigid_body.hpp"
#include "mpm/particles.hpp"

namespace flume::couple {

struct FrictionStats {
  long points = 0;       // points in a bottom layer this step
  double max_decel = 0;  // [m/s^2] the largest |dv| / dt
};

template <class T>
class BedFriction {
 public:
  // x0 [m]: the left end of the flume; cell [m]: the column width the depth is read over;
  // spacing [m]: the point spacing s
  void configure(double x0, double x1, double cell, double spacing);
  // true if any body has n > 0 (nothing to do otherwise)
  static bool needed(std::span<const ContactParams> params);
  FrictionStats apply(mpm::Particles<T, 2>& p, std::span<const dem::RigidBody> bodies,
                      std::span<const ContactParams> params, double dt);

 private:
  double x0_ = 0, cell_ = 1, spacing_ = 1;
  int nx_ = 1;
  std::vector<double> top_;  // [m] per column: the highest point's top
};

extern template class BedFriction<float>;
extern template class BedFriction<double>;

}  // namespace flume::couple
