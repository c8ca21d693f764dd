#include "membrane_reference.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace ib::test {

namespace {

using State = std::array<double, 3>;  // r, z, H

State rhs(double R, const State& y, double Eh, double p) {
  const auto [r, z, H] = y;
  const double V = -p * r * r / 2;
  const double RT = std::hypot(H, V);
  const double lambda_r = 1.0 + RT / (R * Eh);
  const double dr = lambda_r * H / RT, dz = lambda_r * V / RT;
  return {dr, dz, Eh * (r / R - 1.0) + p * r * dz};
}

// Integrates from R = eps to a with RK4 from the centre series; returns the state at a.
State shoot(double lambda0, double a, double Eh, double p, int steps) {
  const double eps = 1e-7 * a;
  // Near the centre the cap is a sphere of isotropic stretch lambda0: r = lambda0 R,
  // H = R T0 cos(phi) with sin(phi) = -p lambda0 R / (2 T0) (from V), z = z' R / 2.
  const double T0 = Eh * (lambda0 - 1.0);
  const double sin_phi = -p * lambda0 * eps / (2 * T0);
  State y{lambda0 * eps, 0.5 * eps * lambda0 * sin_phi, eps * T0 * std::sqrt(1 - sin_phi * sin_phi)};
  const double h = (a - eps) / steps;
  double R = eps;
  for (int k = 0; k < steps; ++k) {
    const State k1 = rhs(R, y, Eh, p);
    State y2, y3, y4;
    for (int i = 0; i < 3; ++i) y2[i] = y[i] + 0.5 * h * k1[i];
    const State k2 = rhs(R + 0.5 * h, y2, Eh, p);
    for (int i = 0; i < 3; ++i) y3[i] = y[i] + 0.5 * h * k2[i];
    const State k3 = rhs(R + 0.5 * h, y3, Eh, p);
    for (int i = 0; i < 3; ++i) y4[i] = y[i] + h * k3[i];
    const State k4 = rhs(R + h, y4, Eh, p);
    for (int i = 0; i < 3; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    R += h;
  }
  return y;
}

}  // namespace

MembraneSolution clamped_circle_follower(double a, double Eh, double p, int steps) {
  // r(a) - a grows with lambda0: bisection on (1, 3).
  double lo = 1.0 + 1e-14, hi = 3.0;
  if (shoot(hi, a, Eh, p, steps)[0] < a) throw std::runtime_error("membrane reference: no bracket");
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (shoot(mid, a, Eh, p, steps)[0] < a ? lo : hi) = mid;
  }
  const double lambda0 = 0.5 * (lo + hi);
  return {-shoot(lambda0, a, Eh, p, steps)[1], lambda0};
}

}  // namespace ib::test
