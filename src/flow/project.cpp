// Projection<T>::project() and extrapolate(): the water cells, the pressure Poisson equation,
// the divergence-free update, and the velocities beyond the water (see projection.hpp).
#include <algorithm>
#include <cmath>

#include "flow/projection.hpp"

namespace flume::flow {
namespace {

// Calls fn(F, f, a, b) for every x-face and z-face: F its field, f its index, a and b the cells
// on its low and high side (-1 outside the grid), in parallel over rows.
template <class Fn>
void each_face(const MacGrid& g, FaceField& u, FaceField& w, Fn&& fn) {
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i <= g.nx; ++i)
      fn(u, std::size_t(g.uface(i, k)), i > 0 ? g.cell(i - 1, k) : -1,
         i < g.nx ? g.cell(i, k) : -1);
#pragma omp parallel for schedule(static)
  for (int k = 0; k <= g.nz; ++k)
    for (int i = 0; i < g.nx; ++i)
      fn(w, std::size_t(g.wface(i, k)), k > 0 ? g.cell(i, k - 1) : -1,
         k < g.nz ? g.cell(i, k) : -1);
}

}  // namespace

// The jump q_b - q_a of a cell field across a face (a low side, b high side) with the free
// surface's ghost value where one side is air (projection.hpp); a or b must be water.
template <class T>
double Projection<T>::face_jump(const std::vector<double>& q, int a, int b) const {
  const bool wa = a >= 0 && water_[std::size_t(a)], wb = b >= 0 && water_[std::size_t(b)];
  if (wa && wb) return q[std::size_t(b)] - q[std::size_t(a)];
  if (wa) return -q[std::size_t(a)] / theta(a, b);
  return q[std::size_t(b)] / theta(b, a);
}

