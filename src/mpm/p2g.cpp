// P2G: the points' mass, momentum and internal force to the grid (Ren et al. Eqs. 10-12), and
// the external point forces (Eq. 12).
//
// Each occupied block scatters its points into a private tile (the block's nodes and the
// stencil's reach), then adds the tile into the grid. Blocks are taken in four colours one after
// the other: blocks of one colour never share a node, so the sums at every node come in the same
// order for any thread count.
//
// One point's scatter, in order:
//   point_stress         the Cauchy stress sigma = -p I + tau (Eqs. 21-22)
//   scatter_usl / _mls   mass, momentum and force (USL) or the MLS-MPM affine momentum
//   scatter_wall_ghosts  the mirror images of points next to a wall (B-splines only)
//   scatter_j            the mass-weighted J for the grid_j smoothing option
#include <omp.h>

#include <algorithm>
#include <array>

#include "mpm/engine.hpp"
#include "mpm/kernel.hpp"
#include "mpm/simd.hpp"

namespace flume::mpm {

namespace {

using namespace kernel;

// What P2G reads in one step: the grid, time step and point arrays (StepView) and P2G's own
// constants and arrays.
template <class T, class S, bool Apic>
struct Scatter : StepView<T, const T> {
  using Row = simd::Row<T>;
  static constexpr int B = BlockGrid<T, 2>::B;
  static constexpr int SP = S::support;
  static constexpr int TS = kTileStride<T>;
  static constexpr int TW = B + SP - 1;  // tile edge: a block's nodes plus the stencil's reach
  static constexpr int TN = TW * TS;
  static constexpr int kMaxFields = 6;
  using Tile = T[kMaxFields][TN];

