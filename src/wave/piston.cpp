#include "wave/piston.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace flume::wave {

namespace {

double sech2(double a) {
  const double ch = std::cosh(a);
  return std::isfinite(ch) ? 1.0 / (ch * ch) : 0.0;
}

// eta/H at the paddle when it starts and stops, in (0, 0.5]
void check_start_fraction(double start_fraction) {
  if (!(start_fraction > 0 && start_fraction <= 0.5))
    throw InputError("piston start fraction: expected eta/H at the paddle in (0, 0.5], got " +
                     std::to_string(start_fraction));
}

}  // namespace

std::optional<PistonTheory> piston_theory(std::string_view name) {
  for (PistonTheory t :
       {PistonTheory::goring, PistonTheory::kdv, PistonTheory::third, PistonTheory::exact})
    if (to_string(t) == name) return t;
  return std::nullopt;
}

std::string_view to_string(PistonTheory theory) {
  switch (theory) {
    case PistonTheory::goring:
      return "goring";
    case PistonTheory::kdv:
      return "kdv";
    case PistonTheory::third:
      return "third";
    case PistonTheory::exact:
      break;
  }
  return "exact";
}

// --- Goring (1978) -------------------------------------------------------------------------------

GoringPiston::GoringPiston(const SolitaryWave& wave, double start_fraction) : wave_(wave) {
  check_start_fraction(start_fraction);
  k_ = wave.k();
  c_ = wave.celerity_boussinesq();
  amp_ = wave.height() / (k_ * wave.depth());  // H/(k d) = S/2
  // the motion starts where eta = f H at the paddle: sech^2(k lambda) = f
  lambda_ = std::acosh(1.0 / std::sqrt(start_fraction)) / k_;
  tanh_kl_ = std::sqrt(1.0 - start_fraction);  // tanh = sqrt(1 - sech^2)
  // and stops, symmetrically, at phase +k lambda: then X = 2 amp tanh(k lambda) and
  // c T = 2 lambda + X(T)
  stroke_ = 2.0 * amp_ * tanh_kl_;
  duration_ = (2.0 * lambda_ + stroke_) / c_;
}

double GoringPiston::residual(double t, double x) const {
  return x - amp_ * (std::tanh(phase(t, x)) + tanh_kl_);
}

double GoringPiston::solve(double t) const {
  // F(X) = X - amp [tanh(k (c t - X - lambda)) + tanh(k lambda)], F' = 1 + eps sech^2 >= 1, so
  // the root is unique; for 0 <= t <= T it lies in [0, S tanh(k lambda)], F(0) <= 0 <= F(S).
  // Newton contracts by at least eps < 1 per step; a bracket guards it against round-off
  const double eps = wave_.eps();
  const double tol = std::max(kNewtonTolerance, 1e-14 * stroke_);
  double lo = 0.0, hi = stroke_;
  // start from the explicit approximation (X inside the tanh frozen at mid-stroke)
  double x = std::clamp(amp_ * (std::tanh(phase(t, amp_)) + tanh_kl_), lo, hi);
  for (int it = 0; it < 100; ++it) {
    const double f = residual(t, x);
    if (f == 0.0) return x;
    (f < 0 ? lo : hi) = x;
    const double dx = f / (1.0 + eps * sech2(phase(t, x)));
    // a Newton step below the tolerance is the answer (its error is ~dx^2)
    if (std::abs(dx) < tol) return x - dx;
    x -= dx;
    // leave the bracket only by bisection, and stop once the bracket itself is that narrow
    if (!(x > lo && x < hi)) {
      x = 0.5 * (lo + hi);
      if (hi - lo < tol) return x;
    }
  }
  return x;
}

double GoringPiston::position(double t) const {
  if (!(t > 0)) return 0.0;
  if (t >= duration_) return stroke_;
  return solve(t);
}

double GoringPiston::velocity(double t) const {
  if (!(t > 0) || t >= duration_) return 0.0;
  // dX/dt = c eta/(d + eta) at the paddle = c eps / (cosh^2(theta) + eps) (Goring 1978)
  const double eps = wave_.eps();
  const double ch = std::cosh(phase(t, solve(t)));
  return c_ * eps / (ch * ch + eps);
}

// --- Ren et al. (2025) Eqs. 5-7 ------------------------------------------------------------------

KdvPiston::KdvPiston(const SolitaryWave& wave) : wave_(wave) {
  const double eps = wave.eps();
  k_ = wave.k();
  c_ = wave.celerity(Order::first);           // KdV, Eq. 6
  amp2_ = wave.piston_stroke();               // 2 sqrt(H d/3) {...} has range 4 sqrt(H d/3) = S
  duration_ = 2.0 * (3.8 + eps) / (k_ * c_);  // T_f, Eq. 7 as printed
  // X(0) = (S/2)(1 - tanh(k c T_f/2)), k c T_f/2 = 3.8 + eps; shift it out
  const double half_phase = 3.8 + eps;
  x0_ = 0.5 * amp2_ * (1.0 - std::tanh(half_phase));
  stroke_ = amp2_ * std::tanh(half_phase);
}

