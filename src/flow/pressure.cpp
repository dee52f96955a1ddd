#include "flow/pressure.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace flume::flow {
namespace {

constexpr int kChunks = 64;  // fixed reduction chunks: sums independent of the thread count

template <class F>
double chunked_sum(std::size_t n, F&& term) {
  std::array<double, kChunks> part{};
#pragma omp parallel for schedule(static) if (n > 16384)
  for (int c = 0; c < kChunks; ++c) {
    const std::size_t b = n * std::size_t(c) / kChunks, e = n * std::size_t(c + 1) / kChunks;
    double s = 0;
    for (std::size_t i = b; i < e; ++i) s += term(i);
    part[std::size_t(c)] = s;
  }
  double s = 0;
  for (double v : part) s += v;
  return s;
}

}  // namespace

void PoissonSystem::resize(std::size_t n) {
  diag.assign(n, 0);
  ax.assign(n, 0);
  az.assign(n, 0);
  right.assign(n, -1);
  up.assign(n, -1);
  left.assign(n, -1);
  down.assign(n, -1);
  rhs.assign(n, 0);
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  const double* pa = a.data();
  const double* pb = b.data();
  return chunked_sum(a.size(), [&](std::size_t i) { return pa[i] * pb[i]; });
}

double max_abs(const std::vector<double>& a) {
  double m = 0;
#pragma omp parallel for reduction(max : m) schedule(static) if (a.size() > 16384)
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i]));
  return m;  // a maximum does not depend on the order
}

void BodyCoupling::apply(const std::vector<double>& x, double& fx, double& fz, double& mt) const {
  fx = fz = mt = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double p = x[std::size_t(rows[k])];
    fx += gx[k] * p, fz += gz[k] * p, mt += gt[k] * p;
  }
}

void PressureSolver::multiply(const PoissonSystem& A, const std::vector<double>& x,
                              std::vector<double>& y) const {
  const std::size_t n = A.size();
  y.resize(n);
#pragma omp parallel for schedule(static) if (n > 16384)
  for (std::size_t i = 0; i < n; ++i) {
    double v = A.diag[i] * x[i];
    if (A.right[i] >= 0) v += A.ax[i] * x[std::size_t(A.right[i])];
    if (A.up[i] >= 0) v += A.az[i] * x[std::size_t(A.up[i])];
    if (A.left[i] >= 0) v += A.ax[std::size_t(A.left[i])] * x[std::size_t(A.left[i])];
    if (A.down[i] >= 0) v += A.az[std::size_t(A.down[i])] * x[std::size_t(A.down[i])];
    y[i] = v;
  }
  // + rho G^T M^-1 G x per free body (a few hundred rows each, in a fixed order)
  for (const BodyCoupling& b : A.bodies) {
    double fx, fz, mt;
    b.apply(x, fx, fz, mt);
    const double ax = b.rho * b.inv_mass * fx, az = b.rho * b.inv_mass * fz,
                 at = b.rho * b.inv_inertia * mt;
    for (std::size_t k = 0; k < b.rows.size(); ++k)
      y[std::size_t(b.rows[k])] += b.gx[k] * ax + b.gz[k] * az + b.gt[k] * at;
  }
}

// MIC(0) (Bridson 2015, Fig. 5.7): E = diag - (a_left e_left)^2 - (a_down e_down)^2
//   - tau (a_left a_left,z e_left^2 + a_down a_down,x e_down^2), safety sigma diag.
void PressureSolver::factor(const PoissonSystem& A) {
  constexpr double tau = 0.97, sigma = 0.25;
  const std::size_t n = A.size();
  precon_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (A.diag[i] <= 0) continue;
    double e = A.diag[i];
    if (const int l = A.left[i]; l >= 0) {
      const double pl = precon_[std::size_t(l)];
      const double a = A.ax[std::size_t(l)] * pl;
      e -= a * a + tau * A.ax[std::size_t(l)] * A.az[std::size_t(l)] * pl * pl;
    }
    if (const int d = A.down[i]; d >= 0) {
      const double pd = precon_[std::size_t(d)];
      const double a = A.az[std::size_t(d)] * pd;
      e -= a * a + tau * A.az[std::size_t(d)] * A.ax[std::size_t(d)] * pd * pd;
    }
    if (e < sigma * A.diag[i]) e = A.diag[i];
    precon_[i] = 1 / std::sqrt(e);
  }
}

void PressureSolver::precondition(const PoissonSystem& A, const std::vector<double>& r,
                                  std::vector<double>& z) {
  const std::size_t n = A.size();
  z.resize(n);
  std::vector<double>& q = q_;
  q.resize(n);
  // L q = r
  for (std::size_t i = 0; i < n; ++i) {
    double t = r[i];
    if (const int l = A.left[i]; l >= 0)
      t -= A.ax[std::size_t(l)] * precon_[std::size_t(l)] * q[std::size_t(l)];
    if (const int d = A.down[i]; d >= 0)
      t -= A.az[std::size_t(d)] * precon_[std::size_t(d)] * q[std::size_t(d)];
    q[i] = t * precon_[i];
  }
  // L^T z = q
  for (std::size_t k = n; k-- > 0;) {
    double t = q[k];
    if (const int rr = A.right[k]; rr >= 0) t -= A.ax[k] * precon_[k] * z[std::size_t(rr)];
    if (const int u = A.up[k]; u >= 0) t -= A.az[k] * precon_[k] * z[std::size_t(u)];
    z[k] = t * precon_[k];
  }
}

SolveStats PressureSolver::solve(const PoissonSystem& A, std::vector<double>& p, double tolerance,
                                 int max_iter, bool same_matrix) {
  SolveStats st;
  const std::size_t n = A.size();
  if (!same_matrix) factored_ = false;
  p.resize(n, 0.0);
  if (n == 0) return st;
  st.rhs_norm = max_abs(A.rhs);
  // r = b - A p (warm start)
  multiply(A, p, r_);
  for (std::size_t i = 0; i < n; ++i) r_[i] = A.rhs[i] - r_[i];
  const double scale = std::max(st.rhs_norm, 1e-300);
  double rn = max_abs(r_);
  if (rn <= tolerance * scale) {
    st.residual = rn / scale;
    return st;
  }
  if (!factored_ || precon_.size() != n) factor(A), factored_ = true;
  precondition(A, r_, z_);
  s_ = z_;
  double sigma = dot(z_, r_);
  for (int it = 1; it <= max_iter; ++it) {
    multiply(A, s_, z_);  // z = A s
    const double sz = dot(s_, z_);
    if (!(sz > 0)) break;  // singular block: stop with the current iterate
    const double alpha = sigma / sz;
#pragma omp parallel for schedule(static) if (n > 16384)
    for (std::size_t i = 0; i < n; ++i) {
      p[i] += alpha * s_[i];
      r_[i] -= alpha * z_[i];
    }
    st.iterations = it;
    rn = max_abs(r_);
    if (rn <= tolerance * scale) {
      st.residual = rn / scale;
      return st;
    }
    precondition(A, r_, z_);
    const double sigma_new = dot(z_, r_);
    const double beta = sigma_new / sigma;
#pragma omp parallel for schedule(static) if (n > 16384)
    for (std::size_t i = 0; i < n; ++i) s_[i] = z_[i] + beta * s_[i];
    sigma = sigma_new;
  }
  st.residual = rn / scale;
  st.converged = false;
  return st;
}

}  // namespace flume::flow
