// Material points as structure-of-arrays, templated on scalar type and dimension.
//
// Hot data a step touches for every point sit in separate contiguous arrays (x, v, J, pressure)
// so the transfers stream them; optional fields exist only when the scheme needs them: the affine
// matrix C for APIC/MLS transfers, the deviatoric stress tau for viscous water. Storage precision
// T is float or double (solver.precision); the grid and bodies always work in the same T.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/binary.hpp"

namespace flume::mpm {

template <class T, int D>
struct Particles {
  static constexpr int dim = D;
  static constexpr int sym = D * (D + 1) / 2;  // independent components of a symmetric tensor

  std::array<std::vector<T>, D> x;      // [m] position
  std::array<std::vector<T>, D> v;      // [m/s] velocity
  std::array<std::vector<T>, D * D> C;  // [1/s] affine velocity field (APIC/MLS), row-major
  std::vector<T> mass;                  // [kg/m] (2D: per metre of width)
  std::vector<T> vol0;                  // [m^2] reference volume m / rho0
  // [-] volume ratio J = V / vol0 = rho0 / rho, stored as J - 1: the per-step change of J is
  // ~1e-8, below float32 resolution at 1 but not at J - 1 ~ 1e-3, so f32 runs keep it
  std::vector<T> dJ;
  std::vector<T> pressure;              // [Pa] Tait pressure (Eq. 23), from J
  std::array<std::vector<T>, sym> tau;  // [Pa] deviatoric (viscous) stress (Eq. 22): xx, zz, xz
  std::vector<T> vort;                  // [1/s] vorticity dw/dx - du/dz, for output only

  bool has_affine = false;
  bool has_tau = false;

  std::size_t size() const { return mass.size(); }

  void resize(std::size_t n) {
    for (auto& a : x) a.resize(n);
    for (auto& a : v) a.resize(n);
    for (auto& a : C) a.resize(has_affine ? n : 0);
    mass.resize(n);
    vol0.resize(n);
    dJ.resize(n);
    pressure.resize(n);
    for (auto& a : tau) a.resize(has_tau ? n : 0);
    vort.resize(n);
  }

  // Reorder every field by `order` (new index k takes old index order[k]); keeps points that are
  // close in space close in memory.
  void permute(const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
    auto apply = [&](std::vector<T>& a) {
      if (a.empty()) return;
      scratch.resize(a.size());
      const std::size_t n = order.size();
      const std::uint32_t* o = order.data();
      const T* src = a.data();
      T* dst = scratch.data();
#pragma omp parallel for schedule(static)
      for (std::size_t k = 0; k < n; ++k) dst[k] = src[o[k]];
      a.swap(scratch);
    };
    each_field(*this, apply);
  }

  // Restart files (io/checkpoint.hpp): every field in memory order, the optional ones with the
  // flag that says they exist. Memory order is part of the state: the sums of a step run over
  // the points in it, so a resumed run must see them as the run that wrote them did.
  void save(ByteWriter& w) const {
    w.put(std::uint8_t(has_affine));
    w.put(std::uint8_t(has_tau));
    w.put(std::uint32_t(sizeof(T)));
    each_field(*this, [&](const std::vector<T>& a) { w.put_vector(a); });
  }
  void load(ByteReader& r) {
    has_affine = r.get<std::uint8_t>() != 0;
    has_tau = r.get<std::uint8_t>() != 0;
    if (r.get<std::uint32_t>() != sizeof(T)) r.fail("points of another precision");
    each_field(*this, [&](std::vector<T>& a) { r.get_vector(a); });
    const std::size_t n = mass.size();
    bool ok = vol0.size() == n && dJ.size() == n && pressure.size() == n && vort.size() == n;
    for (int d = 0; d < D; ++d) ok = ok && x[d].size() == n && v[d].size() == n;
    for (auto& a : C) ok = ok && a.size() == (has_affine ? n : 0);
    for (auto& a : tau) ok = ok && a.size() == (has_tau ? n : 0);
    if (!ok) r.fail("point arrays of different lengths");
  }

  // Bytes held by the point arrays (capacity, what the process really pays).
  std::size_t bytes() const {
    std::size_t b = 0;
    auto add = [&](const std::vector<T>& a) { b += a.capacity() * sizeof(T); };
    each_field(*this, add);
    return b;
  }

 private:
  // f(array) for every point array, in the order restart files hold them (an optional one that
  // is not used is empty); Self: Particles or const Particles
  template <class Self, class F>
  static void each_field(Self& self, F&& f) {
    for (auto& a : self.x) f(a);
    for (auto& a : self.v) f(a);
    for (auto& a : self.C) f(a);
    f(self.mass), f(self.vol0), f(self.dJ), f(self.pressure);
    for (auto& a : self.tau) f(a);
    f(self.vort);
  }
};

}  // namespace flume::mpm
