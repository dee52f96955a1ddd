// The staggered (MAC) grid of the projection scheme (Harlow & Welch 1965): pressure and the
// water fraction at cell centres, u on the x-faces, w on the z-faces. Dense over the flume box:
// a 2D flume of 15 m x 0.6 m at dx = 0.01 m is 90,000 cells, so sparsity buys nothing; only the
// water cells enter the pressure solve.
//
// Indexing: cell (i, k), i = 0..nx-1 along x, k = 0..nz-1 up; centre (x0 + (i + 1/2) h,
// z0 + (k + 1/2) h). x-face (i, k), i = 0..nx, at (x0 + i h, z0 + (k + 1/2) h); z-face (i, k),
// k = 0..nz, at (x0 + (i + 1/2) h, z0 + k h). Row-major, x fastest.
#pragma once

#include <cstdint>
#include <vector>

namespace flume::flow {

struct MacGrid {
  int nx = 0, nz = 0;     // cells
  double h = 0;           // [m] cell size
  double x0 = 0, z0 = 0;  // [m] lower-left corner of cell (0, 0)

  int cell(int i, int k) const { return k * nx + i; }
  int uface(int i, int k) const { return k * (nx + 1) + i; }
  int wface(int i, int k) const { return k * nx + i; }
  int cells() const { return nx * nz; }
  int ufaces() const { return (nx + 1) * nz; }
  int wfaces() const { return nx * (nz + 1); }
};

// Per face of one component (u or w).
struct FaceField {
  std::vector<double> vel;      // [m/s] velocity component
  std::vector<double> mass;     // [kg/m] transferred point mass (2D: per metre of width)
  std::vector<double> open;     // [-] fraction of the face open to water (1 - solid fraction)
  std::vector<double> solid_v;  // [m/s] the covering solids' velocity component
  std::vector<int> body;        // index of the body covering most of the face, or -1
  std::vector<double> blocked;  // [-] the covered fraction that body accounts for
  // [-] |n_face . n_body|: how nearly the face faces that body's surface (1 where none covers it)
  std::vector<double> facing;
  std::vector<std::uint8_t> valid;  // velocity known (projected, solid, or carried by points)
  std::vector<double> shift;        // [m/s] the volume correction's velocity (moves points only)
  std::vector<double> prev;  // [m/s] the transferred velocity before forces (FLIP's increment)
  void resize(int n) {
    prev.assign(std::size_t(n), 0);
    shift.assign(std::size_t(n), 0);
    vel.assign(std::size_t(n), 0);
    mass.assign(std::size_t(n), 0);
    open.assign(std::size_t(n), 1);
    solid_v.assign(std::size_t(n), 0);
    body.assign(std::size_t(n), -1);
    blocked.assign(std::size_t(n), 0);
    facing.assign(std::size_t(n), 1);
    valid.assign(std::size_t(n), 0);
  }
};

}  // namespace flume::flow
