// MPM <-> SDEM contact: water points against spheropolygon bodies (Ren et al. Sec. 3.3).
//
// Detection (Sec. 3.3.1). A body reaches the water only within its bounding circle
// R = r_dem + r_sphero + r_extend. The paper lets that circle select grid nodes and the nodes
// select candidate points; here the points are already sorted into grid blocks, so the circle's
// box selects blocks and every point in them is a candidate: the same candidates or more, the same
// forces. For each candidate the nearest point of the body's core polygon gives the distance d and
// the outward normal n, and the overlap is
//     delta = r_sphero + r_mpm - d,                           (Sec. 3.3.1)
// r_mpm the radius of the circle with the area of the point's GIMP domain (spacing / sqrt(pi)).
//
// Force (Eqs. 28-29): a linear spring-dashpot along the normal and a dashpot along the tangent,
// no tangential spring:
//     F_n = (k_n delta - g_n v_n) n,   F_t = -g_t v_t,
// v the point's velocity relative to the body's material at the contact point, v_n = v . n.
// The normal force never pulls (F_n >= 0): water does not stick to walls. The point receives F as
// an external force (Eq. 12); the body receives -F at the contact point, as force and torque.
//
// Leaks. A point whose centre lies inside the core polygon has got through the contact layer;
// it is counted (the hard cases assert none) and still pushed out. The spring alone cannot
// promise that: its reach is r_sphero + r_mpm (7.6 mm at dx 0.02 m) and a point that comes in
// faster than the spring stops it within that reach (v / omega, omega = sqrt(k_n / m), 4.6 mm
// at 2 m/s with the paper's k_n), or is pressed on by the water behind it, ends in the core.
//
// Guard (not in the paper; contact key `guard`, on by default). After G2P, a point whose centre
// has come closer to the core than the body's surface (d < r_sphero: the water point is in the
// solid) is put back on the surface along the normal, and its velocity relative to the body
// loses its inward normal part (an inelastic impact, as at the flume's walls). The momentum it
// loses, m dv, goes to the body as the impulse -m dv over the step at the contact point, so the
// body's forces stay the reaction of the water's (in its motion, and in forces.csv with the
// contact at the output time, Solver::sense). The guard does nothing while the spring holds
// the points (d >= r_sphero: overlaps below r_mpm): scenes/runup_wall.lua at its defaults gives
// the same run-up and forces to the last digit with and without it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dem/rigid_body.hpp"
#include "mpm/engine.hpp"

namespace flume::couple {

// Contact constants of one body with the water (Ren et al. Eqs. 28-29), per metre of width: the
// paper's constants divided by the slab thickness they refer to (sim/model.cpp resolves them).
struct ContactParams {
  double sphero_radius = 0;  // [m] the body's dilation radius
  double kn = 0;             // [N/m per m] normal stiffness
  double gn = 0;             // [kg/s per m] normal damping
  double gt = 0;             // [kg/s per m] tangential damping
  bool guard = true;         // keep the points' centres out of the body (the guard above)
  double manning = 0;        // [s/m^(1/3)] bed friction, Manning's n (couple/friction.hpp)
};

// What one body felt this step: the coupler's contact report. The solver leaves it in the state
// (State::loads, at State::loads_t); the sensors in src/probe read it (the run-up after every
// step, Probes::sense; forces, pressures and bodies at output times).
struct BodyContact {
  Vec2 force{0, 0};       // [N/m] sum of coupling forces on the body
  double torque = 0;      // [N m/m] about its centroid
  int contacts = 0;       // points in contact
  double top = 0;         // [m] highest point of its surface that the water wets (a point within
                          //     one spacing of it: its foot raised by half its extent along the
                          //     surface times |n_x|; a vertical face's water top, where the
                          //     water's volume ends, Coupler::volume_top); NaN if none
  long long leaks = 0;    // points inside its core polygon
  long long guarded = 0;  // points the guard put back on its surface (this step)
  // its contacts: the point forces [first, first + count) of the step's list (pressure sensors
  // read them)
  std::size_t first = 0, count = 0;
};

// One point the guard put back on a body's surface: where, and the impulse it got (the body
// gets minus that). The pressure sensors read them (probe/pressures.hpp).
struct GuardHit {
  double x, z;    // [m] the point's new place, on the body's dilated surface
  double ix, iz;  // [N s/m] the impulse on the point, m dv
};

template <class T>
class Coupler {
 public:
  // r_point [m]: the contact radius of a point; r_extend [m]: the extra search margin;
  // point_half [m]: half the point spacing (a point's top above its centre, for run-up);
  // wet [m]: a point whose centre is within this of a body's surface touches it (run-up).
  Coupler(double r_point, double r_extend, double point_half, double wet)
      : r_point_(r_point), r_extend_(r_extend), half_(point_half), wet_(wet) {}

