#include "fluid/taylor_green.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ib {

namespace {

struct Plane {
  int a, b;
  double ka, kb, decay;
};

Plane plane_of(const Grid& grid, const TaylorGreen& tg, double nu, double t) {
  if (tg.normal < 0 || tg.normal > 2) throw std::invalid_argument("taylor_green: normal must be 0, 1 or 2");
  const int a = (tg.normal + 1) % 3, b = (tg.normal + 2) % 3;
  const double ka = 2.0 * std::numbers::pi / grid.L[std::size_t(a)];
  const double kb = 2.0 * std::numbers::pi / grid.L[std::size_t(b)];
  return {a, b, ka, kb, std::exp(-nu * (ka * ka + kb * kb) * t)};
}

}  // namespace

VectorField taylor_green_velocity(const Grid& grid, const TaylorGreen& tg, double nu, double t) {
  const Plane pl = plane_of(grid, tg, nu, t);
  const Eigen::Vector3d V(tg.drift[0], tg.drift[1], tg.drift[2]);
  VectorField u(grid);
  for (int k = 0; k < grid.n[2]; ++k)
    for (int j = 0; j < grid.n[1]; ++j)
      for (int i = 0; i < grid.n[0]; ++i) {
        const Eigen::Vector3d x = grid.node(i, j, k) - t * V;
        const double xa = pl.ka * x[pl.a], xb = pl.kb * x[pl.b];
        const Index c = grid.index(i, j, k);
        for (int d = 0; d < 3; ++d) u[d][c] = V[d];
        u[pl.a][c] += tg.amplitude * std::sin(xa) * std::cos(xb) * pl.decay;
        u[pl.b][c] -= tg.amplitude * (pl.ka / pl.kb) * std::cos(xa) * std::sin(xb) * pl.decay;
      }
  return u;
}

ScalarField taylor_green_pressure(const Grid& grid, const TaylorGreen& tg, double rho, double nu,
                                  double t) {
  const Plane pl = plane_of(grid, tg, nu, t);
  const double r = pl.ka / pl.kb;
  const Eigen::Vector3d V(tg.drift[0], tg.drift[1], tg.drift[2]);
  ScalarField p(grid);
  for (int k = 0; k < grid.n[2]; ++k)
    for (int j = 0; j < grid.n[1]; ++j)
      for (int i = 0; i < grid.n[0]; ++i) {
        const Eigen::Vector3d x = grid.node(i, j, k) - t * V;
        p(i, j, k) = rho * tg.amplitude * tg.amplitude / 4.0 *
                     (std::cos(2.0 * pl.ka * x[pl.a]) + r * r * std::cos(2.0 * pl.kb * x[pl.b])) *
                     pl.decay * pl.decay;
      }
  return p;
}

}  // namespace ib
