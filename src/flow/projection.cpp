#include "flow/projection.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/bspline.hpp"
#include "core/error.hpp"

namespace flume::flow {
namespace {

// Quadratic B-spline stencil of a point at f (in cells, relative to node 0 of a lattice whose
// nodes sit at integers): nodes base .. base + 2, weights w, offsets d = node - f [cells].
struct Stencil {
  int base;
  double w[3];
  double d[3];
};

inline Stencil stencil(double f) {
  Stencil s;
  s.base = int(std::floor(f - 0.5));
  const double d0 = f - s.base;  // in [0.5, 1.5)
  s.w[0] = 0.5 * (1.5 - d0) * (1.5 - d0);
  s.w[1] = 0.75 - (d0 - 1) * (d0 - 1);
  s.w[2] = 0.5 * (d0 - 0.5) * (d0 - 0.5);
  for (int k = 0; k < 3; ++k) s.d[k] = k - d0;
  return s;
}

// The inverse of the quadratic B-spline's integral on (0, 1), by bisection (monotone; 40 halvings
// of [-1.5, 1.5] reach 3e-12).
double bspline_cdf_inverse(double f) {
  if (f <= 0) return -1.5;
  if (f >= 1) return 1.5;
  double lo = -1.5, hi = 1.5;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (quadratic_bspline_cdf(mid) < f ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// the B-spline's mass in each slice of the kernel's reach, kSubLayers a cell from 1.5 cells
// below the centre (Projection::open_profile's slices)
const std::array<double, 3 * CutSlices::kSubLayers> kSliceMass = [] {
  std::array<double, 3 * CutSlices::kSubLayers> m{};
  for (std::size_t j = 0; j < m.size(); ++j) {
    const double z0 = -1.5 + double(j) / CutSlices::kSubLayers;
    m[j] = quadratic_bspline_cdf(z0 + 1.0 / CutSlices::kSubLayers) - quadratic_bspline_cdf(z0);
  }
  return m;
}();

constexpr int kStrip = 8;  // [cells] strips of P2G that run in parallel (stencils reach 2 cells)

}  // namespace

template <class T>
void Projection<T>::configure(const FlowConfig& cfg) {
  cfg_ = cfg;
  const double h = cfg.h;
  g_.h = h;
  g_.x0 = cfg.x0;
  g_.z0 = cfg.z0;
  g_.nx = std::max(1, int(std::ceil((cfg.x1 - cfg.x0) / h - 1e-9)));
  g_.nz = std::max(1, int(std::ceil((cfg.z1 - cfg.z0) / h - 1e-9)));
  u_.resize(g_.ufaces());
  w_.resize(g_.wfaces());
  const std::size_t nc = std::size_t(g_.cells());
  cell_solid_.assign(nc, 0);
  open_k_.assign(nc, 1);
  vol_.assign(nc, 0);
  frac_.assign(nc, 0);
  water_.assign(nc, 0);
  plain_.assign(nc, 1);
  surf_.assign(nc, 0);
  index_.assign(nc, -1);
  pcell_.assign(nc, 0);
}

template <class T>
void Projection<T>::solids(std::span<const dem::RigidBody> bodies) {
  solids_.update(g_, bodies, u_, w_, cell_solid_, cut_);
  // the open share of each cell's volume kernel: over the 3 x 3 neighbourhood, the B-spline's
  // integral over the open part of each neighbour (open_profile); a kernel with no solid in
  // reach (and inside the flume box) is plain: 1
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g_.nz; ++k)
    for (int i = 0; i < g_.nx; ++i) {
      const std::size_t c = std::size_t(g_.cell(i, k));
      bool plain = i > 0 && i < g_.nx - 1 && k > 0 && k < g_.nz - 1;
      for (int b = -1; b <= 1 && plain; ++b)
        for (int a = -1; a <= 1 && plain; ++a)
          plain = cell_solid_[std::size_t(g_.cell(i + a, k + b))] <= 0;
      plain_[c] = plain;
      if (plain) {
        open_k_[c] = 1;
        continue;
      }
      double W[kProfile];
      open_profile(i, k, W);
      double open = 0;
      for (int m = 0; m < kProfile; ++m) open += W[m] * kSliceMass[std::size_t(m)];
      open_k_[c] = open;
    }
}

// The kernel's open part of cell (i, k) by height: W[m] is the open share (weighted across
// the three columns by the B-spline's cell integrals 1/6, 2/3, 1/6) of slice m of the
// neighbourhood's three rows, kSubLayers a row from the bottom, m = 0 at 1.5 cells below the
// centre. Outside the flume box is solid.
template <class T>
void Projection<T>::open_profile(int i, int k, double* W) const {
  static constexpr double K[3] = {1.0 / 6, 2.0 / 3, 1.0 / 6};
  constexpr int ns = CutSlices::kSubLayers;
  for (int m = 0; m < kProfile; ++m) W[m] = 0;
  for (int b = -1; b <= 1; ++b) {
    const int kk = k + b;
    if (kk < 0 || kk >= g_.nz) continue;
    for (int a = -1; a <= 1; ++a) {
      const int ii = i + a;
      if (ii < 0 || ii >= g_.nx) continue;
      const std::size_t n = std::size_t(g_.cell(ii, kk));
      double* row = W + (b + 1) * ns;
      const int at = cut_.at[n];
      if (at >= 0) {
        const double* sl = &cut_.slices[std::size_t(at) * ns];
        for (int j = 0; j < ns; ++j) row[j] += K[a + 1] * (1 - sl[j]);
      } else {
        const double o = 1 - cell_solid_[n];
        for (int j = 0; j < ns; ++j) row[j] += K[a + 1] * o;
      }
    }
  }
}

// The signed distance s [cells] from the centre of cell c up to a level surface whose water,
// filling the open part of the kernel's reach below it, holds the cell's kernel volume: the
// root of G(s) = vol, G(s) the B-spline's integral over the open part below s (monotone). With
// no solid in reach G is the B-spline's integral F itself, and s = F^-1(vol): the plane-surface
// relation of the header. A bed in reach (solid below the water) is then not mistaken for air,
// and a wall beside it only scales G, as before. -1.5 for no water, 1.5 for a full kernel.
template <class T>
double Projection<T>::cut_distance(std::size_t c) const {
  const double v = vol_[c];
  if (v <= 0) return -1.5;
  const int i = int(c % std::size_t(g_.nx)), k = int(c / std::size_t(g_.nx));
  double W[kProfile];
  open_profile(i, k, W);
  double below = 0;  // G at the bottom of slice m
  for (int m = 0; m < kProfile; ++m) {
    const double part = W[m] * kSliceMass[std::size_t(m)];
    if (part > 0 && below + part >= v) {
      const double z0 = -1.5 + double(m) / CutSlices::kSubLayers;
      const double s = bspline_cdf_inverse(quadratic_bspline_cdf(z0) + (v - below) / W[m]);
      return std::clamp(s, z0, z0 + 1.0 / CutSlices::kSubLayers);
    }
    below += part;
  }
  return 1.5;
}

template <class T>
void Projection<T>::sort_strips(const Points& p) {
  const std::size_t n = p.size();
  const int nstrip = g_.nx / kStrip + 1;
  strip_begin_.assign(std::size_t(nstrip) + 1, 0);
  std::vector<int> s(n);
  for (std::size_t q = 0; q < n; ++q) {
    const int i = int(std::floor((double(p.x[0][q]) - g_.x0) / g_.h));
    s[q] = std::clamp(i / kStrip, 0, nstrip - 1);
    ++strip_begin_[std::size_t(s[q]) + 1];
  }
  for (int k = 0; k < nstrip; ++k) strip_begin_[std::size_t(k) + 1] += strip_begin_[std::size_t(k)];
  strip_pts_.resize(n);
  std::vector<std::uint32_t> fill(strip_begin_.begin(), strip_begin_.end() - 1);
  for (std::size_t q = 0; q < n; ++q) strip_pts_[fill[std::size_t(s[q])]++] = std::uint32_t(q);
}

// APIC P2G (Jiang et al. 2015, Eq. 7 and Sec. 5.3): m_f = sum w m_p, (m u)_f = sum w m_p
// (v_p + C_p (x_f - x_p)), per component on its own face lattice; the points' volume onto the
// cells. Strips of kStrip cells two apart never share a node: even strips in parallel, then odd;
// each node receives its contributions in the same order whatever the thread count.
template <class T>
void Projection<T>::transfer_to_grid(const Points& p) {
  sort_strips(p);
  std::fill(u_.vel.begin(), u_.vel.end(), 0.0);
  std::fill(u_.mass.begin(), u_.mass.end(), 0.0);
  std::fill(w_.vel.begin(), w_.vel.end(), 0.0);
  std::fill(w_.mass.begin(), w_.mass.end(), 0.0);
  std::fill(vol_.begin(), vol_.end(), 0.0);
  const double h = g_.h, inv_h = 1 / h, inv_area = 1 / (h * h);
  const int nstrip = int(strip_begin_.size()) - 1;
  const bool affine = p.has_affine;
  auto scatter = [&](std::uint32_t q) {
    const double xp = (double(p.x[0][q]) - g_.x0) * inv_h, zp = (double(p.x[1][q]) - g_.z0) * inv_h;
    const double m = double(p.mass[q]);
    const double vx = double(p.v[0][q]), vz = double(p.v[1][q]);
    double c00 = 0, c01 = 0, c10 = 0, c11 = 0;
    if (affine)
      c00 = double(p.C[0][q]), c01 = double(p.C[1][q]), c10 = double(p.C[2][q]),
      c11 = double(p.C[3][q]);
    {  // x-faces at (i, k + 1/2)
      const Stencil sx = stencil(xp), sz = stencil(zp - 0.5);
      for (int b = 0; b < 3; ++b) {
        const int k = sz.base + b;
        if (k < 0 || k >= g_.nz) continue;
        for (int a = 0; a < 3; ++a) {
          const int i = sx.base + a;
          if (i < 0 || i > g_.nx) continue;
          const double wm = sx.w[a] * sz.w[b] * m;
          const std::size_t f = std::size_t(g_.uface(i, k));
          u_.mass[f] += wm;
          u_.vel[f] += wm * (vx + (c00 * sx.d[a] + c01 * sz.d[b]) * h);
        }
      }
    }
    {  // z-faces at (i + 1/2, k)
      const Stencil sx = stencil(xp - 0.5), sz = stencil(zp);
      for (int b = 0; b < 3; ++b) {
        const int k = sz.base + b;
        if (k < 0 || k > g_.nz) continue;
        for (int a = 0; a < 3; ++a) {
          const int i = sx.base + a;
          if (i < 0 || i >= g_.nx) continue;
          const double wm = sx.w[a] * sz.w[b] * m;
          const std::size_t f = std::size_t(g_.wface(i, k));
          w_.mass[f] += wm;
          w_.vel[f] += wm * (vz + (c10 * sx.d[a] + c11 * sz.d[b]) * h);
        }
      }
    }
    {  // cell centres: the points' volume
      const Stencil sx = stencil(xp - 0.5), sz = stencil(zp - 0.5);
      const double V = double(p.vol0[q]) * inv_area;
      for (int b = 0; b < 3; ++b) {
        const int k = sz.base + b;
        if (k < 0 || k >= g_.nz) continue;
        for (int a = 0; a < 3; ++a) {
          const int i = sx.base + a;
          if (i < 0 || i >= g_.nx) continue;
          vol_[std::size_t(g_.cell(i, k))] += sx.w[a] * sz.w[b] * V;
        }
      }
    }
  };
  for (int parity = 0; parity < 2; ++parity) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int s = parity; s < nstrip; s += 2)
      for (std::uint32_t k = strip_begin_[std::size_t(s)]; k < strip_begin_[std::size_t(s) + 1];
           ++k)
        scatter(strip_pts_[k]);
  }
  for (std::size_t f = 0; f < u_.vel.size(); ++f)
    u_.vel[f] = u_.mass[f] > 0 ? u_.vel[f] / u_.mass[f] : 0.0;
  for (std::size_t f = 0; f < w_.vel.size(); ++f)
    w_.vel[f] = w_.mass[f] > 0 ? w_.vel[f] / w_.mass[f] : 0.0;
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < vol_.size(); ++c) {
    frac_[c] = open_k_[c] > 1e-3 ? vol_[c] / open_k_[c] : 0.0;
    // a full kernel's distance is 1.5 whatever the solid (surface_distance takes the larger)
    surf_[c] = plain_[c] ? 0.0 : frac_[c] >= 1 ? 1.5 : cut_distance(c);
  }
  if (cfg_.flip > 0) u_.prev = u_.vel, w_.prev = w_.vel;
}

