// The independent reference of the static tests: the axisymmetric ODE reproduces the
// known exact centre deflection 2.0978 mm (DESIGN.md) and Hencky's small-load coefficient
// 0.71832 for nu = 0, and converges with the RK4 step.
#include "membrane_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

constexpr double a = 5e-3, E = 5.4e6, h = 1e-4, p = 16e3;

TEST(MembraneReference, ClampedCircleAt16kPa) {
  double prev = 0.0;
  for (const int steps : {2000, 8000, 32000}) {
    const auto s = ib::test::clamped_circle_follower(a, E * h, p, steps);
    std::printf("RK4 steps %6d: centre deflection %.7f mm, centre stretch %.7f, change %.1e mm\n",
                steps, s.centre_deflection * 1e3, s.centre_stretch, (s.centre_deflection - prev) * 1e3);
    prev = s.centre_deflection;
  }
  EXPECT_NEAR(prev * 1e3, 2.0978, 5e-5);
}

TEST(MembraneReference, HenckyCoefficientAtSmallLoad) {
  // w0 = K a (p a / (E h))^(1/3) as p -> 0; K = 0.71832 for nu = 0.
  for (const double q : {1.0, 1e-2}) {
    const auto s = ib::test::clamped_circle_follower(a, E * h, q, 32000);
    const double K = s.centre_deflection / (a * std::cbrt(q * a / (E * h)));
    std::printf("p = %.0e Pa: K = %.6f (Hencky, nu = 0: 0.71832)\n", q, K);
    if (q < 0.1) {
      EXPECT_NEAR(K, 0.71832, 2e-5);
    }
  }
}

}  // namespace