  // Computes the contacts of every point with every body (bodies[i] with params[i]): the forces
  // on the points go to `point_forces` (replaced), each body's share to `out` (replaced) and to
  // the body's force accumulators. `touch`, if not null, gets 1 for each point in contact.
  void compute(const mpm::Engine<T>& mpm, std::span<dem::RigidBody> bodies,
               const std::vector<ContactParams>& params, std::vector<mpm::PointForce>& point_forces,
               std::vector<BodyContact>& out, std::vector<std::uint8_t>* touch);

  // The guard (header), after G2P moved the points with the step dt [s]: every point of a guarded
  // body within its surface is put back on it, its inward normal velocity relative to the body
  // removed, and the engine told (Engine::moved_after_g2p). The body gets the reaction: in its
  // force accumulators and in out[b] (replaced: force, torque and guarded; the rest zero), the
  // guard's share of the water's load at the step's new positions; each moved point is appended
  // to hits[b] when `hits` is not null. Returns the points moved.
  long long guard(mpm::Engine<T>& mpm, std::span<dem::RigidBody> bodies,
                  const std::vector<ContactParams>& params, double dt,
                  std::vector<BodyContact>& out, std::vector<std::vector<GuardHit>>* hits);

 private:
  double r_point_, r_extend_, half_, wet_;
  struct Hit {
    std::uint32_t point;
    double fx, fz;  // force on the point
    double cx, cz;  // contact point (on the core boundary)
    double ax, az;  // where the traction acts on the water (the dilated surface)
    double top;     // point top elevation
    double foot;    // [m] elevation of its foot on the body's surface
    double nx, nz;  // the surface's outward normal there
    bool leak;
    bool contact;  // in contact (else only wet: within reach for the run-up)
  };
  struct Push {
    std::uint32_t point;
    double x, z;    // new position [m]
    double vx, vz;  // new velocity [m/s]
    double ix, iz;  // impulse on the point, m dv [N s/m]
    double cx, cz;  // contact point on the core boundary
  };
  // [m] how far from the point p, along the body's surface upwards (the unit vector t), the
  // water's volume ends: where the points' volume density, smoothed with a quadratic B-spline of
  // two spacings and normalised by the part of the kernel outside the body, falls to 1/2; NaN
  // where it is below 1/2 at p (a film or a drop thinner than the kernel)
  double volume_top(const mpm::Engine<T>& mpm, const dem::PosedShape& shape, const Vec2& p,
                    const Vec2& t);
  std::vector<double> near_;  // volume_top's neighbours: x, z, volume
  // the point blocks whose points can lie within the box [x0, x1] x [z0, z1] (to candidates_)
  void select_blocks(const mpm::Engine<T>& mpm, double x0, double x1, double z0, double z1);
  std::vector<int> candidates_;              // point-block indices near the body
  std::vector<std::vector<Push>> pushes_;    // guard moves per candidate block
  std::vector<std::uint32_t> moved_;         // the points the guard moved this step
  std::vector<std::vector<Hit>> per_block_;  // hits per candidate block
};

extern template class Coupler<float>;
extern template class Coupler<double>;

}  // namespace flume::couple