// u* = u + dt (g + nu lap u): gravity on every face that carries water, the viscous term
// (explicit, 5-point Laplacian over faces that carry water; stable while dt < h^2 / (4 nu)).
template <class T>
void Projection<T>::add_forces(double dt) {
  const double gx = cfg_.gravity.x() * dt, gz = cfg_.gravity.y() * dt;
  const double nu = cfg_.viscosity / cfg_.rho0;
  auto viscous = [&](FaceField& F, int nx, int nz, auto index, double g) {
    ustar_.assign(F.vel.size(), 0.0);
    const double c = nu * dt / (g_.h * g_.h);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) {
        const std::size_t f = std::size_t(index(i, k));
        if (!(F.mass[f] > 0)) continue;
        double lap = 0;
        if (c > 0) {
          const int nb[4][2] = {{i - 1, k}, {i + 1, k}, {i, k - 1}, {i, k + 1}};
          for (const auto& n : nb) {
            if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= nz) continue;
            const std::size_t e = std::size_t(index(n[0], n[1]));
            if (F.mass[e] > 0) lap += F.vel[e] - F.vel[f];
          }
        }
        ustar_[f] = F.vel[f] + c * lap + g;
      }
    for (std::size_t f = 0; f < F.vel.size(); ++f)
      if (F.mass[f] > 0) F.vel[f] = ustar_[f];
  };
  viscous(
      u_, g_.nx + 1, g_.nz, [&](int i, int k) { return g_.uface(i, k); }, gx);
  viscous(
      w_, g_.nx, g_.nz + 1, [&](int i, int k) { return g_.wface(i, k); }, gz);
}

