// Composite Simpson rule for the wave tests' volume and flux integrals.
#pragma once

namespace flume::test {

// The integral of f over [a, b] by Simpson's rule with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

}  // namespace flume::test
