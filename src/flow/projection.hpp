// The incompressible (pressure-projection) water of `solver{ scheme = "projection" }`.
//
// One step (Chorin 1968 splitting; the particle-grid form of Bridson 2015, "Fluid Simulation for
// Computer Graphics", 2nd ed., chs. 2-8; for MPM Zhang et al. 2017, JCP 330:92-110):
//   solids()             bodies -> open fraction and velocity of every face (flow/solids.hpp)
//   transfer_to_grid()   APIC P2G (Jiang et al. 2015, ACM TOG 34(4)) onto the staggered grid,
//                        each velocity component with its own shifted quadratic B-spline, and
//                        the points' volume onto the cells (the water fraction)
//   add_forces(dt)       u* = u + dt (g + nu lap u)
//   project(dt)          water cells, the pressure Poisson equation with the ghost-fluid free
//                        surface (Gibou et al. 2002) and face fractions (Batty et al. 2007),
//                        MIC(0)-PCG (flow/pressure.hpp), u = u* - dt/rho grad p
//   extrapolate()        velocities into the air and solid faces near the water
//   transfer_to_points() APIC G2P, points moved with their new velocity, kept out of solids
// and loads(): the pressure on each body integrated over the faces it covers.
//
// The free surface. The water fraction of a cell is the points' volume transferred with the
// quadratic B-spline, over the part of the kernel's reach that is not solid; a cell is water
// where it is at least 1/2. For a plane surface with the points' volume spread uniformly below
// it, the fraction is the B-spline's integral F(s) of the distance s (in cells) from the cell
// centre to the surface, so s = F^-1(fraction) is a signed distance to it, and the surface
// crosses the line between a water and an air cell where s, linear between them, is zero
// (theta = s_w / (s_w - s_a)), to within the points' own noise: the ghost-fluid condition p = 0
// then sits on the surface itself, not at a cell boundary, for any slope of the surface.
// Where a solid is in the kernel's reach, s is the level whose water, filling the kernel's
// open part below it, holds the cell's kernel volume (the open part by height from the cut
// cells' slices, flow/solids.hpp): a bed under the water fills the kernel's lower rows, and the
// fraction over the open part alone would read the surface there up to half a cell low (still
// water then ran up a 1:15 beach at 0.19 m/s). A wall beside the water only scales the kernel,
// and s is the plain relation's of vol / open share, as without the slices. A cut cell takes
// the larger of the two distances (Projection::surface_distance): under a body's bottom the
// fraction over the open part is the one to trust. A cell is water where its distance is >= 0.
//
// Volume. A divergence-free grid velocity does not keep the points' density: they cluster or
// spread (a solitary wave running up a wall left the water near it 5-8 % denser, and the
// surface as much lower). A second solve with the same operator gives a velocity s with
// div s = gain (f - 1)/dt in the water cells away from the surface (f the water fraction; the
// target of Losasso et al. 2008, IEEE TVCG 14(4)); it moves the points (x += dt (v + s)) but is
// not part of their velocity or of the pressure, so the loads and the momentum stay those of
// the incompressible flow (the position-level density correction of Kugelstadt et al. 2019,
// IEEE TVCG, "Implicit density projection for volume conserving liquids").
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/binary.hpp"
#include "core/vec.hpp"
#include "dem/rigid_body.hpp"
#include "flow/mac_grid.hpp"
#include "flow/pressure.hpp"
#include "flow/solids.hpp"
#include "mpm/particles.hpp"

