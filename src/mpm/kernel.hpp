// Pieces shared by the engine's kernels (engine.cpp, p2g.cpp, g2p.cpp); not part of the
// engine's interface.
//
//   visit_shape / visit_kernel   the one dispatch from the run-time shape (and transfer) to the
//                                compile-time shape type the kernels are instantiated for
//   block_key                    the binning key: the grid block of a point's stencil
//   for_each_tile_part           the 2x2 blocks a per-block tile covers, and the row copies
//                                between a tile and the grid (G2P gathers, P2G adds)
//   unroll                       stencil rows unrolled with their row number as a constant
//   StepView                     what both transfers take from the engine for a step: grid
//                                spacing and origin, time step, the point arrays
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>

#include "mpm/engine.hpp"
#include "mpm/shape.hpp"
#include "mpm/simd.hpp"

namespace flume::mpm::kernel {

// Grid fields. flip: m, momentum (after the grid update the FLIP increment v_new - v_old), force
// (later v_new); apic: m, momentum (later v).
enum FlipField { kM = 0, kPx = 1, kPz = 2, kFx = 3, kFz = 4 };

// Row stride of the per-block tiles in P2G and G2P: a block's nodes plus the stencil's reach,
// and room for a 4-lane stencil row (simd.hpp) starting at any node of the block.
template <class T>
inline constexpr int kTileStride = BlockGrid<T, 2>::B + 3;

// f(Gimp{}), f(Quadratic{}) or f(Cubic{}) for the run-time shape.
template <class F>
[[gnu::always_inline]] inline void visit_shape(ShapeKind kind, F&& f) {
  switch (kind) {
    case ShapeKind::gimp:
      f(Gimp{});
      break;
    case ShapeKind::quadratic:
      f(Quadratic{});
      break;
    case ShapeKind::cubic:
      f(Cubic{});
      break;
  }
}

// f(S{}, std::bool_constant<Apic>{}) for the run-time shape and transfer. GIMP has only the FLIP
// transfer (Engine::configure refuses APIC with GIMP: its D_p is not constant).
template <class F>
[[gnu::always_inline]] inline void visit_kernel(ShapeKind kind, TransferKind transfer, F&& f) {
  const bool apic = transfer == TransferKind::apic;
  visit_shape(kind, [&](auto shape) {
    if constexpr (decltype(shape)::kind == ShapeKind::gimp)
      f(shape, std::false_type{});
    else if (apic)
      f(shape, std::true_type{});
    else
      f(shape, std::false_type{});
  });
}

// The grid's range for binning keys: a stencil's first node must lie below kmax on each axis
// (its block's +x and +z neighbours must exist).
struct KeyRange {
  int kmax_x = 0, kmax_z = 0;
  KeyRange() = default;
  template <class T>
  explicit KeyRange(const BlockGrid<T, 2>& g)
      : kmax_x((g.blocks()[0] - 1) * BlockGrid<T, 2>::B),
        kmax_z((g.blocks()[1] - 1) * BlockGrid<T, 2>::B) {}
};

// The binning key of a point at grid coordinates (fx, fz) [cells]: the block of its stencil's
// first node, or -1 where the stencil would leave the grid (also for NaN). Branch-free; the
// coordinates are clamped before truncation so that no value, however far out, overflows.
template <class S, class T>
[[gnu::always_inline]] inline int block_key(const BlockGrid<T, 2>& grid, const KeyRange& r, T fx,
                                            T fz) {
  // beyond kmax + 2 a stencil starts at or past kmax: out of range anyway
  const T x_top = T(r.kmax_x + 2), z_top = T(r.kmax_z + 2);
  const bool in_box = fx > T(1) && fz > T(1) && fx < x_top && fz < z_top;  // false on NaN
  const T cx = in_box ? fx : T(1), cz = in_box ? fz : T(1);  // (safe to truncate: > 1 is floor)
  const int base_x = S::support == 4 ? int(cx) - 1 : int(cx - T(0.5));
  const int base_z = S::support == 4 ? int(cz) - 1 : int(cz - T(0.5));
  const bool inside = in_box && base_x < r.kmax_x && base_z < r.kmax_z;
  using Grid = BlockGrid<T, 2>;
  return inside ? grid.block_id(base_x >> Grid::kLog2B, base_z >> Grid::kLog2B) : -1;
}

// The tile of the block at (bx, bz) covers TW x TW nodes from the block's first one: the block
// and parts of its +x, +z and +x+z neighbours. f(slot, sbx, sbz) for each part whose block
// exists (sbx, sbz in {0, 1}: which neighbour).
template <class T, class F>
[[gnu::always_inline]] inline void for_each_tile_part(const BlockGrid<T, 2>& grid, int bx, int bz,
                                                      F&& f) {
  for (int sbz = 0; sbz < 2; ++sbz)
    for (int sbx = 0; sbx < 2; ++sbx) {
      if (bx + sbx >= grid.blocks()[0] || bz + sbz >= grid.blocks()[1]) continue;
      f(grid.slot(grid.block_id(bx + sbx, bz + sbz)), sbx, sbz);
    }
}

// op(tile node, block node) over the rows of one tile part (for_each_tile_part): B x B nodes of
// the block itself, or the TW - B rows and NX columns the tile reaches into a neighbour (NX:
// the columns used, TW - B in P2G; G2P also reads the 4-lane rows' pad column).
template <class T, int TW, int NX, class Tile, class Node, class Op>
[[gnu::always_inline]] inline void tile_part_rows(Tile* tile, Node* block, int sbx, int sbz,
                                                  Op&& op) {
  constexpr int B = BlockGrid<T, 2>::B, TS = kTileStride<T>;
  tile += sbz * B * TS + sbx * B;
  const int nz = sbz ? TW - B : B;
  for (int tz = 0; tz < nz; ++tz)
    if (sbx == 0)
      for (int tx = 0; tx < B; ++tx) op(tile[tz * TS + tx], block[tz * B + tx]);
    else
      for (int tx = 0; tx < NX; ++tx) op(tile[tz * TS + tx], block[tz * B + tx]);
}

// What P2G and G2P both read of one step: the grid's spacing and origin, the stencil's point
// size, the time step and the point arrays as raw pointers (P = const T where the kernel only
// reads them, T where it writes them), C only for APIC and tau only for viscous water (else
// null). The kernels' own constants (Scatter, Gather) derive from it.
template <class T, class P>
struct StepView {
  T h, inv_h;  // [m] node spacing, [1/m] its inverse
  T lp;        // [cells] GIMP half-width of a point's domain
  T dt;        // [s]
  T ox, oz;    // [m] position of node (0, 0)
  bool tau;    // the points carry a viscous stress
  P *X0, *X1, *V0, *V1, *C0, *C1, *C2, *C3, *tau0, *tau1, *tau2, *dJ, *pres;
  const std::uint32_t* order;  // point indices, block by block
  simd::Row<T> lanes;          // {0, 1, 2, 3}

