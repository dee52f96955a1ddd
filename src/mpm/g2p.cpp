// G2P: velocities and positions back to the points (Ren et al. Eqs. 15-16), the point update
// (Eqs. 19-23) and, for the next step, each point's block and the health of the step.
//
// Each occupied block gathers its tile from the grid once, then each of its points runs, in
// order (each point read and written once per step):
//   gather_flip / gather_apic   the transfer: velocity, FLIP increment or affine matrix, and
//                               the velocity gradient L from the tile (Eqs. 15-16)
//   update_point                the constitutive update from L: J (Eqs. 19-20), the Tait
//                               pressure (Eq. 23), the viscous stress (Eq. 22), the vorticity
//   block_key                   re-binning: the point's block at its new position
//   check_point                 health: non-finite values, collapsed volume, points that left
//                               the grid; the block's fastest and most compressed point
// and reduce_stats folds the blocks' health into StepStats in block order.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mpm/engine.hpp"
#include "mpm/kernel.hpp"
#include "mpm/simd.hpp"

namespace flume::mpm {

namespace {

using namespace kernel;

enum BadWhat { kOk = 0, kBadX, kBadV, kBadJ, kLeft, kCollapsed };

const char* bad_text(int what) {
  switch (what) {
    case kBadX:
      return "non-finite position";
    case kBadV:
      return "non-finite velocity";
    case kBadJ:
      return "non-finite density";
    case kLeft:
      return "left the grid";
    case kCollapsed:
      return "volume collapsed (J <= 0)";
    default:
      return "";
  }
}

template <class T>
inline bool finite(T a) {
  return std::isfinite(a);
}

// What G2P reads and writes in one step: the grid, time step and point arrays (StepView) and
// G2P's own constants and arrays.
template <class T, class S, bool Apic>
struct Gather : StepView<T, T> {
  using Row = simd::Row<T>;
  static constexpr int B = BlockGrid<T, 2>::B;
  static constexpr int SP = S::support;
  static constexpr int TS = kTileStride<T>;
  static constexpr int TW = B + SP - 1;
  static constexpr int TN = TW * TS;

  bool smooth;  // grid_j smoothing: the tile carries the nodal J
  T flip, pic;  // FLIP fraction and 1 - it (Eq. 15)
  T relax;      // smoothing: the relaxation of a point's own J per step
  T mu;         // [Pa s] viscosity (Eq. 22)
  T pB;         // rho0 Cs^2 / gamma [Pa] (Eq. 23)
  bool gamma7;
  T gamma;
  int src_vx, src_vz;  // grid fields of the new velocity
  int fsv;             // smoothing field or -1
  T* vort;
  int* keys;
  Row zero;
  KeyRange range;
};

// What the transfer hands the point update: PIC velocity, velocity gradient L_ab = d v_a / d x_b
// and, with smoothing, the grid's J at the point.
template <class T>
struct Transfer {
  T vx, vz;
  T L00, L01, L10, L11;
  T Jbar;
};

// A tile's new velocity summed over the stencil's rows into per-column sums: weighted by each
// row's weight w_b (wv) and by its z part d_b (dv: w_b dz_b for APIC, dw_b for FLIP).
template <class Row>
struct VelocitySums {
  Row wvx, dvx, wvz, dvz;