// The signed distance phi [cells] of cell c's centre to the free surface (> 0 in the water):
// F^-1 of its fraction (the plane-surface relation, see the header); where a solid is in the
// kernel's reach, the larger of that and the cut distance. The cut distance is the one to
// trust over a bed; the fraction, over the open part alone, where the solid is above the water
// (a body's bottom: the water's level there is the body's, not a free surface's, and the points
// kept a quarter spacing off the solid leave its thin open parts short of the level). A cell
// outside the grid (c < 0) is empty.
template <class T>
double Projection<T>::surface_distance(long c) const {
  if (c < 0) return -1.5;
  const std::size_t u = std::size_t(c);
  const double plane = bspline_cdf_inverse(std::min(frac_[u], 1.0));
  return plain_[u] ? plane : std::max(plane, surf_[u]);
}

// The distance, in cells, from a water cell's centre to the free surface towards its air
// neighbour (-1: outside the grid).
template <class T>
double Projection<T>::theta(long water, long air) const {
  const double s_water = surface_distance(water), s_air = surface_distance(air);
  // both within the kernel's reach of the surface: the zero of phi, linear between the centres
  // (Gibou et al. 2002, Eq. 9); a sloping surface crosses a face's line anywhere between them
  // (a water cell's fraction is at least 1/2, so s_water >= 0 but for the bisection's last
  // hair; without it a fraction of exactly 1/2 beside one a hair below divided 0 by 0)
  if (s_water < 1.5 && s_air > -1.5 && s_air < 0) {
    const double s_w = std::max(0.0, s_water);
    return std::clamp(s_w / (s_w - s_air), cfg_.theta_min, 1.0);
  }
  // a full or an empty cell only bounds its distance: the two estimates averaged
  return std::clamp(0.5 * (s_water + 1 + s_air), cfg_.theta_min, 1.0);
}