  void bind(const EngineConfig& cfg, double dt_s, Particles<T, 2>& pts, bool apic,
            const std::uint32_t* point_order) {
    h = T(cfg.h);
    inv_h = T(1) / h;
    lp = T(cfg.lp_cells);
    dt = T(dt_s);
    ox = T(cfg.origin.x());
    oz = T(cfg.origin.y());
    tau = pts.has_tau;
    X0 = pts.x[0].data();
    X1 = pts.x[1].data();
    V0 = pts.v[0].data();
    V1 = pts.v[1].data();
    C0 = apic ? pts.C[0].data() : nullptr;
    C1 = apic ? pts.C[1].data() : nullptr;
    C2 = apic ? pts.C[2].data() : nullptr;
    C3 = apic ? pts.C[3].data() : nullptr;
    tau0 = tau ? pts.tau[0].data() : nullptr;
    tau1 = tau ? pts.tau[1].data() : nullptr;
    tau2 = tau ? pts.tau[2].data() : nullptr;
    dJ = pts.dJ.data();
    pres = pts.pressure.data();
    order = point_order;
    lanes = simd::iota<T>();
  }
};

// f(integral_constant<0>), ..., f(integral_constant<N - 1>): the stencil rows unrolled, each
// with its row number as a constant (lane broadcasts need one)
template <int N, class F>
[[gnu::always_inline]] inline void unroll(F&& f) {
  [&]<int... K>(std::integer_sequence<int, K...>) {
    (f(std::integral_constant<int, K>{}), ...);
  }
  (std::make_integer_sequence<int, N>{});
}

}  // namespace flume::mpm::kernel
