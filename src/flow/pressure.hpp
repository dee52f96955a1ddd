// The pressure Poisson system of the projection step and its solver.
//
// One unknown per water cell; the 5-point operator of the variational (face-fraction) form of
// Batty, Bertails & Bridson (2007) with the ghost-fluid free surface of Gibou et al. (2002):
//     sum_f w_f (p_i - p_f) = b_i,
// w_f the open fraction of face f, p_f the neighbour's pressure (water), or the ghost value
// p_i (theta - 1) / theta at the free surface (air, theta the fraction of the way to the
// surface), or absent (a face fully covered by a solid). The matrix is symmetric positive definite
// as long as every connected block of water touches the free surface or has a diagonal raised
// by it; a closed, fully enclosed water block is singular (its pressure level is free) and the
// solver then returns the minimum-norm-like iterate that CG reaches (still divergence free).
//
// Solver: conjugate gradients preconditioned by the modified incomplete Cholesky MIC(0)
// factorisation (Bridson 2015, "Fluid Simulation for Computer Graphics", 2nd ed., Sec. 5.2,
// tau = 0.97, safety 0.25), warm-started from the caller's pressure. Reductions sum over fixed
// chunks in a fixed order, so the iterates are the same for any thread count.
#pragma once

#include <cstdint>
#include <vector>

namespace flume::flow {

// A free rigid body in the system (Batty, Bertails & Bridson 2007, Sec. 5): the pressure of the
// water cells on its faces is its force, F = G p with G's column of row c the body's covered
// length of c's faces times their outward normal and its moment arm, (n, r x n) h blocked; its
// velocity change dt M^-1 G p moves those faces, and their flux adds rho G^T M^-1 G to the
// operator: symmetric positive semi-definite, so CG still applies, and the body's inertia and
// the water's added mass are solved together (no added-mass instability for light bodies).
struct BodyCoupling {
  std::vector<int> rows;                 // the water cells next to the body's faces
  std::vector<double> gx, gz, gt;        // [m, m, m^2] per row: G's entries (force, moment)
  double inv_mass = 0, inv_inertia = 0;  // [m/kg, m/(kg m^2)] per metre of width
  double rho = 1000;                     // [kg/m^3] the water's density
  // F = G x for a pressure x: force [N/m] x, z and moment [N m/m]
  void apply(const std::vector<double>& x, double& fx, double& fz, double& mt) const;
};

// The system in compressed form: cells 0..n-1 in row-major order (x fastest).
struct PoissonSystem {
  std::vector<BodyCoupling> bodies;  // free bodies coupled in (empty: the water alone)
  std::vector<double> diag;          // [-] sum of the face weights (+ w/theta at the surface)
  std::vector<double> ax;            // [-] -w of the face to the +x neighbour (0 if none)
  std::vector<double> az;            // [-] -w of the face to the +z neighbour (0 if none)
  std::vector<int> right;            // index of the +x neighbour or -1
  std::vector<int> up;               // index of the +z neighbour or -1
  std::vector<int> left;             // index of the -x neighbour or -1
  std::vector<int> down;             // index of the -z neighbour or -1
  std::vector<double> rhs;           // [Pa]
  std::size_t size() const { return diag.size(); }
  void resize(std::size_t n);
};

struct SolveStats {
  int iterations = 0;
  double residual = 0;  // [-] final max-norm residual relative to the right-hand side's
  double rhs_norm = 0;  // [Pa] max norm of the right-hand side
  bool converged = true;
};

class PressureSolver {
 public:
  // Solves A p = rhs to a max-norm residual of `tolerance` relative to |rhs|_inf, starting from p
  // (warm start; resized to n with zeros if needed). At most max_iter iterations.
  // `same_matrix`: A is the matrix of the last call (only rhs changed): its factorisation is
  // reused.
  SolveStats solve(const PoissonSystem& A, std::vector<double>& p, double tolerance, int max_iter,
                   bool same_matrix = false);

 private:
  void factor(const PoissonSystem& A);
  void precondition(const PoissonSystem& A, const std::vector<double>& r, std::vector<double>& z);
  void multiply(const PoissonSystem& A, const std::vector<double>& x, std::vector<double>& y) const;
  std::vector<double> precon_, r_, z_, s_, q_;
  bool factored_ = false;  // precon_ belongs to the matrix of the current step
};

// Deterministic parallel sums over fixed chunks.
double dot(const std::vector<double>& a, const std::vector<double>& b);
double max_abs(const std::vector<double>& a);

}  // namespace flume::flow