// Losasso et al. 2008: div u = gain (f - 1) / dt in water cells whose neighbours are all water
// or solid (the surface's own cells are partly full by nature).
template <class T>
double Projection<T>::volume_target(int i, int k, double dt) const {
  if (cfg_.density_gain <= 0) return 0;
  const int nb[4][2] = {{i - 1, k}, {i + 1, k}, {i, k - 1}, {i, k + 1}};
  for (const auto& n : nb) {
    if (n[0] < 0 || n[0] >= g_.nx || n[1] < 0 || n[1] >= g_.nz) continue;
    const std::size_t c = std::size_t(g_.cell(n[0], n[1]));
    if (!water_[c] && cell_solid_[c] < 0.999) return 0;
  }
  const double e = std::clamp(frac_[std::size_t(g_.cell(i, k))] - 1, -0.5, 0.5);
  return cfg_.density_gain * e / dt;
}

// APIC G2P (Jiang et al. 2015, Eqs. 8-10 with D^-1 = 4/h^2 for the quadratic B-spline): each
// component from its own faces, v_p = sum w u_f, C_p = 4/h^2 sum w u_f (x_f - x_p); the point then
// moves with v_p. The affine part C_p is left at zero for a point in open water whose stencil
// reaches a face extrapolated into the air (extrapolate()): those faces hold the mean of their
// known neighbours, a velocity constant away from the surface, and the gradient C_p read from it,
// carried back to the grid by the next P2G, took water out of a travelling wave's crest: a placed
// H/d 0.5 wave lost 4.3 % of its height over 10 m at dx 0.02 m (9 ppc) and 1.4 % at 0.01 m;
// 0.5 % and 0.3 % with C_p = 0 there. (A second solve that made the extrapolated field divergence
// free over the air band brought the points' divergence there from 0.065 to 0.005-0.009 1/s rms,
// and the loss only to 3.8 %; a gradient fitted to the projected faces alone, to 2.6 %.) Where a
// solid cuts a face of the stencil C_p is kept: at a wall it carries the run-up's shear. Kept
// only where every face was projected or is closed, the run-up of an H/d 0.3 wave at dx 0.02 m
// read -1.8 / -0.7 / -1.1 / +4.5 % from Su & Mirie with the wall's face 0, 1/4, 1/2, 3/4 of a
// cell into its cell; kept beside any solid, -2.1 / -1.6 / -2.6 / -2.5 %. A point that the step
// carried into a solid (a thin film, a fast paddle) is put back a quarter spacing outside it and
// keeps no velocity into it.
template <class T>
void Projection<T>::transfer_to_points(Points& p, double dt,
                                       std::span<const dem::RigidBody> bodies) {
  const double h = g_.h, inv_h = 1 / h, dinv = 4 / (h * h) * h;  // (4/h^2) times the offset's h
  const std::size_t n = p.size();
  const double margin = 0.25 * cfg_.spacing;
  const double flip = cfg_.flip;
  const double bx0 = cfg_.x0 + margin, bx1 = cfg_.x1 - margin;
  const double bz0 = cfg_.z0 + margin, bz1 = cfg_.z1 - margin;
  struct Box {
    double x0, x1, z0, z1;
  };
  std::vector<Box> boxes;
  for (const dem::RigidBody& b : bodies) {
    Box bb{1e300, -1e300, 1e300, -1e300};
    const double r = b.posed().sphero_radius() + margin;
    for (const Vec2& v : b.posed().vertices())
      bb.x0 = std::min(bb.x0, v.x() - r), bb.x1 = std::max(bb.x1, v.x() + r),
      bb.z0 = std::min(bb.z0, v.y() - r), bb.z1 = std::max(bb.z1, v.y() + r);
    boxes.push_back(bb);
  }
  double vmax2 = 0;
  long fast = -1, bad = -1, pushed = 0;
#pragma omp parallel
  {
    double my_v2 = 0;
    long my_fast = -1, my_bad = -1, my_pushed = 0;
#pragma omp for schedule(static) nowait
    for (std::size_t q = 0; q < n; ++q) {
      const double xp = (double(p.x[0][q]) - g_.x0) * inv_h,
                   zp = (double(p.x[1][q]) - g_.z0) * inv_h;
      double v[2] = {0, 0}, C[4] = {0, 0, 0, 0}, s[2] = {0, 0};
      for (int comp = 0; comp < 2; ++comp) {
        const FaceField& F = comp == 0 ? u_ : w_;
        const Stencil sx = stencil(comp == 0 ? xp : xp - 0.5);
        const Stencil sz = stencil(comp == 0 ? zp - 0.5 : zp);
        const int ni = comp == 0 ? g_.nx + 1 : g_.nx, nk = comp == 0 ? g_.nz : g_.nz + 1;
        double sv = 0, sw = 0, cx = 0, cz = 0, ss = 0, sd = 0, sdw = 0;
        double air = 0;      // the weight of the faces extrapolated into the air
        bool solid = false;  // a face a solid cuts
        for (int b = 0; b < 3; ++b) {
          const int k = sz.base + b;
          if (k < 0 || k >= nk) continue;
          for (int a = 0; a < 3; ++a) {
            const int i = sx.base + a;
            if (i < 0 || i >= ni) continue;
            const std::size_t f = std::size_t(comp == 0 ? g_.uface(i, k) : g_.wface(i, k));
            if (!F.valid[f]) continue;
            const double wt = sx.w[a] * sz.w[b], uf = F.vel[f];
            sw += wt;
            if (F.valid[f] == 2) air += wt;
            solid = solid || (F.open[f] < 1 && wt > 0);
            sv += wt * uf;
            ss += wt * F.shift[f];
            if (F.mass[f] > 0) sd += wt * (uf - F.prev[f]), sdw += wt;
            cx += wt * uf * sx.d[a];
            cz += wt * uf * sz.d[b];
          }
        }
        if (sw > 0.999) {  // the whole stencil is known
          v[comp] = sv;
          if (air < 1e-3 || solid) {  // and none of it extrapolated into the open air
            C[2 * comp] = dinv * cx;
            C[2 * comp + 1] = dinv * cz;
          }
        } else if (sw > 0) {  // edge of the known field: renormalised, no affine part
          v[comp] = sv / sw;
        } else {  // out of reach of the grid: free flight
          v[comp] = double(p.v[comp][q]) + dt * (comp == 0 ? cfg_.gravity.x() : cfg_.gravity.y());
        }
        s[comp] = ss;
        if (flip > 0 && sdw > 0) {  // FLIP: the point's velocity plus the grid's increment
          const double vf = double(p.v[comp][q]) + sd / sdw;
          v[comp] = flip * vf + (1 - flip) * v[comp];
        }
      }
      double x = double(p.x[0][q]) + dt * (v[0] + s[0]), z = double(p.x[1][q]) + dt * (v[1] + s[1]);
      // out of the solids
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const Box& bb = boxes[b];
        if (x < bb.x0 || x > bb.x1 || z < bb.z0 || z > bb.z1) continue;
        const dem::PosedShape& s = bodies[b].posed();
        const dem::PointQuery qy = s.query(Vec2(x, z));
        const double gap = qy.distance - s.sphero_radius();
        if (gap >= margin) continue;
        x += (margin - gap) * qy.normal.x();
        z += (margin - gap) * qy.normal.y();
        const Vec2 vb = bodies[b].velocity_at(Vec2(x, z));
        const double vn = (v[0] - vb.x()) * qy.normal.x() + (v[1] - vb.y()) * qy.normal.y();
        if (vn < 0) v[0] -= vn * qy.normal.x(), v[1] -= vn * qy.normal.y();
        ++my_pushed;
      }
      // inside the flume box
      if (x < bx0) x = bx0, v[0] = std::max(v[0], 0.0);
      if (x > bx1) x = bx1, v[0] = std::min(v[0], 0.0);
      if (z < bz0) z = bz0, v[1] = std::max(v[1], 0.0);
      if (z > bz1) z = bz1, v[1] = std::min(v[1], 0.0);
      if (!std::isfinite(x) || !std::isfinite(z) || !std::isfinite(v[0]) || !std::isfinite(v[1])) {
        if (my_bad < 0) my_bad = long(q);
      }
      p.x[0][q] = T(x);
      p.x[1][q] = T(z);
      p.v[0][q] = T(v[0]);
      p.v[1][q] = T(v[1]);
      if (p.has_affine)
        for (int c = 0; c < 4; ++c) p.C[std::size_t(c)][q] = T(C[c]);
      p.vort[q] = T(C[2] - C[1]);
      p.pressure[q] = T(pressure_at(x, z));
      const double v2 = v[0] * v[0] + v[1] * v[1];
      if (v2 > my_v2) my_v2 = v2, my_fast = long(q);
    }
#pragma omp critical
    {
      if (my_v2 > vmax2 || (my_v2 == vmax2 && my_fast >= 0 && (fast < 0 || my_fast < fast)))
        vmax2 = my_v2, fast = my_fast;
      if (my_bad >= 0 && (bad < 0 || my_bad < bad)) bad = my_bad;
      pushed += my_pushed;
    }
  }
  stats_.max_speed = std::sqrt(vmax2);
  stats_.fast_point = fast;
  stats_.bad_point = bad;
  stats_.bad_what = bad >= 0 ? "non-finite position or velocity" : "";
  stats_.pushed = pushed;
}