  int nf;
  // the flume's walls in grid coordinates, and the band of points that get wall ghosts: those
  // whose mirror image reaches a node inside the walls (support/2 - 1 cells)
  T f_wall[4];
  T band;
  std::array<int, 4> wn;  // wall nodes (Engine::wall_node_)
  int fsv;                // smoothing field or -1
  const T *mass, *vol0;
};

template <class T>
struct Stress {
  T xx, zz, xz;
};

// Cauchy stress sigma = -p I + tau of point i (Eqs. 21-22)
template <class T, class K>
[[gnu::always_inline]] inline Stress<T> point_stress(const K& c, std::uint32_t i) {
  Stress<T> s{-c.pres[i], -c.pres[i], 0};
  if (c.tau) {
    s.xx += c.tau0[i];
    s.zz += c.tau1[i];
    s.xz = c.tau2[i];
  }
  return s;
}

// One point's stencil: base nodes and the weight rows (lane a: node base + a).
template <class T>
struct Stencil {
  simd::Row<T> wx, dwx, wz, dwz;
  int gbx, gbz;
};

// USL (Eqs. 10-12): mass, momentum and the internal force -V sigma grad S; with grad S =
// (dw_a w_b, w_a dw_b) the force is w_b [-V (sxx, sxz) dw_a] + dw_b [-V (sxz, szz) w_a].
// at(f, b): field f, stencil row b of this point's patch of the tile.
template <class T, class K, class At>
[[gnu::always_inline]] inline void scatter_usl(const K& c, std::uint32_t i, const Stencil<T>& st,
                                               T m, T vol, const Stress<T>& s, At at) {
  using Row = typename K::Row;
  const T mvx = m * c.V0[i], mvz = m * c.V1[i];
  const Row mw = m * st.wx;
  const Row pxw = mvx * st.wx, pzw = mvz * st.wx;
  const Row fxa = (-vol * s.xx) * st.dwx, fxb = (-vol * s.xz) * st.wx;
  const Row fza = (-vol * s.xz) * st.dwx, fzb = (-vol * s.zz) * st.wx;
  unroll<K::SP>([&](auto b) {
    const Row wb = simd::lane<b>(st.wz), db = simd::lane<b>(st.dwz);
    T *rm = at(kM, b), *rx = at(kPx, b), *rz = at(kPz, b), *gx = at(kFx, b), *gz = at(kFz, b);
    simd::store(rm, simd::load(rm) + wb * mw);
    simd::store(rx, simd::load(rx) + wb * pxw);
    simd::store(rz, simd::load(rz) + wb * pzw);
    simd::store(gx, simd::load(gx) + (wb * fxa + db * fxb));
    simd::store(gz, simd::load(gz) + (wb * fza + db * fzb));
  });
}

// MLS-MPM: the affine momentum m C plus the stress impulse -dt V sigma D^-1 (Hu et al. 2018,
// Eq. 29), applied to (x_i - x_p). Node (a, b) receives
//   w_a w_b (m v + A (x_i - x_p))  =  w_b [w_a (m v + A_0 dx_a)] + w_b dz_b [w_a A_1]
// with A_0, A_1 the columns of A: two row terms per momentum component.
template <class T, class S, class K, class At>
[[gnu::always_inline]] inline void scatter_mls(const K& c, std::uint32_t i, const Stencil<T>& st,
                                               T fx, T fz, T m, T vol, const Stress<T>& s, At at) {
  using Row = typename K::Row;
  const T mvx = m * c.V0[i], mvz = m * c.V1[i];
  const Row mw = m * st.wx;
  const T kd = T(S::affine_scale) * c.inv_h * c.inv_h;
  const T sc = c.dt * vol * kd;
  const T a00 = m * c.C0[i] - sc * s.xx, a01 = m * c.C1[i] - sc * s.xz;
  const T a10 = m * c.C2[i] - sc * s.xz, a11 = m * c.C3[i] - sc * s.zz;
  const Row dx = (simd::splat(T(st.gbx)) + c.lanes - fx) * c.h;  // x_i - x_p along a row
  const Row dz = (simd::splat(T(st.gbz)) + c.lanes - fz) * c.h;  // z_i - z_p by row
  const Row px = st.wx * (mvx + a00 * dx), qx = st.wx * a01;
  const Row pz = st.wx * (mvz + a10 * dx), qz = st.wx * a11;
  const Row wzdz = st.wz * dz;
  unroll<K::SP>([&](auto b) {
    const Row wb = simd::lane<b>(st.wz), db = simd::lane<b>(wzdz);
    T *rm = at(kM, b), *rx = at(kPx, b), *rz = at(kPz, b);
    simd::store(rm, simd::load(rm) + wb * mw);
    simd::store(rx, simd::load(rx) + (wb * px + db * qx));
    simd::store(rz, simd::load(rz) + (wb * pz + db * qz));
  });
}

// Wall ghosts: a B-spline node a cell inside a wall has part of its support beyond the wall,
// where no water is, so a uniform pressure would push it into the water. The first layer of
// points is mirrored across the wall, carrying its (mirrored) stress, and the mirror's stress
// share goes to the nodes inside the wall. GIMP needs none: its support ends where the point
// domains end. mx, mz: which wall the point is next to on each axis (0 none, 1 low, 2 high).
template <class T, class S, bool Apic, class K>
[[gnu::always_inline]] inline void scatter_wall_ghosts(const K& c, typename K::Tile& tile, int nx0,
                                                       int nz0, const Stencil<T>& st, T fx, T fz,
                                                       int mx, int mz, T vol, const Stress<T>& s) {
  constexpr int SP = K::SP, TS = K::TS;
  const T inv_h = c.inv_h, lp = c.lp;
  const T gx0 = c.f_wall[0], gx1 = c.f_wall[1], gz0 = c.f_wall[2], gz1 = c.f_wall[3];
  const std::array<int, 4>& wn = c.wn;
  const int gbx = st.gbx, gbz = st.gbz;
  T wxs[SP], dwxs[SP], wzs[SP], dwzs[SP];
  S::eval(fx, inv_h, lp, wxs, dwxs);
  S::eval(fz, inv_h, lp, wzs, dwzs);
  // one mirror image. Out of line: a rare path (one layer of points at each wall) kept out of the
  // hot loop, and one that pins where the compiler may fuse its multiply-adds (GCC's default
  // -ffp-contract=fast), so its last bits do not depend on how much of the block is inlined
  auto ghost = [&](bool flip_x, bool flip_z) __attribute__((noinline)) {
    const T gfx = flip_x ? T(2) * (mx == 1 ? gx0 : gx1) - fx : fx;
    const T gfz = flip_z ? T(2) * (mz == 1 ? gz0 : gz1) - fz : fz;
    T gwx[SP], gdwx[SP], gwz[SP], gdwz[SP];
    const int ggx = flip_x ? S::eval(gfx, inv_h, lp, gwx, gdwx) : gbx;
    const int ggz = flip_z ? S::eval(gfz, inv_h, lp, gwz, gdwz) : gbz;
    if (!flip_x) std::copy(wxs, wxs + SP, gwx), std::copy(dwxs, dwxs + SP, gdwx);
    if (!flip_z) std::copy(wzs, wzs + SP, gwz), std::copy(dwzs, dwzs + SP, gdwz);
    // mirrored stress: the shear changes sign under one reflection
    const T gsxz = flip_x != flip_z ? -s.xz : s.xz;
    for (int b = 0; b < SP; ++b) {
      const int k = ggz + b;
      // a mirror across a wall feeds only the nodes inside that wall (the wall's own nodes see
      // only the water side, mass and force alike)
      if (k < gbz || k >= gbz + SP || (flip_z && (k <= wn[2] || k >= wn[3]))) continue;
      for (int a = 0; a < SP; ++a) {
        const int ii = ggx + a;
        if (ii < gbx || ii >= gbx + SP || (flip_x && (ii <= wn[0] || ii >= wn[1]))) continue;
        const int n = (k - nz0) * TS + (ii - nx0);
        if constexpr (Apic) {
          const T w = gwx[a] * gwz[b], cc = -c.dt * vol * T(S::affine_scale) * inv_h * inv_h;
          const T dx = (T(ii) - gfx) * c.h, dz = (T(k) - gfz) * c.h;
          tile[kPx][n] += w * cc * (s.xx * dx + gsxz * dz);
          tile[kPz][n] += w * cc * (gsxz * dx + s.zz * dz);
        } else {
          const T gx = gdwx[a] * gwz[b], gz = gwx[a] * gdwz[b];
          tile[kFx][n] -= vol * (s.xx * gx + gsxz * gz);
          tile[kFz][n] -= vol * (gsxz * gx + s.zz * gz);
        }
      }
    }
  };
  if (mx) ghost(true, false);
  if (mz) ghost(false, true);
  if (mx && mz) ghost(true, true);
}

// grid_j smoothing: mass-weighted J to the nodes; over the nodal mass it is the nodal J (one
// water density: vol0 = m / rho0, so sum w V / sum w vol0 = sum w m J / sum w m)
template <class T, class K, class At>
[[gnu::always_inline]] inline void scatter_j(const K& c, std::uint32_t i, const Stencil<T>& st, T m,
                                             At at) {
  using Row = typename K::Row;
  const Row mjw = (m * (T(1) + c.dJ[i])) * st.wx;
  unroll<K::SP>([&](auto b) {
    T* rj = at(c.fsv, b);
    simd::store(rj, simd::load(rj) + simd::lane<b>(st.wz) * mjw);
  });
}

// One block's points into its tile, then the tile into the (up to) 2x2 blocks it covers
// (same-colour blocks never share one).
template <class T, class S, bool Apic>
[[gnu::always_inline]] inline void scatter_block(const Scatter<T, S, Apic>& c,
                                                 BlockGrid<T, 2>& grid, const PointBlock& pb) {
  using K = Scatter<T, S, Apic>;
  constexpr int B = K::B, TS = K::TS, TN = K::TN, TW = K::TW;
  alignas(64) typename K::Tile tile;
  for (int f = 0; f < c.nf; ++f) std::fill(tile[f], tile[f] + TN, T(0));
  const int bx = grid.block_x(pb.id), bz = grid.block_z(pb.id);
  const int nx0 = bx * B, nz0 = bz * B;
  // wall ghosts can only occur in blocks near a wall: a block's points lie within
  // [n0, n0 + B + 2) cells of its first node
  bool near_wall = false;
  const T* fw = c.f_wall;
  if constexpr (S::kind != ShapeKind::gimp)
    near_wall = T(nx0) - fw[0] < c.band + T(1) || fw[1] - T(nx0 + B + 2) < c.band + T(1) ||
                T(nz0) - fw[2] < c.band + T(1) || fw[3] - T(nz0 + B + 2) < c.band + T(1);

  for (std::uint32_t k = pb.begin; k < pb.end; ++k) {
    const std::uint32_t i = c.order[k];
    const T fx = (c.X0[i] - c.ox) * c.inv_h, fz = (c.X1[i] - c.oz) * c.inv_h;
    Stencil<T> st;
    st.gbx = S::rows(fx, c.inv_h, c.lp, st.wx, st.dwx);
    st.gbz = S::rows(fz, c.inv_h, c.lp, st.wz, st.dwz);
    T* const t0 = &tile[0][0] + (st.gbz - nz0) * TS + (st.gbx - nx0);
    auto at = [=](int f, int b) { return t0 + f * TN + b * TS; };
    const T m = c.mass[i], vol = c.vol0[i] * (T(1) + c.dJ[i]);
    const Stress<T> s = point_stress<T>(c, i);
    if constexpr (Apic)
      scatter_mls<T, S>(c, i, st, fx, fz, m, vol, s, at);
    else
      scatter_usl<T>(c, i, st, m, vol, s, at);
    if constexpr (S::kind != ShapeKind::gimp) {
      const int mx = fx - fw[0] < c.band ? 1 : fw[1] - fx < c.band ? 2 : 0;
      const int mz = fz - fw[2] < c.band ? 1 : fw[3] - fz < c.band ? 2 : 0;
      if (near_wall && (mx | mz)) [[unlikely]]
        scatter_wall_ghosts<T, S, Apic>(c, tile, nx0, nz0, st, fx, fz, mx, mz, vol, s);
    }
    if (c.fsv >= 0) scatter_j<T>(c, i, st, m, at);
  }

  for_each_tile_part(grid, bx, bz, [&](int slot, int sbx, int sbz) {
    for (int f = 0; f < c.nf; ++f)
      tile_part_rows<T, TW, TW - B>(tile[f], grid.field(slot, f), sbx, sbz,
                                    [](const T& t, T& n) { n += t; });
  });
}

}  // namespace

template <class T>
void Engine<T>::p2g(double dt) {
  visit_kernel(cfg_.shape, cfg_.transfer, [&](auto shape, auto apic) {
    p2g_impl<decltype(shape), decltype(apic)::value>(dt);
  });
}

template <class T>
template <class S, bool Apic>
void Engine<T>::p2g_impl(double dt_d) {
  Scatter<T, S, Apic> c;
  c.bind(cfg_, dt_d, pts_, Apic, order_.data());
  c.nf = nf_;
  c.f_wall[0] = (T(cfg_.walls.x0) - c.ox) * c.inv_h;
  c.f_wall[1] = (T(cfg_.walls.x1) - c.ox) * c.inv_h;
  c.f_wall[2] = (T(cfg_.walls.z0) - c.oz) * c.inv_h;
  c.f_wall[3] = (T(cfg_.walls.z1) - c.oz) * c.inv_h;
  c.band = T(0.5) * T(S::support) - T(1);
  c.wn = wall_node_;
  c.fsv = f_sv_;
  c.mass = pts_.mass.data();
  c.vol0 = pts_.vol0.data();

  // the four colours one after the other in one parallel region: blocks of one colour never
  // touch the same nodes, and the barrier between colours orders the sums at every node
#pragma omp parallel
  for (int colour = 0; colour < 4; ++colour) {
    const std::vector<int>& list = colour_[std::size_t(colour)];
    const int nlist = int(list.size());
#pragma omp for schedule(dynamic, 1)
    for (int li = 0; li < nlist; ++li)
      scatter_block(c, grid_, pblocks_[std::size_t(list[std::size_t(li)])]);
  }
}

// --- external point forces -----------------------------------------------------------------

template <class T>
void Engine<T>::add_point_forces(const std::vector<PointForce>& forces, double dt) {
  if (forces.empty()) return;
  const T h = T(cfg_.h), inv_h = T(1) / h, lp = T(cfg_.lp_cells);
  const T ox = T(cfg_.origin.x()), oz = T(cfg_.origin.y());
  const bool apic = cfg_.transfer == TransferKind::apic;
  // flip: into the force field; apic: the impulse dt f into the momentum field (Eq. 12)
  const int fxf = apic ? kPx : kFx, fzf = apic ? kPz : kFz;
  const T scale = apic ? T(dt) : T(1);
  const bool surface = cfg_.contact_spread == ContactSpread::surface;
  visit_shape(cfg_.shape, [&](auto shape_tag) {
    using S = decltype(shape_tag);
    constexpr int SP = S::support;
    for (const PointForce& pf : forces) {
      const std::uint32_t i = pf.point;
      // the point's own weights (where its mass went) ...
      const T fx = (pts_.x[0][i] - ox) * inv_h, fz = (pts_.x[1][i] - oz) * inv_h;
      T wx[SP], dwx[SP], wz[SP], dwz[SP];
      const int gbx = S::eval(fx, inv_h, lp, wx, dwx);
      const int gbz = S::eval(fz, inv_h, lp, wz, dwz);
      // the paper (spread "shape"): the force goes with those weights alone
      T ux[SP], uz[SP];
      std::copy(wx, wx + SP, ux);
      std::copy(wz, wz + SP, uz);
      T norm = 1;
      if (surface) {
        // ... times the grid basis where the traction acts (GIMP's grid basis is the linear
        // hat, GIMP with a vanishing domain), renormalised: the force goes to the nodes at the
        // water's boundary, and only to nodes that hold this point's mass, so no light node is
        // overloaded
        const T ax = (T(pf.ax) - ox) * inv_h, az = (T(pf.az) - oz) * inv_h;
        T sx[SP], sz[SP], tmp[SP];
        const int sbx = S::eval(ax, inv_h, T(1e-6), sx, tmp);
        const int sbz = S::eval(az, inv_h, T(1e-6), sz, tmp);
        T sum_x = 0, sum_z = 0;
        for (int a = 0; a < SP; ++a) {
          const int kx = gbx + a - sbx, kz = gbz + a - sbz;
          ux[a] *= kx >= 0 && kx < SP ? sx[kx] : T(0);
          uz[a] *= kz >= 0 && kz < SP ? sz[kz] : T(0);
          sum_x += ux[a], sum_z += uz[a];
        }
        // a traction point outside the point's stencil cannot happen for a point in contact;
        // fall back to the point's weights if it ever does
        if (!(sum_x > T(0))) std::copy(wx, wx + SP, ux), sum_x = 1;
        if (!(sum_z > T(0))) std::copy(wz, wz + SP, uz), sum_z = 1;
        norm = T(1) / (sum_x * sum_z);
      }
      for (int b = 0; b < SP; ++b)
        for (int a = 0; a < SP; ++a) {
          const long n = grid_.node_index(gbx + a, gbz + b);
          if (n < 0) continue;
          const T w = ux[a] * uz[b] * norm;
          grid_.at(n, fxf) += w * scale * T(pf.fx);
          grid_.at(n, fzf) += w * scale * T(pf.fz);
        }
    }
  });
}

template void Engine<float>::p2g(double);
template void Engine<double>::p2g(double);
template void Engine<float>::add_point_forces(const std::vector<PointForce>&, double);
template void Engine<double>::add_point_forces(const std::vector<PointForce>&, double);

}  // namespace flume::mpm
