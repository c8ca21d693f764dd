// Taylor-Green vortex: convergence of the whole time step (IbIntegrator with no fibre
// points) towards the exact decaying solution, in space and in time, with convection on
// (Navier-Stokes) and off (Stokes); and of the on-demand pressure. Prints error tables.

#include "fluid/taylor_green.hpp"
#include "integrators/ib_integrator.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ib {
namespace {

constexpr double pi = std::numbers::pi;

double relative_l2(const VectorField& a, const VectorField& b) {
  double num = 0.0, den = 0.0;
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < a.size(); ++c) {
      num += (a[d][c] - b[d][c]) * (a[d][c] - b[d][c]);
      den += b[d][c] * b[d][c];
    }
  return std::sqrt(num / den);
}

// Runs the vortex (rho = 1, so mu = nu) to time T in `steps` steps; returns u(T).
VectorField run(const Grid& grid, const TaylorGreen& tg, double nu, bool convection, double T, int steps) {
  IbParams params;
  params.density = 1.0;
  params.viscosity = nu;
  params.convection = convection;
  params.fft_planning = FftPlanning::estimate;
  IbIntegrator integrator(grid, params, {});
  IbState state = make_state(grid, Eigen::Matrix3Xd(3, 0));
  state.u = taylor_green_velocity(grid, tg, nu, 0.0);
  for (int s = 0; s < steps; ++s) integrator.step(state, T / steps);
  return state.u;
}

// A grid of n x n nodes in the vortex's plane and 4 along its normal.
Grid plane_grid(int normal, int n, std::array<double, 3> L) {
  std::array<int, 3> nodes{n, n, n};
  nodes[std::size_t(normal)] = 4;
  return Grid(L, nodes);
}

std::vector<double> print_orders(const char* title, const std::vector<int>& x, const std::vector<double>& err) {
  fmt::print("{}\n  {:>6} {:>12} {:>7}\n", title, "n", "error", "order");
  std::vector<double> orders;
  for (std::size_t i = 0; i < err.size(); ++i) {
    if (i == 0) {
      fmt::print("  {:>6} {:>12.4e}\n", x[i], err[i]);
      continue;
    }
    orders.push_back(std::log(err[i - 1] / err[i]) / std::log(double(x[i]) / x[i - 1]));
    fmt::print("  {:>6} {:>12.4e} {:>7.3f}\n", x[i], err[i], orders.back());
  }
  return orders;
}

// Stokes: the vortex is an eigenfunction of the discrete Laplacian, so the spatially discrete
// solution is known exactly, u(0) exp(nu lambda_h t): the time error alone.
TEST(TaylorGreen, StokesCrankNicolsonIsSecondOrderInTime) {
  const TaylorGreen tg{1.0, 2};
  const Grid grid = plane_grid(2, 32, {2 * pi, 2 * pi, 1.0});
  const double nu = 0.5, T = 1.0;
  double lambda_h = 0.0;
  for (int d = 0; d < 2; ++d) lambda_h -= 4.0 / (grid.h(d) * grid.h(d)) * std::pow(std::sin(0.5 * grid.h(d)), 2);
  VectorField exact = taylor_green_velocity(grid, tg, 0.0, 0.0);
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) exact[d][c] *= std::exp(nu * lambda_h * T);
  std::vector<int> steps{4, 8, 16, 32};
  std::vector<double> err;
  for (int s : steps) err.push_back(relative_l2(run(grid, tg, nu, false, T, s), exact));
  const auto orders = print_orders("Stokes Taylor-Green, time (32x32x4, vs the exact discrete-space solution): steps", steps, err);
  for (double p : orders) EXPECT_NEAR(p, 2.0, 0.05);
}

TEST(TaylorGreen, StokesIsSecondOrderInSpace) {
  const TaylorGreen tg{1.0, 0};  // vortex in the y-z plane, Ly != Lz
  const double nu = 0.2, T = 1.0;
  std::vector<int> n{8, 16, 32};
  std::vector<double> err;
  for (int m : n) {
    const Grid grid = plane_grid(0, m, {1.0, 2 * pi, 3 * pi});
    err.push_back(relative_l2(run(grid, tg, nu, false, T, 200), taylor_green_velocity(grid, tg, nu, T)));
  }
  const auto orders = print_orders("Stokes Taylor-Green, space (y-z plane, Ly = 2 pi, Lz = 3 pi, 200 steps): n", n, err);
  for (double p : orders) EXPECT_NEAR(p, 2.0, 0.1);
}