// The pressure a water cell's face passes to a body is the cell's, taken at its centre; the
// body's surface lies up to a cell further along the face's normal n, and a horizontal surface
// inside a cell would feel the pressure up to half a cell too deep: a floating box's buoyancy
// then jumps as its bottom crosses a cell boundary (at dx 0.01 m, +-6 % of a 0.2 m box's weight,
// and the box floats up to 2 mm off its draft). The hydrostatic difference to the surface,
// rho g . n delta (delta the signed distance from the centre to the dilated surface: negative
// where the centre of a cell that is still water lies inside the solid), is added; it is zero on
// a vertical face, where the force is horizontal.
template <class T>
double Projection<T>::surface_offset(const dem::RigidBody& b, double xc, double zc, double nx,
                                     double nz) const {
  const double gn = cfg_.gravity.x() * nx + cfg_.gravity.y() * nz;
  if (gn == 0) return 0;
  const double delta =
      std::clamp(b.posed().query(Vec2(xc, zc)).distance - b.posed().sphero_radius(), -g_.h, g_.h);
  return cfg_.rho0 * gn * delta;
}

template <class T>
void Projection<T>::loads(std::span<const dem::RigidBody> bodies,
                          std::vector<FlowLoad>& out) const {
  out.assign(bodies.size(), FlowLoad{});
  const double h = g_.h;
  each_body_face([&](const BodyFace& s) {
    const dem::RigidBody& body = bodies[std::size_t(s.body)];
    const double dp = surface_offset(body, s.xc, s.zc, s.nx, s.nz);
    const double a = (pcell_[s.cell] + dp) * h * s.blocked;  // [N/m]
    const Vec2 F(a * s.nx, a * s.nz);
    const Vec2 r = Vec2(s.fx, s.fz) - body.position();
    out[std::size_t(s.body)].force += F;
    out[std::size_t(s.body)].torque += r.x() * F.y() - r.y() * F.x();
  });
}