namespace flume::flow {

struct FlowConfig {
  double h = 0.01;                        // [m] cell size
  double x0 = 0, x1 = 1, z0 = 0, z1 = 1;  // [m] the flume box (closed walls, bed and lid)
  double rho0 = 1000;                     // [kg/m^3]
  double viscosity = 1e-3;                // [Pa s]; 0 = inviscid
  Vec2 gravity{0, -kGravity};             // [m/s^2]
  double spacing = 0.005;                 // [m] point spacing
  double tolerance = 1e-6;                // [-] PCG max-norm residual relative to the rhs
  int max_iterations = 2000;
  double density_gain = 0.1;  // [-] share of a cell's volume error removed per step
  double theta_min = 1e-2;    // [-] smallest distance to the surface, in cells
  // [-] 0 = APIC (Jiang et al. 2015); f > 0 = FLIP: the points keep their own velocity plus the
  // grid's increment, blended with the grid velocity (PIC) by 1 - f (Zhu & Bridson 2005)
  double flip = 0;
};

struct FlowStats {
  double max_speed = 0;  // [m/s] fastest point after the step
  long fast_point = -1;
  long bad_point = -1;  // first point with a non-finite value
  std::string bad_what;
  SolveStats solve;
  SolveStats volume_solve;  // the volume correction's solve (0 iterations when off)
  int water_cells = 0;
  double water_area = 0;  // [m^2] the points' volume, each cell counted at most full
  double max_div = 0;     // [1/s] largest |div u| of the projected velocity over water cells,
                          //       less its volume-correction target
  long pushed = 0;        // points put back out of a solid this step
};

// A free body's velocity change from the water's pressure over one projection.
struct BodyKick {
  Vec2 dv{0, 0};      // [m/s] dt F / m
  double domega = 0;  // [rad/s] dt M / I
};

struct FlowLoad {
  Vec2 force{0, 0};   // [N/m] pressure force of the water on the body
  double torque = 0;  // [N m/m] about the body's centroid
};

template <class T>
class Projection {
 public:
  using Points = mpm::Particles<T, 2>;

  void configure(const FlowConfig& cfg);
  const FlowConfig& config() const { return cfg_; }
  bool configured() const { return g_.nx > 0; }

  // --- phases of the step ---
  void solids(std::span<const dem::RigidBody> bodies);
  void transfer_to_grid(const Points& p);
  void add_forces(double dt);
  // The free bodies that project() moves with the water (two-way coupled, pressure.hpp's
  // BodyCoupling): their velocity at the start of project() must be the one they would have
  // without the water (v + dt (g + other forces)), the velocity solids() put on their faces.
  void couple(std::span<const dem::RigidBody> bodies);
  void project(double dt);
  // per body (bodies' order) the velocity change of the last project(); zero if not free
  const std::vector<BodyKick>& kicks() const { return kicks_; }
  void extrapolate();
  void transfer_to_points(Points& p, double dt, std::span<const dem::RigidBody> bodies);

  // The pressure force and moment of the water on each body (bodies' order), from the last
  // projection: p of each water cell times the part of its faces the body covers.
  void loads(std::span<const dem::RigidBody> bodies, std::vector<FlowLoad>& out) const;

  // The grid velocity at (x, z) (quadratic B-spline of the valid faces, renormalised); false
  // where no valid face is in reach.
  bool velocity_at(double x, double z, Vec2& v) const;
  // [Pa] at (x, z): bilinear in the cell pressures (0 in air)
  double pressure_at(double x, double z) const;
  // [Pa] the mean pressure on the part z0 <= z <= z1 of the faces of body `body` that the water
  // pushes in direction (dir, 0) (dir = +1: a face looking to -x, the water on its left): each
  // water cell's pressure times the part of its face the body covers and the part of the face
  // inside [z0, z1], over z1 - z0; as loads() integrates it, so sensors tiling a face sum to the
  // face's share of the force. NaN for a window of no length.
  double face_pressure(int body, int dir, double z0, double z1) const;

  const FlowStats& stats() const { return stats_; }
  const MacGrid& grid() const { return g_; }
  const std::vector<std::uint8_t>& water() const { return water_; }
  // [Pa] per cell (0 outside the water)
  const std::vector<double>& cell_pressure() const { return pcell_; }
  std::size_t bytes() const;

  // Restart files: what carries from step to step (the pressure and the volume correction's
  // potential, the solves' warm starts); everything else is rebuilt from the points each step.
  void save(ByteWriter& w) const;
  void load(ByteReader& r);