template <class T>
void Projection<T>::project(double dt) {
  const int nx = g_.nx, nz = g_.nz;
  const double h = g_.h, rho = cfg_.rho0;
  // --- water cells: the surface above the centre (fraction >= 1/2) and an open face -------
  int n = 0;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = std::size_t(g_.cell(i, k));
      const double open =
          u_.open[std::size_t(g_.uface(i, k))] + u_.open[std::size_t(g_.uface(i + 1, k))] +
          w_.open[std::size_t(g_.wface(i, k))] + w_.open[std::size_t(g_.wface(i, k + 1))];
      // surface_distance(c) >= 0, without its bisection where the fraction settles it
      water_[c] = (frac_[c] >= 0.5 || (!plain_[c] && surf_[c] >= 0)) && open > 0;
      index_[c] = water_[c] ? n++ : -1;
    }
  stats_.water_cells = n;
  sys_.resize(std::size_t(n));
  pvec_.assign(std::size_t(n), 0.0);
  // --- the system (projection.hpp): sum_f w_f (p_i - p_f) = rho h / dt (h D_i - S_i) ---------
  const double scale = rho * h / dt;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = std::size_t(g_.cell(i, k));
      const int row = index_[c];
      if (row < 0) continue;
      const std::size_t r = std::size_t(row);
      pvec_[r] = pcell_[c];  // warm start
      double diag = 0, S = 0;
      // the four faces: (face field, face index, outward sign, neighbour cell or -1)
      struct Side {
        const FaceField* F;
        int f, sign, ni, nk;
      };
      const Side sides[4] = {{&u_, g_.uface(i, k), -1, i - 1, k},
                             {&u_, g_.uface(i + 1, k), +1, i + 1, k},
                             {&w_, g_.wface(i, k), -1, i, k - 1},
                             {&w_, g_.wface(i, k + 1), +1, i, k + 1}};
      for (int s = 0; s < 4; ++s) {
        const Side& sd = sides[s];
        const std::size_t f = std::size_t(sd.f);
        const double wf = sd.F->open[f];
        S += sd.sign * (wf * sd.F->vel[f] + (1 - wf) * sd.F->solid_v[f]);
        if (wf <= 0) continue;
        const bool inside = sd.ni >= 0 && sd.ni < nx && sd.nk >= 0 && sd.nk < nz;
        const std::size_t nc = inside ? std::size_t(g_.cell(sd.ni, sd.nk)) : c;
        if (inside && water_[nc]) {
          diag += wf;
          const int nb = index_[nc];
          if (s == 0) sys_.left[r] = nb;
          if (s == 1) sys_.right[r] = nb, sys_.ax[r] = -wf;
          if (s == 2) sys_.down[r] = nb;
          if (s == 3) sys_.up[r] = nb, sys_.az[r] = -wf;
        } else {
          diag += wf / theta(long(c), inside ? long(nc) : -1L);
        }
      }
      sys_.diag[r] = diag;
      sys_.rhs[r] = -scale * S;
    }
  couple_rows();
  stats_.solve = pcg_.solve(sys_, pvec_, cfg_.tolerance, cfg_.max_iterations);
  // --- pressure back to the cells, the update u = u* - dt/rho grad p ----------------------
  std::fill(pcell_.begin(), pcell_.end(), 0.0);
  for (std::size_t c = 0; c < pcell_.size(); ++c)
    if (index_[c] >= 0) pcell_[c] = pvec_[std::size_t(index_[c])];
  // the free bodies' velocity change, F = G p, and their faces moving with it
  for (std::size_t c = 0; c < sys_.bodies.size(); ++c) {
    const BodyCoupling& bc = sys_.bodies[c];
    const FreeBody& fb = free_[c];
    double fx, fz, mt;
    bc.apply(pvec_, fx, fz, mt);
    BodyKick& kick = kicks_[std::size_t(fb.index)];
    kick.dv = dt * fb.body->inv_mass() * (Vec2(fx, fz) + fb.f_static);
    kick.domega = dt * fb.body->inv_inertia() * (mt + fb.m_static);
    auto move = [&](FaceField& F, int nfx, int nfz, auto index, double ox, double oz, int comp) {
      for (int k = 0; k < nfz; ++k)
        for (int i = 0; i < nfx; ++i) {
          const std::size_t f = std::size_t(index(i, k));
          if (F.body[f] != fb.index) continue;
          const Vec2 r = Vec2(g_.x0 + (i + ox) * h, g_.z0 + (k + oz) * h) - fb.body->position();
          const Vec2 dv = kick.dv + kick.domega * Vec2(-r.y(), r.x());
          F.solid_v[f] += comp == 0 ? dv.x() : dv.y();
        }
    };
    move(
        u_, nx + 1, nz, [&](int i, int k) { return g_.uface(i, k); }, 0.0, 0.5, 0);
    move(
        w_, nx, nz + 1, [&](int i, int k) { return g_.wface(i, k); }, 0.5, 0.0, 1);
  }
  sys_.bodies.clear();  // the volume correction moves the points only, not the bodies
  const double g = dt / (rho * h);
  // one face between cells a (low side) and b (high side); either may be outside (-1)
  each_face(g_, u_, w_, [&](FaceField& F, std::size_t f, int a, int b) {
    const bool wa = a >= 0 && water_[std::size_t(a)], wb = b >= 0 && water_[std::size_t(b)];
    F.valid[f] = 0;
    // a face away from the water takes the extrapolated velocity of the water below it (a
    // point in the surface's own air cell must not fall freely beside its neighbours); spray out
    // of reach of the extrapolation flies freely (transfer_to_points)
    if (!wa && !wb) return;
    F.valid[f] = 1;
    if (F.open[f] <= 0)
      F.vel[f] = F.solid_v[f];
    else
      F.vel[f] -= g * face_jump(pcell_, a, b);
  });
  volume_shift(dt);
  // --- the divergence left over (a check of the solve) ---------------------------------
  double worst = 0;
#pragma omp parallel for reduction(max : worst) schedule(static)
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = std::size_t(g_.cell(i, k));
      if (!water_[c]) continue;
      auto flux = [&](const FaceField& F, int f) {
        const double wf = F.open[std::size_t(f)];
        return wf * F.vel[std::size_t(f)] + (1 - wf) * F.solid_v[std::size_t(f)];
      };
      const double div = (flux(u_, g_.uface(i + 1, k)) - flux(u_, g_.uface(i, k)) +
                          flux(w_, g_.wface(i, k + 1)) - flux(w_, g_.wface(i, k))) /
                         h;
      worst = std::max(worst, std::abs(div));
    }
  stats_.max_div = worst;
  double area = 0;
  for (std::size_t c = 0; c < vol_.size(); ++c) area += std::min(vol_[c], 1 - cell_solid_[c]);
  stats_.water_area = area * h * h;
}

