// The quadratic B-spline of unit cell width (the MPM and projection kernels' 1D factor) and its
// integral: a plane surface's water fraction seen through the kernel (projection.hpp) and the
// open share of a kernel cut by a wall (couple/coupling.cpp).
#pragma once

#include <cmath>

namespace flume {

// B(x) = 3/4 - x^2 for |x| < 1/2, (3/2 - |x|)^2 / 2 for |x| < 3/2, else 0
inline double quadratic_bspline(double x) {
  x = std::abs(x);
  if (x < 0.5) return 0.75 - x * x;
  if (x < 1.5) return 0.5 * (1.5 - x) * (1.5 - x);
  return 0;
}

// its integral from -inf to x
inline double quadratic_bspline_cdf(double x) {
  if (x <= -1.5) return 0;
  if (x < -0.5) return (x + 1.5) * (x + 1.5) * (x + 1.5) / 6;
  if (x <= 0.5) return 0.5 + 0.75 * x - x * x * x / 3;
  if (x < 1.5) return 1 - (1.5 - x) * (1.5 - x) * (1.5 - x) / 6;
  return 1;
}

}  // namespace flume