 private:
  void sort_strips(const Points& p);
  double surface_distance(long c) const;
  double theta(long water, long air) const;
  // the kernel's open part by height (kProfile slices, projection.cpp), and the cut distance
  static constexpr int kProfile = 3 * CutSlices::kSubLayers;
  void open_profile(int i, int k, double* W) const;
  double cut_distance(std::size_t c) const;
  double volume_target(int i, int k, double dt) const;
  void volume_shift(double dt);
  double face_jump(const std::vector<double>& q, int a, int b) const;

  FlowConfig cfg_;
  MacGrid g_;
  FaceField u_, w_;
  Solids solids_;
  std::vector<double> cell_solid_;   // [-] solid fraction per cell
  CutSlices cut_;                    // the cut cells' solid fraction by slice
  std::vector<std::uint8_t> plain_;  // no solid in the kernel's reach, inside the flume box
  std::vector<double> surf_;         // [cells] the cut distance where not plain
  std::vector<double> open_k_;       // [-] open share of the volume kernel's reach per cell
  std::vector<double> vol_;          // [-] the points' volume per cell area (kernel-weighted)
  std::vector<double> frac_;         // [-] water fraction vol / open_k
  std::vector<std::uint8_t> water_;
  std::vector<int> index_;            // cell -> unknown, or -1
  std::vector<double> pcell_;         // [Pa]
  std::vector<double> pvec_;          // [Pa] unknowns (warm start)
  std::vector<double> qcell_, qvec_;  // [Pa] the volume correction's potential (warm start)
  SolveStats shift_solve_;
  struct FreeBody {
    const dem::RigidBody* body;  // at its pose at t until the step moves it, after project()
    int index;                   // in the bodies' order
    Vec2 f_static{0, 0};         // [N/m] the hydrostatic offsets of its faces (surface_offset)
    double m_static = 0;         // [N m/m]
  };
  double surface_offset(const dem::RigidBody& b, double xc, double zc, double nx, double nz) const;
  // A face of a water cell that a body covers: the cell, its centre [m], the body, the part of
  // the face it covers [-], the direction the water pushes through the face, the face's centre.
  struct BodyFace {
    std::size_t cell;
    double xc, zc;
    int body;
    double blocked, nx, nz, fx, fz;
  };
  // fn(BodyFace) for each, cells in row-major order, each cell's faces -x, +x, -z, +z
  template <class Fn>
  void each_body_face(Fn&& fn) const {
    const double h = g_.h;
    for (int k = 0; k < g_.nz; ++k)
      for (int i = 0; i < g_.nx; ++i) {
        const std::size_t c = std::size_t(g_.cell(i, k));
        if (!water_[c]) continue;
        const double xc = g_.x0 + (i + 0.5) * h, zc = g_.z0 + (k + 0.5) * h;
        struct Side {
          const FaceField* F;
          int f;
          double nx, nz, fx, fz;
        };
        const Side sides[4] = {{&u_, g_.uface(i, k), -1, 0, xc - 0.5 * h, zc},
                               {&u_, g_.uface(i + 1, k), 1, 0, xc + 0.5 * h, zc},
                               {&w_, g_.wface(i, k), 0, -1, xc, zc - 0.5 * h},
                               {&w_, g_.wface(i, k + 1), 0, 1, xc, zc + 0.5 * h}};
        for (const Side& s : sides) {
          const int b = s.F->body[std::size_t(s.f)];
          if (b < 0) continue;
          fn(BodyFace{c, xc, zc, b, s.F->blocked[std::size_t(s.f)], s.nx, s.nz, s.fx, s.fz});
        }
      }
  }
  std::vector<FreeBody> free_;
  std::vector<BodyKick> kicks_;
  void couple_rows();
  std::vector<double> ustar_, wstar_;
  PoissonSystem sys_;
  PressureSolver pcg_;
  std::vector<std::uint32_t> strip_pts_;
  std::vector<std::uint32_t> strip_begin_;
  FlowStats stats_;
};

extern template class Projection<float>;
extern template class Projection<double>;

}  // namespace flume::flow