double KdvPiston::position(double t) const {
  if (!(t > 0)) return 0.0;
  if (t >= duration_) return stroke_;
  // Eq. 5: X = 2 sqrt(H d/3) {1 + tanh[k c (t - T_f/2)]}, less X(0)
  return 0.5 * amp2_ * (1.0 + std::tanh(k_ * c_ * (t - 0.5 * duration_))) - x0_;
}

double KdvPiston::velocity(double t) const {
  if (!(t > 0) || t >= duration_) return 0.0;
  // d/dt of Eq. 5
  return 0.5 * amp2_ * k_ * c_ * sech2(k_ * c_ * (t - 0.5 * duration_));
}

// --- Goring's flux method, higher-order wave -----------------------------------------------------

FluxPiston::FluxPiston(const SolitaryWave& wave, PistonTheory theory, double start_fraction)
    : wave_(wave) {
  check_start_fraction(start_fraction);
  if (theory != PistonTheory::third && theory != PistonTheory::exact)
    throw InputError("flux piston: expected theory third or exact, got " +
                     std::string(to_string(theory)));
  if (theory == PistonTheory::exact)
    exact_ = std::make_shared<const ExactSolitaryWave>(wave.height(), wave.depth());
  c_ = exact_ ? exact_->celerity() : wave.celerity(Order::third);
  const double volume = exact_ ? exact_->volume() : wave.volume(Order::third);
  // lambda: where the profile has fallen to f H (it falls monotonically from the crest), by
  // bisection on [0, 60 / decay]
  const double H = wave.height();
  double lo = 0, hi = 60.0 / wave.decay(Order::third);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (eta(mid) > start_fraction * H ? lo : hi) = mid;
  }
  lambda_ = 0.5 * (lo + hi);
  // the motion ends, symmetrically, when the paddle sees phase +lambda: c T - X(T) = 2 lambda.
  // X(T) is about the volume over d; the table step follows from that estimate
  const double t_est = (2 * lambda_ + volume / wave.depth()) / c_;
  step_ = t_est / kTableSteps;
  const double h = step_;
  x_.reserve(std::size_t(kTableSteps) + 64);
  x_.push_back(0.0);
  double t = 0, x = 0;
  auto past_end = [&](double tt, double xx) { return c_ * tt - xx - lambda_ >= lambda_; };
  while (!past_end(t, x)) {
    if (x_.size() > std::size_t(4 * kTableSteps))
      throw Error("flux piston: the flux ODE did not finish its motion");
    // classical RK4 on dX/dt = c eta/(d + eta)
    const double k1 = flux_velocity(t, x);
    const double k2 = flux_velocity(t + 0.5 * h, x + 0.5 * h * k1);
    const double k3 = flux_velocity(t + 0.5 * h, x + 0.5 * h * k2);
    const double k4 = flux_velocity(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
    x_.push_back(x);
  }
  // the end lies in the last step: where c t - X - 2 lambda crosses 0 (linear in the step; the
  // paddle is nearly at rest there)
  const std::size_t n = x_.size() - 1;
  const double g0 = c_ * (t - h) - x_[n - 1] - 2 * lambda_, g1 = c_ * t - x_[n] - 2 * lambda_;
  const double s = g1 > g0 ? std::clamp(-g0 / (g1 - g0), 0.0, 1.0) : 1.0;
  duration_ = t - h + s * h;
  stroke_ = position(duration_ * (1 - 1e-15));
}

double FluxPiston::flux_velocity(double t, double x) const {
  const double e = eta(c_ * t - x - lambda_);
  return c_ * e / (wave_.depth() + e);
}

double FluxPiston::position(double t) const {
  if (!(t > 0)) return 0.0;
  if (t >= duration_) return stroke_;
  // cubic Hermite on the table, slopes from the ODE
  const double u = t / step_;
  const std::size_t i = std::min(std::size_t(u), x_.size() - 2);
  const double s = u - double(i);
  const double t0 = double(i) * step_, t1 = t0 + step_;
  const double x0 = x_[i], x1 = x_[i + 1];
  const double m0 = step_ * flux_velocity(t0, x0), m1 = step_ * flux_velocity(t1, x1);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * x1 +
         (s3 - s2) * m1;
}

double FluxPiston::velocity(double t) const {
  if (!(t > 0) || t >= duration_) return 0.0;
  return flux_velocity(t, position(t));
}

// --- any -----------------------------------------------------------------------------------------

namespace {
std::variant<GoringPiston, KdvPiston, FluxPiston> make_piston(PistonTheory theory,
                                                              const SolitaryWave& wave) {
  switch (theory) {
    case PistonTheory::goring:
      return GoringPiston(wave);
    case PistonTheory::kdv:
      return KdvPiston(wave);
    case PistonTheory::third:
    case PistonTheory::exact:
      break;
  }
  return FluxPiston(wave, theory);
}
}  // namespace

PistonTrajectory::PistonTrajectory(PistonTheory theory, const SolitaryWave& wave)
    : p_(make_piston(theory, wave)) {}

}  // namespace flume::wave