template <class T>
void Projection<T>::couple(std::span<const dem::RigidBody> bodies) {
  free_.clear();
  kicks_.assign(bodies.size(), BodyKick{});
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].is_free()) free_.push_back({&bodies[b], int(b)});
}

// G of each free body (pressure.hpp): every water cell's faces that the body covers, as loads()
// integrates them, so the force that moves the body is the force forces.csv reports.
template <class T>
void Projection<T>::couple_rows() {
  sys_.bodies.assign(free_.size(), BodyCoupling{});
  if (free_.empty()) return;
  std::vector<int> slot(kicks_.size(), -1);
  for (std::size_t c = 0; c < free_.size(); ++c) {
    free_[c].f_static = Vec2(0, 0), free_[c].m_static = 0;
    slot[std::size_t(free_[c].index)] = int(c);
    sys_.bodies[c].inv_mass = free_[c].body->inv_mass();
    sys_.bodies[c].inv_inertia = free_[c].body->inv_inertia();
    sys_.bodies[c].rho = cfg_.rho0;
  }
  const double h = g_.h;
  each_body_face([&](const BodyFace& sd) {
    if (std::size_t(sd.body) >= slot.size() || slot[std::size_t(sd.body)] < 0) return;
    const double a = h * sd.blocked;  // [m]
    if (!(a > 0)) return;
    const int row = index_[sd.cell];
    FreeBody& fb = free_[std::size_t(slot[std::size_t(sd.body)])];
    BodyCoupling& bc = sys_.bodies[std::size_t(slot[std::size_t(sd.body)])];
    const Vec2 r = Vec2(sd.fx, sd.fz) - fb.body->position();
    if (bc.rows.empty() || bc.rows.back() != row) {
      bc.rows.push_back(row);
      bc.gx.push_back(0), bc.gz.push_back(0), bc.gt.push_back(0);
    }
    bc.gx.back() += a * sd.nx;
    bc.gz.back() += a * sd.nz;
    bc.gt.back() += a * (r.x() * sd.nz - r.y() * sd.nx);
    const double dp = surface_offset(*fb.body, sd.xc, sd.zc, sd.nx, sd.nz);
    fb.f_static += a * dp * Vec2(sd.nx, sd.nz);
    fb.m_static += a * dp * (r.x() * sd.nz - r.y() * sd.nx);
  });
  // the static part moves the faces too: its flux on the right-hand side, -rho G^T M^-1 f_static
  for (std::size_t c = 0; c < free_.size(); ++c) {
    const BodyCoupling& bc = sys_.bodies[c];
    const FreeBody& fb = free_[c];
    const double ax = bc.inv_mass * fb.f_static.x(), az = bc.inv_mass * fb.f_static.y(),
                 at = bc.inv_inertia * fb.m_static;
    for (std::size_t k = 0; k < bc.rows.size(); ++k)
      sys_.rhs[std::size_t(bc.rows[k])] -=
          cfg_.rho0 * (bc.gx[k] * ax + bc.gz[k] * az + bc.gt[k] * at);
  }
}