  template <class T>
  [[gnu::always_inline]] void add_row(Row wb, Row db, const T* tvx, const T* tvz, int r) {
    const Row nvx = simd::load(tvx + r), nvz = simd::load(tvz + r);
    wvx += wb * nvx;
    dvx += db * nvx;
    wvz += wb * nvz;
    dvz += db * nvz;
  }
};

// The transfer, summed over the stencil z first: each row of nodes is folded into per-column
// sums weighted by wz (and by wz dz or dwz for the z derivative parts), then the columns are
// weighted by wx (or wx dx, dwx) and added across the lanes. The same terms as node by node,
// sum_a sum_b wx_a wz_b v_ab, grouped to cost one multiply-add per row and field.
//
// APIC: B = sum w v (x_i - x_p)^T, C = B D^-1 (Jiang et al. 2015), the MLS velocity gradient
// too. Writes v and C.
template <class T, class S, class K>
[[gnu::always_inline]] inline Transfer<T> gather_apic(const K& c, std::uint32_t i, T fx, T fz,
                                                      int nx0, int nz0, const T* tvx, const T* tvz,
                                                      const T* tj) {
  using Row = typename K::Row;
  const T h = c.h, inv_h = c.inv_h, lp = c.lp;
  Row wx, dwx, wz, dwz;  // lane a: node base + a; a 3-node shape's pad lane has weight 0
  const int gbx = S::rows(fx, inv_h, lp, wx, dwx);
  const int gbz = S::rows(fz, inv_h, lp, wz, dwz);
  (void)dwx, (void)dwz;
  const int row0 = (gbz - nz0) * K::TS + (gbx - nx0);
  const Row dx = (simd::splat(T(gbx)) + c.lanes - fx) * h;
  const Row dz = (simd::splat(T(gbz)) + c.lanes - fz) * h;
  const Row wzdz = wz * dz;
  const Row zero = c.zero;
  VelocitySums<Row> a{zero, zero, zero, zero};
  Row aj = zero;
  unroll<K::SP>([&](auto b) {
    const int r = row0 + b * K::TS;
    const Row wb = simd::lane<b>(wz);
    a.add_row(wb, simd::lane<b>(wzdz), tvx, tvz, r);
    if (c.smooth) aj += wb * simd::load(tj + r);
  });
  const Row wdx = wx * dx;
  const Row s1 = simd::sum4(wx * a.wvx, wx * a.wvz, wdx * a.wvx, wx * a.dvx);
  const Row s2 = simd::sum4(wdx * a.wvz, wx * a.dvz, wx * aj, zero);
  const T kd = T(S::affine_scale) * inv_h * inv_h;
  Transfer<T> t{s1[0], s1[1], s1[2] * kd, s1[3] * kd, s2[0] * kd, s2[1] * kd, s2[2]};
  c.C0[i] = t.L00;
  c.C1[i] = t.L01;
  c.C2[i] = t.L10;
  c.C3[i] = t.L11;
  c.V0[i] = t.vx;
  c.V1[i] = t.vz;
  return t;
}

// USL/FLIP: v = sum w v_new, dv = sum w (v_new - v_old), L = sum v_new grad w^T; the point's
// velocity is the FLIP increment blended with the PIC velocity (Eq. 15). Writes v.
template <class T, class S, class K>
[[gnu::always_inline]] inline Transfer<T> gather_flip(const K& c, std::uint32_t i, T fx, T fz,
                                                      int nx0, int nz0, const T* tvx, const T* tvz,
                                                      const T* tdx, const T* tdz, const T* tj) {
  using Row = typename K::Row;
  Row wx, dwx, wz, dwz;  // lane a: node base + a; a 3-node shape's pad lane has weight 0
  const int gbx = S::rows(fx, c.inv_h, c.lp, wx, dwx);
  const int gbz = S::rows(fz, c.inv_h, c.lp, wz, dwz);
  const int row0 = (gbz - nz0) * K::TS + (gbx - nx0);
  const Row zero = c.zero;
  VelocitySums<Row> a{zero, zero, zero, zero};
  Row wdvx = zero, wdvz = zero, aj = zero;
  unroll<K::SP>([&](auto b) {
    const int r = row0 + b * K::TS;
    const Row wb = simd::lane<b>(wz);
    a.add_row(wb, simd::lane<b>(dwz), tvx, tvz, r);
    wdvx += wb * simd::load(tdx + r);
    wdvz += wb * simd::load(tdz + r);
    if (c.smooth) aj += wb * simd::load(tj + r);
  });
  const Row s1 = simd::sum4(wx * a.wvx, wx * a.wvz, wx * wdvx, wx * wdvz);
  const Row s2 = simd::sum4(dwx * a.wvx, wx * a.dvx, dwx * a.wvz, wx * a.dvz);
  Transfer<T> t{s1[0], s1[1], s2[0], s2[1], s2[2], s2[3], T(0)};
  const T dvx = s1[2], dvz = s1[3];
  if (c.smooth) t.Jbar = simd::sum4(wx * aj, zero, zero, zero)[0];
  // Eq. (15): FLIP increment blended with the PIC velocity
  c.V0[i] = c.flip * (c.V0[i] + dvx) + c.pic * t.vx;
  c.V1[i] = c.flip * (c.V1[i] + dvz) + c.pic * t.vz;
  return t;
}

// The point update from the velocity gradient L: strain increment d eps = dt sym(L), density
// rho/(1 + tr d eps) (Eqs. 19-20), pressure (Eq. 23), viscous stress (Eq. 22), vorticity.
// Returns the new J - 1.
template <class T, class K>
[[gnu::always_inline]] inline T update_point(const K& c, std::uint32_t i, const Transfer<T>& t) {
  // J_{n+1} = J_n (1 + tr d eps): as J - 1, dJ_{n+1} = dJ_n + J_n tr d eps
  const T tr = c.dt * (t.L00 + t.L11);
  const T dJold = c.dJ[i];
  const T dJnew = dJold + (T(1) + dJold) * tr;
  c.dJ[i] = dJnew;
  if (c.smooth) {
    // pressure from J projected through the grid (the nodal J interpolated back), advanced by
    // the point's own volume change: the point-scale J modes the grid cannot see stop producing
    // pressure noise, while each point keeps its own volume
    const T target = t.Jbar * (T(1) + tr) - T(1);
    c.pres[i] = tait_pressure(target, c.pB, c.gamma7, c.gamma);
    // the point's own J relaxes towards it, so the modes the pressure no longer sees cannot
    // grow without bound
    c.dJ[i] += c.relax * (target - c.dJ[i]);
  } else {
    c.pres[i] = tait_pressure(dJnew, c.pB, c.gamma7, c.gamma);
  }
  if (c.tau) {
    // Newtonian deviatoric stress tau = 2 mu (D - tr(D)/3 I), plane strain (Eq. 22)
    const T tr3 = (t.L00 + t.L11) / T(3);
    c.tau0[i] = T(2) * c.mu * (t.L00 - tr3);
    c.tau1[i] = T(2) * c.mu * (t.L11 - tr3);
    c.tau2[i] = c.mu * (t.L01 + t.L10);
  }
  c.vort[i] = t.L10 - t.L01;
  return dJnew;
}

// A block's health: its fastest and most compressed point and the first bad one.
template <class T>
struct Health {
  T max_v2 = 0, min_dJ = std::numeric_limits<T>::max(), max_dJ = std::numeric_limits<T>::lowest();
  long fast = -1, squeezed = -1, bad = -1;
  int bad_what = kOk;
};

// Point i's health at its new position (nx, nz), speed^2 v2 and J - 1: one test for the common
// case (a sum of finite values that is finite, volume positive, inside the grid), then which
// check failed; the fastest and the most compressed point are the first of the block at the
// extreme.
template <class T>
[[gnu::always_inline]] inline void check_point(Health<T>& hs, std::uint32_t i, T nx, T nz, T v2,
                                               T dJnew, bool inside) {
  if (!(finite(nx + nz + v2 + dJnew) && dJnew > T(-1) && inside)) [[unlikely]] {
    int what = kOk;
    if (!finite(nx) || !finite(nz))
      what = kBadX;
    else if (!finite(v2))
      what = kBadV;
    else if (!finite(dJnew))
      what = kBadJ;
    else if (dJnew <= T(-1))
      what = kCollapsed;
    else if (!inside)
      what = kLeft;
    if (what != kOk && hs.bad < 0) {
      hs.bad = long(i);
      hs.bad_what = what;
    }
  }
  if (v2 > hs.max_v2 || hs.fast < 0) {
    hs.max_v2 = std::max(hs.max_v2, v2);
    hs.fast = long(i);
  }
  if (dJnew < hs.min_dJ) {
    hs.min_dJ = dJnew;
    hs.squeezed = long(i);
  }
  hs.max_dJ = std::max(hs.max_dJ, dJnew);
}

}  // namespace

template <class T>
void Engine<T>::g2p(double dt) {
  visit_kernel(cfg_.shape, cfg_.transfer, [&](auto shape, auto apic) {
    g2p_impl<decltype(shape), decltype(apic)::value>(dt);
  });
  ++nstep_;
}

template <class T>
template <class S, bool Apic>
void Engine<T>::g2p_impl(double dt_d) {
  using K = Gather<T, S, Apic>;
  constexpr int TW = K::TW, TN = K::TN, TS = K::TS;
  K shared;
  K& c = shared;
  c.bind(cfg_, dt_d, pts_, Apic, order_.data());
  c.range = KeyRange(grid_);
  c.smooth = f_sv_ >= 0;
  c.fsv = f_sv_;
  c.flip = T(cfg_.flip);
  c.pic = T(1) - c.flip;
  // smoothing: a point's own J relaxes towards the projected J over ten acoustic crossings of a
  // cell (about 5 % per step at courant 0.5)
  c.relax = T(std::min(1.0, dt_d * cfg_.sound_speed / (10 * cfg_.h)));
  c.mu = T(cfg_.viscosity);
  c.pB = pB_;
  c.gamma7 = gamma7_;
  c.gamma = T(cfg_.gamma);
  c.src_vx = Apic ? kPx : kFx;
  c.src_vz = Apic ? kPz : kFz;
  c.vort = pts_.vort.data();
  c.keys = keys_.data();
  c.zero = simd::splat(T(0));
  const int npb = int(pblocks_.size());
  bstats_.resize(std::size_t(npb));

#pragma omp parallel for schedule(dynamic, 1)
  for (int bi = 0; bi < npb; ++bi) {
    // this thread's copy of the constants and pointers: the compiler may keep them in registers
    // (through the shared one, every store to a point array would force them to be reloaded)
    const K c = shared;
    const PointBlock& pb = pblocks_[std::size_t(bi)];
    alignas(64) T tvx[TN], tvz[TN], tdx[Apic ? 1 : TN], tdz[Apic ? 1 : TN], tj[TN];
    const int bx = grid_.block_x(pb.id), bz = grid_.block_z(pb.id);
    const int nx0 = bx * B, nz0 = bz * B;
    // the tile from the 2x2 blocks around this one, kTileStride columns wide (the pad lane of a
    // 3-node row reads a real node, with weight 0)
    for_each_tile_part(grid_, bx, bz, [&](int slot, int sbx, int sbz) {
      auto copy = [&](T* tile, int field) {
        tile_part_rows<T, TW, TS - B>(tile, grid_.field(slot, field), sbx, sbz,
                                      [](T& t, const T& n) { t = n; });
      };
      copy(tvx, c.src_vx);
      copy(tvz, c.src_vz);
      if constexpr (!Apic) {
        copy(tdx, kPx);
        copy(tdz, kPz);
      }
      if (c.smooth) copy(tj, c.fsv);
    });

    Health<T> hs;
    for (std::uint32_t k = pb.begin; k < pb.end; ++k) {
      const std::uint32_t i = c.order[k];
      const T xp = c.X0[i], zp = c.X1[i];
      const T fx = (xp - c.ox) * c.inv_h, fz = (zp - c.oz) * c.inv_h;
      Transfer<T> t;
      if constexpr (Apic)
        t = gather_apic<T, S>(c, i, fx, fz, nx0, nz0, tvx, tvz, tj);
      else
        t = gather_flip<T, S>(c, i, fx, fz, nx0, nz0, tvx, tvz, tdx, tdz, tj);
      // Eq. (16): positions move with the grid velocity
      const T nx = xp + c.dt * t.vx, nz = zp + c.dt * t.vz;
      c.X0[i] = nx;
      c.X1[i] = nz;
      const T dJnew = update_point(c, i, t);
      const T v2 = c.V0[i] * c.V0[i] + c.V1[i] * c.V1[i];
      const int key = block_key<S>(grid_, c.range, (nx - c.ox) * c.inv_h, (nz - c.oz) * c.inv_h);
      c.keys[i] = key;
      check_point(hs, i, nx, nz, v2, dJnew, key >= 0);
    }
    // min/max are exact in T; converted once per block
    bstats_[std::size_t(bi)] = {double(hs.max_v2),
                                1.0 + double(hs.min_dJ),
                                1.0 + double(hs.max_dJ),
                                hs.fast,
                                hs.squeezed,
                                hs.bad,
                                hs.bad_what};
  }
  reduce_stats();
}

// The blocks' health in block order: the same answer for any thread count.
template <class T>
void Engine<T>::reduce_stats() {
  StepStats s;
  double v2 = 0;
  s.min_J = std::numeric_limits<double>::max();
  s.max_J = std::numeric_limits<double>::lowest();
  for (const BlockStats& b : bstats_) {
    if (b.fast >= 0 && (b.max_v2 > v2 || s.fast_point < 0)) {
      v2 = b.max_v2;
      s.fast_point = b.fast;
    }
    if (b.squeezed >= 0 && b.min_J < s.min_J) {
      s.min_J = b.min_J;
      s.squeezed_point = b.squeezed;
    }
    s.max_J = std::max(s.max_J, b.max_J);
    if (b.bad >= 0 && s.bad_point < 0) {
      s.bad_point = b.bad;
      s.bad_what = bad_text(b.what);
    }
  }
  if (bstats_.empty()) s.min_J = s.max_J = 1;
  s.max_speed = std::sqrt(v2);
  stats_ = s;
}

template void Engine<float>::g2p(double);
template void Engine<double>::g2p(double);
template void Engine<float>::reduce_stats();
template void Engine<double>::reduce_stats();

}  // namespace flume::mpm