// With convection on, the vortex drifts with a uniform background flow V, so that the
// convective term is not a pure gradient (which the projection would remove exactly).
const TaylorGreen drifting{1.0, 2, {1.0, 0.5, 0.0}};

TEST(TaylorGreen, NavierStokesIsSecondOrderInSpace) {
  const double nu = 0.05, T = 1.0;
  std::vector<int> n{8, 16, 32, 64};
  std::vector<double> err;
  for (int m : n) {
    const Grid grid = plane_grid(2, m, {2 * pi, 2 * pi, 1.0});
    err.push_back(relative_l2(run(grid, drifting, nu, true, T, 400), taylor_green_velocity(grid, drifting, nu, T)));
  }
  const auto orders = print_orders("Navier-Stokes Taylor-Green, space (U = 1, V = (1, 0.5), nu = 0.05, T = 1, 400 steps): n", n, err);
  for (double p : orders) EXPECT_NEAR(p, 2.0, 0.1);
}

TEST(TaylorGreen, NavierStokesIsSecondOrderInTime) {
  // Against the exact solution on a grid fine enough that its spatial error is small next to
  // the time errors measured, and the self-convergence on that grid.
  const double nu = 0.05, T = 1.0;
  const Grid grid = plane_grid(2, 128, {2 * pi, 2 * pi, 1.0});
  std::vector<int> steps{8, 16, 32};
  std::vector<VectorField> u;
  std::vector<double> err;
  for (int s : steps) {
    u.push_back(run(grid, drifting, nu, true, T, s));
    err.push_back(relative_l2(u.back(), taylor_green_velocity(grid, drifting, nu, T)));
  }
  const auto orders = print_orders("Navier-Stokes Taylor-Green, time (128x128x4, vs exact): steps", steps, err);
  const VectorField ref = run(grid, drifting, nu, true, T, 256);
  std::vector<double> self;
  for (const auto& v : u) self.push_back(relative_l2(v, ref));
  const auto self_orders = print_orders("  same grid, against 256 steps: steps", steps, self);
  for (double p : orders) EXPECT_GT(p, 1.8);
  for (double p : self_orders) EXPECT_NEAR(p, 2.0, 0.1);
}

TEST(TaylorGreen, NavierStokesSpaceAndTimeTogether) {
  const TaylorGreen tg{1.0, 1, {0.5, 0.0, 1.0}};  // vortex in the z-x plane, drifting
  const double nu = 0.05, T = 1.0;
  std::vector<int> n{16, 32, 64};
  std::vector<double> err;
  for (int m : n) {
    const Grid grid = plane_grid(1, m, {2 * pi, 1.0, 2 * pi});
    err.push_back(relative_l2(run(grid, tg, nu, true, T, m / 2), taylor_green_velocity(grid, tg, nu, T)));
  }
  const auto orders = print_orders("Navier-Stokes Taylor-Green, dt = 2/n (z-x plane, V = (0.5, 0, 1)): n", n, err);
  for (double p : orders) EXPECT_NEAR(p, 2.0, 0.15);
}

TEST(TaylorGreen, PressureIsSecondOrderInSpace) {
  const TaylorGreen tg{1.0, 2};
  const double rho = 1.0, nu = 0.05;
  std::vector<int> n{16, 32, 64, 128};
  std::vector<double> err;
  for (int m : n) {
    const Grid grid({2 * pi, pi, 1.0}, {m, m, 4});  // k_a != k_b
    IbParams params;
    params.density = rho;
    params.viscosity = nu;
    params.fft_planning = FftPlanning::estimate;
    IbIntegrator integrator(grid, params, {});
    IbState state = make_state(grid, Eigen::Matrix3Xd(3, 0));
    state.u = taylor_green_velocity(grid, tg, nu, 0.0);
    const ScalarField p = integrator.pressure(state);
    const ScalarField exact = taylor_green_pressure(grid, tg, rho, nu, 0.0);
    double num = 0.0, den = 0.0;
    for (Index c = 0; c < grid.size(); ++c) {
      num += (p[c] - exact[c]) * (p[c] - exact[c]);
      den += exact[c] * exact[c];
    }
    err.push_back(std::sqrt(num / den));
  }
  const auto orders = print_orders("Taylor-Green pressure (Lx = 2 Ly), relative L2 error: n", n, err);
  for (double p : orders) EXPECT_NEAR(p, 2.0, 0.15);
}

}  // namespace
}  // namespace ib