// The volume correction (projection.hpp): the same operator, the right-hand side of the target
// divergence alone, s = -dt/rho grad q on the faces of the water.
template <class T>
void Projection<T>::volume_shift(double dt) {
  std::fill(u_.shift.begin(), u_.shift.end(), 0.0);
  std::fill(w_.shift.begin(), w_.shift.end(), 0.0);
  stats_.volume_solve = SolveStats{};
  if (cfg_.density_gain <= 0 || sys_.size() == 0) return;
  const int nx = g_.nx, nz = g_.nz;
  const double h = g_.h, scale = cfg_.rho0 * h / dt;
  qcell_.resize(pcell_.size(), 0.0);
  qvec_.assign(sys_.size(), 0.0);
  bool any = false;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const int r = index_[std::size_t(g_.cell(i, k))];
      if (r < 0) continue;
      const double D = volume_target(i, k, dt);
      sys_.rhs[std::size_t(r)] = scale * h * D;
      qvec_[std::size_t(r)] = qcell_[std::size_t(g_.cell(i, k))];
      any = any || D != 0;
    }
  std::fill(qcell_.begin(), qcell_.end(), 0.0);
  if (!any) return;
  // a position nudge of a few % of a cell per step: 1e-3 of its own size is plenty
  stats_.volume_solve =
      pcg_.solve(sys_, qvec_, std::max(cfg_.tolerance, 1e-3), cfg_.max_iterations, true);
  for (std::size_t c = 0; c < qcell_.size(); ++c)
    if (index_[c] >= 0) qcell_[c] = qvec_[std::size_t(index_[c])];
  const double g = dt / (cfg_.rho0 * h);
  each_face(g_, u_, w_, [&](FaceField& F, std::size_t f, int a, int b) {
    const bool wa = a >= 0 && water_[std::size_t(a)], wb = b >= 0 && water_[std::size_t(b)];
    if ((!wa && !wb) || F.open[f] <= 0) return;
    F.shift[f] = -g * face_jump(qcell_, a, b);
  });
}

// Velocities into the faces next to the water that the projection did not set (air, and inside
// solids): layer by layer, each unknown face takes the mean of its known neighbours (same
// component), so the points near the surface interpolate a smooth field; 4 layers cover a
// point's stencil (1.5 cells) and a step's motion (under one cell). A closed face beside the
// water that is nearly tangential to its solid (its normal over 45 degrees from the solid's:
// the risers of a gentle slope's staircase) is extrapolated too: its solid velocity, 0 on a
// fixed bed, is the bed's tangential velocity, and read by the points it made the bed no-slip
// over a cell; a face that faces its solid keeps the solid's normal velocity (no penetration).
template <class T>
void Projection<T>::extrapolate() {
  constexpr double kFacing = 0.7071;  // [-] cos 45 degrees
  auto run = [&](FaceField& F, int nx, int nz, auto index) {
    for (std::size_t f = 0; f < F.valid.size(); ++f)
      if (F.valid[f] == 1 && F.open[f] <= 0 && F.facing[f] < kFacing) F.valid[f] = 0;
    std::vector<std::uint8_t> known;
    for (int layer = 0; layer < 4; ++layer) {
      known = F.valid;
#pragma omp parallel for schedule(static)
      for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
          const std::size_t f = std::size_t(index(i, k));
          if (known[f]) continue;
          double sum = 0;
          int cnt = 0;
          const int nb[4][2] = {{i - 1, k}, {i + 1, k}, {i, k - 1}, {i, k + 1}};
          for (const auto& q : nb) {
            if (q[0] < 0 || q[0] >= nx || q[1] < 0 || q[1] >= nz) continue;
            const std::size_t e = std::size_t(index(q[0], q[1]));
            if (known[e]) sum += F.vel[e], ++cnt;
          }
          if (cnt > 0) F.vel[f] = sum / cnt, F.valid[f] = 2;
        }
    }
  };
  run(u_, g_.nx + 1, g_.nz, [&](int i, int k) { return g_.uface(i, k); });
  run(w_, g_.nx, g_.nz + 1, [&](int i, int k) { return g_.wface(i, k); });
}

template void Projection<float>::project(double);
template void Projection<float>::couple(std::span<const dem::RigidBody>);
template void Projection<double>::couple(std::span<const dem::RigidBody>);
template void Projection<float>::couple_rows();
template void Projection<double>::couple_rows();
template void Projection<double>::project(double);
template void Projection<float>::extrapolate();
template void Projection<float>::volume_shift(double);
template double Projection<float>::face_jump(const std::vector<double>&, int, int) const;
template double Projection<double>::face_jump(const std::vector<double>&, int, int) const;
template void Projection<double>::volume_shift(double);
template void Projection<double>::extrapolate();

}  // namespace flume::flow
