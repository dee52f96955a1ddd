// The fully nonlinear solitary wave against what the Euler solution must satisfy: Bernoulli's
// condition on its surface (checked apart from the Babenko equation it is solved from), the
// exact tail law F^2 = tan(kappa d)/(kappa d), and agreement with the third-order series that
// vanishes as eps^4 when eps -> 0.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "simpson.hpp"
#include "wave/exact_solitary.hpp"
#include "wave/solitary.hpp"

using flume::kGravity;
using flume::test::simpson;
using flume::wave::ExactSolitaryWave;
using flume::wave::Order;
using flume::wave::SolitaryWave;

TEST_CASE("exact wave: Bernoulli holds on the surface, the crest is H, the profile symmetric") {
  for (double eps : {0.05, 0.3, 0.5, 0.7}) {
    const double d = 0.2;
    const ExactSolitaryWave w(eps * d, d);
    CAPTURE(eps);
    MESSAGE("eps " << eps << ": F = " << w.froude() << ", Bernoulli residual "
                   << w.bernoulli_residual() << " g H on " << w.grid_points() << " points");
    CHECK(w.bernoulli_residual() < 1e-11);
    CHECK(w.eta(0.0) == doctest::Approx(eps * d).epsilon(1e-10));
    // falls monotonically away from the crest, the same on both sides
    double prev = w.eta(0.0);
    bool falls = true;
    for (int i = 1; i <= 400; ++i) {
      const double xi = 20.0 * d * i / 400.0;
      falls = falls && w.eta(xi) < prev && w.eta(xi) > 0;
      CHECK(w.eta(-xi) == w.eta(xi));
      prev = w.eta(xi);
    }
    CHECK(falls);
  }
}

TEST_CASE("exact wave: the tail decays at kappa with F^2 = tan(kappa d)/(kappa d)") {
  for (double eps : {0.1, 0.4, 0.7}) {
    const double d = 0.3;
    const ExactSolitaryWave w(eps * d, d);
    const double kd = w.decay() * d;
    CHECK(std::tan(kd) / kd == doctest::Approx(w.froude() * w.froude()).epsilon(1e-12));
    // measured decay between two points far out in the tail (eta ~ 1e-7 H: the nonlinear
    // correction there is ~1e-7 of the linear tail)
    const double x1 = w.half_length(1e-7), x2 = w.half_length(1e-8);
    const double measured = std::log(w.eta(x1) / w.eta(x2)) / (x2 - x1);
    CAPTURE(eps);
    CHECK(measured == doctest::Approx(w.decay()).epsilon(1e-5));
  }
}

TEST_CASE("exact wave: the third-order series is right to O(eps^4)") {
  // F: the gap to the third-order celerity (Fenton 1972) scales as eps^4, and so does the
  // largest gap in eta/d over the profile
  const double d = 0.2;
  double gap_f[3], gap_eta[3];
  const double epss[3] = {0.05, 0.1, 0.2};
  for (int i = 0; i < 3; ++i) {
    const double eps = epss[i];
    const ExactSolitaryWave w(eps * d, d);
    const SolitaryWave s(eps * d, d);
    gap_f[i] = std::abs(w.celerity() - s.celerity(Order::third)) / std::sqrt(kGravity * d);
    gap_eta[i] = 0;
    for (int j = 0; j <= 400; ++j) {
      const double xi = s.half_length(1e-4, Order::third) * j / 400.0;
      gap_eta[i] = std::max(gap_eta[i], std::abs(w.eta(xi) - s.eta(xi, Order::third)) / d);
    }
    MESSAGE("eps " << eps << ": F exact " << w.froude() << ", |F - F3| = " << gap_f[i]
                   << ", max |eta - eta3|/d = " << gap_eta[i]);
  }
  for (int i = 0; i + 1 < 3; ++i) {
    // halving eps: a fourth-order gap falls 16-fold (measured 16.3 and 17.1 for F)
    const double order_f = std::log2(gap_f[i + 1] / gap_f[i]);
    const double order_eta = std::log2(gap_eta[i + 1] / gap_eta[i]);
    CAPTURE(epss[i]);
    CHECK(order_f == doctest::Approx(4.0).epsilon(0.05));
    CHECK(order_eta > 3.7);
  }
  // the third-order celerity is the higher one, and the exact wave holds more water
  const ExactSolitaryWave w(0.1, d);
  const SolitaryWave s(0.1, d);
  CHECK(w.celerity() < s.celerity(Order::third));
  CHECK(w.volume() > s.volume(Order::third));
}

TEST_CASE("exact wave: the volume is the integral of its profile") {
  for (double eps : {0.1, 0.5}) {
    const double d = 0.25;
    const ExactSolitaryWave w(eps * d, d);
    const double len = w.half_length(1e-14);
    const double v = simpson([&](double xi) { return w.eta(xi); }, -len, len, 20000);
    CAPTURE(eps);
    CHECK(v == doctest::Approx(w.volume()).epsilon(1e-9));
  }
}

TEST_CASE("exact wave: heights it does not compute are input errors") {
  CHECK_THROWS_AS(ExactSolitaryWave(0.0, 0.2), flume::InputError);
  CHECK_THROWS_AS(ExactSolitaryWave(0.1, -1.0), flume::InputError);
  try {
    ExactSolitaryWave(0.75 * 0.2, 0.2);
    FAIL("H/d = 0.75 accepted");
  } catch (const flume::InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("solitary.height") != std::string::npos);
    CHECK(what.find("0.7") != std::string::npos);
  }
}