template <class T>
double Projection<T>::face_pressure(int body, int dir, double z0, double z1) const {
  if (!(z1 > z0)) return std::numeric_limits<double>::quiet_NaN();
  const double h = g_.h;
  const int k0 = std::max(0, int(std::floor((z0 - g_.z0) / h))),
            k1 = std::min(g_.nz - 1, int(std::floor((z1 - g_.z0) / h)));
  double sum = 0;  // [N/m]
  for (int k = k0; k <= k1; ++k) {
    const double zb = g_.z0 + k * h, overlap = std::min(zb + h, z1) - std::max(zb, z0);
    if (!(overlap > 0)) continue;
    for (int i = 0; i < g_.nx; ++i) {
      const std::size_t c = std::size_t(g_.cell(i, k));
      if (!water_[c]) continue;
      // the cell's face in the direction the water pushes
      const std::size_t f = std::size_t(g_.uface(dir > 0 ? i + 1 : i, k));
      if (u_.body[f] != body) continue;
      sum += pcell_[c] * u_.blocked[f] * overlap;
    }
  }
  return sum / (z1 - z0);
}

template <class T>
bool Projection<T>::velocity_at(double x, double z, Vec2& v) const {
  const double xp = (x - g_.x0) / g_.h, zp = (z - g_.z0) / g_.h;
  double out[2];
  for (int comp = 0; comp < 2; ++comp) {
    const FaceField& F = comp == 0 ? u_ : w_;
    const Stencil sx = stencil(comp == 0 ? xp : xp - 0.5);
    const Stencil sz = stencil(comp == 0 ? zp - 0.5 : zp);
    const int ni = comp == 0 ? g_.nx + 1 : g_.nx, nk = comp == 0 ? g_.nz : g_.nz + 1;
    double sv = 0, sw = 0;
    for (int b = 0; b < 3; ++b)
      for (int a = 0; a < 3; ++a) {
        const int i = sx.base + a, k = sz.base + b;
        if (i < 0 || i >= ni || k < 0 || k >= nk) continue;
        const std::size_t f = std::size_t(comp == 0 ? g_.uface(i, k) : g_.wface(i, k));
        if (F.valid[f] != 1) continue;  // projected or solid faces only, not extrapolated
        sw += sx.w[a] * sz.w[b];
        sv += sx.w[a] * sz.w[b] * F.vel[f];
      }
    if (!(sw > 0)) return false;
    out[comp] = sv / sw;
  }
  v = Vec2(out[0], out[1]);
  return true;
}

template <class T>
double Projection<T>::pressure_at(double x, double z) const {
  const double fx = (x - g_.x0) / g_.h - 0.5, fz = (z - g_.z0) / g_.h - 0.5;
  const int i = int(std::floor(fx)), k = int(std::floor(fz));
  const double a = fx - i, b = fz - k;
  double p = 0;
  for (int di = 0; di < 2; ++di)
    for (int dk = 0; dk < 2; ++dk) {
      const int ii = i + di, kk = k + dk;
      if (ii < 0 || ii >= g_.nx || kk < 0 || kk >= g_.nz) continue;
      p += (di ? a : 1 - a) * (dk ? b : 1 - b) * pcell_[std::size_t(g_.cell(ii, kk))];
    }
  return p;
}

template <class T>
std::size_t Projection<T>::bytes() const {
  auto face = [](const FaceField& F) {
    return (F.vel.capacity() + F.mass.capacity() + F.open.capacity() + F.solid_v.capacity() +
            F.blocked.capacity()) *
               sizeof(double) +
           F.body.capacity() * sizeof(int) + F.valid.capacity();
  };
  return face(u_) + face(w_) +
         (cell_solid_.capacity() + open_k_.capacity() + vol_.capacity() + frac_.capacity() +
          surf_.capacity() + cut_.slices.capacity() + pcell_.capacity() + pvec_.capacity() +
          ustar_.capacity()) *
             sizeof(double) +
         (index_.capacity() + cut_.at.capacity()) * sizeof(int) + water_.capacity() +
         plain_.capacity() + sys_.size() * (5 * sizeof(double) + 4 * sizeof(int)) +
         strip_pts_.capacity() * sizeof(std::uint32_t);
}

template <class T>
void Projection<T>::save(ByteWriter& w) const {
  w.put(std::int32_t(g_.nx)), w.put(std::int32_t(g_.nz));
  w.put_vector(pcell_);
  w.put_vector(qcell_);
}

template <class T>
void Projection<T>::load(ByteReader& r) {
  const auto nx = r.get<std::int32_t>(), nz = r.get<std::int32_t>();
  if (nx != g_.nx || nz != g_.nz) r.fail("a pressure grid of another size");
  r.get_vector(pcell_);
  r.get_vector(qcell_);
  if (pcell_.size() != std::size_t(g_.cells()) || qcell_.size() > std::size_t(g_.cells()))
    r.fail("a pressure field of another size");
}

template class Projection<float>;
template class Projection<double>;

}  // namespace flume::flow
