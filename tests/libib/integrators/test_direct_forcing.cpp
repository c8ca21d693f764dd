// Fixed points held by direct forcing (IbParams::direct_forcing, issue 8): two planar walls
// of fixed points across a periodic box make two channels; a uniform body force G along x
// drives plane Poiseuille flow u(z) = G/(2 mu) (z - z1)(z2 - z) in each. Checked: the
// fluid's slip at the held points, the profile against the exact one (converging with the
// grid), the force balance (the walls carry the whole body force at steady state), the
// points never moving, and stability at a time step far above any spring limit.

#include "forces/tether_forces.hpp"
#include "integrators/ib_integrator.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace ib;

constexpr double rho = 1.0, mu = 1.0, G = 8.0, width = 0.5;  // channel width [m]
constexpr double u_max = G * width * width / (8.0 * mu);     // 0.25 m/s

struct Channel {
  Grid grid;
  double z1 = 0.0;       // lower wall; the upper one is at z1 + width
  Eigen::Matrix3Xd X;    // the two walls, 8 x 8 points each, spacing h/2
};

// A 4 x 4 x n grid (h = 1/n) on [0, 4h]^2 x [0, 1]: the flow is uniform in x and y.
Channel channel(int n) {
  const double h = 1.0 / n;
  Channel c{Grid({4 * h, 4 * h, 1.0}, {4, 4, n}), 0.25 + 0.37 * h, {}};
  c.X.resize(3, 128);
  Index p = 0;
  for (double z : {c.z1, c.z1 + width})
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) c.X.col(p++) << (i + 0.25) * 0.5 * h, (j + 0.6) * 0.5 * h, z;
  return c;
}

// The exact profile at height z (both channels, the second across the periodic seam).
double exact_u(double z, double z1) {
  double s = z - z1;
  s -= std::floor(s / (2 * width)) * 2 * width;  // in [0, 2 width)
  if (s > width) s -= width;
  return G / (2.0 * mu) * s * (width - s);
}

struct Outcome {
  double slip = 0.0;        // max |J u| at the held points / u_max
  double error_max = 0.0;   // max |u_x - u_exact| / u_max over nodes > 2h from the walls
  double force_balance = 0.0;  // |sum F_x + G V| / (G V)
  double moved = 0.0;       // max |X - X0| [m]
};

// The walls held by direct forcing or, with tether_stiffness > 0, tethered to their
// starting positions by springs of that stiffness [N/m] (moving points, the old way).
Outcome run_channel(int n, double dt, double T, double tether_stiffness = 0.0) {
  const Channel c = channel(n);
  IbParams params;
  params.density = rho;
  params.viscosity = mu;
  params.convection = false;
  TetherForces tethers;
  std::vector<const ForceModel*> models;
  if (tether_stiffness > 0.0) {
    std::vector<fg::Tether> t;
    for (Index p = 0; p < c.X.cols(); ++p) t.push_back({p, c.X.col(p), tether_stiffness});
    tethers.append(t);
    models.push_back(&tethers);
  } else {
    params.direct_forcing = true;
    for (Index p = 0; p < c.X.cols(); ++p) params.fixed_points.push_back(p);
  }
  IbIntegrator integrator(c.grid, params, models);
  integrator.set_body_force([](double, const VectorField&, double scale, VectorField& f) {
    for (Index c = 0; c < f.size(); ++c) f[0][c] += scale * G;
  });
  IbState s = make_state(c.grid, c.X);
  const int steps = int(std::lround(T / dt));
  for (int k = 0; k < steps; ++k) integrator.step(s, dt);

  Outcome o;
  o.slip = tether_stiffness > 0.0 ? integrator.interpolate(s.u, s.X).colwise().norm().maxCoeff() / u_max
                                  : integrator.max_fixed_point_speed(s) / u_max;
  const double h = c.grid.h(2);
  for (int k = 0; k < c.grid.n[2]; ++k) {
    const double z = k * h;
    const double d1 = std::abs(z - c.z1), d2 = std::abs(z - c.z1 - width);
    if (std::min({d1, d2, 1.0 - d2, 1.0 - d1 + 0.0}) < 2 * h) continue;
    const double e = std::abs(s.u[0][c.grid.index(1, 2, k)] - exact_u(z, c.z1)) / u_max;
    o.error_max = std::max(o.error_max, e);
  }
  const double volume = c.grid.L[0] * c.grid.L[1] * c.grid.L[2];
  Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Zero(3, s.X.cols());
  if (tether_stiffness > 0.0) tethers.add_forces(s.X, s.t, F);
  else F = integrator.fixed_point_forces();
  o.force_balance = std::abs(F.row(0).sum() + G * volume) / (G * volume);
  o.moved = (s.X - c.X).cwiseAbs().maxCoeff();
  return o;
}

TEST(DirectForcing, PlanePoiseuilleBetweenHeldWallsConverges) {
  fmt::print("plane Poiseuille flow between two walls of held points (direct forcing), "
             "u_max = {} m/s, dt = 2e-3 s, T = 0.4 s (16 diffusion times)\n", u_max);
  fmt::print("  {:>4} {:>12} {:>14} {:>7} {:>14}\n", "n", "slip/u_max", "max err/u_max", "order",
             "force balance");
  double prev = 0.0;
  for (int n : {16, 32, 64}) {
    const Outcome o = run_channel(n, 2e-3, 0.4);
    const double order = prev > 0.0 ? std::log2(prev / o.error_max) : 0.0;
    fmt::print("  {:>4} {:>12.3e} {:>14.3e} {:>7.3f} {:>14.3e}\n", n, o.slip, o.error_max,
               order, o.force_balance);
    EXPECT_LT(o.slip, 1e-2) << "n = " << n;
    EXPECT_LT(o.force_balance, 1e-3) << "n = " << n;
    EXPECT_EQ(o.moved, 0.0);
    if (prev > 0.0) {
      EXPECT_GT(order, 0.7) << "n = " << n;
    }
    prev = o.error_max;
  }
}

// The same walls tethered by springs (the way before holding): in steady flow they give
// the same profile as held walls (the tangential wall force only shifts a tethered plane
// along itself), but only below the tethers' explicit time-step limit; held walls have none.
TEST(DirectForcing, HeldWallsMatchTetheredOnesWithoutTheirStepLimit) {
  fmt::print("n = 32, dt = 2e-3 s: walls tethered by springs of stiffness s vs held\n");
  fmt::print("  {:>10} {:>14} {:>12}\n", "s [N/m]", "max err/u_max", "slip/u_max");
  const Outcome held = run_channel(32, 2e-3, 0.4);
  fmt::print("  {:>10} {:>14.6e} {:>12.3e}\n", "held", held.error_max, held.slip);
  for (double stiffness : {1.0, 10.0}) {
    const Outcome o = run_channel(32, 2e-3, 0.4, stiffness);
    fmt::print("  {:>10} {:>14.6e} {:>12.3e}\n", stiffness, o.error_max, o.slip);
    EXPECT_NEAR(o.error_max, held.error_max, 1e-6);
    EXPECT_LT(o.force_balance, 1e-6);
  }
  // 4 tethers of 100 N/m per grid cell: the explicit estimate 5.1 sqrt(rho h^3 / s_cell) is
  // 1.4e-3 s, below this dt: the tethered walls blow up.
  bool blew_up = false;
  try {
    const Outcome o = run_channel(32, 2e-3, 0.4, 100.0);
    blew_up = !(o.error_max < 1.0);
  } catch (const std::exception& e) {
    blew_up = true;
    fmt::print("  {:>10} blew up: {}\n", 100.0, e.what());
  }
  EXPECT_TRUE(blew_up);
}

// A time step 25x the one above is still held and stable: no spring sets a limit.
TEST(DirectForcing, StableAtLargeTimeSteps) {
  const Outcome o = run_channel(32, 5e-2, 2.0);
  fmt::print("n = 32, dt = 5e-2 s: slip/u_max {:.3e}, max err/u_max {:.3e}\n", o.slip, o.error_max);
  EXPECT_TRUE(std::isfinite(o.error_max));
  EXPECT_LT(o.slip, 1e-2);
  EXPECT_LT(o.error_max, 0.2);
}

}  // namespace

namespace {

// A held cylinder (axis y, radius 0.15, points h/2 apart around it and along y) in a
// periodic array, flow driven along x: the velocity at the held points is not uniform, so
// a correction leaves a slip; it must fall with every further correction per step
// (IbParams::direct_forcing_iterations) and be a few per cent of the flow speed at 4.
TEST(DirectForcing, HeldCylinderSlipFallsWithIterations) {
  fmt::print("periodic array of held cylinders in cross flow (G along x), dt = 2e-3 s, T = 0.2 s\n");
  fmt::print("  {:>4} {:>10} {:>14} {:>14}\n", "n", "iterations", "max|u| [m/s]", "slip/max|u|");
  for (int n : {16, 32}) {
    double prev = 1.0;
    for (int iterations : {1, 2, 4, 8}) {
      const double h = 1.0 / n, R = 0.15, pi = 3.14159265358979;
      const Grid grid({1.0, 4 * h, 1.0}, {n, 4, n});
      const int around = int(std::ceil(2 * pi * R / (0.5 * h)));
      Eigen::Matrix3Xd X(3, 8 * around);
      for (int j = 0; j < 8; ++j)
        for (int a = 0; a < around; ++a) {
          const double t = 2 * pi * a / around;
          X.col(j * around + a) << 0.5 + R * std::cos(t), (j + 0.5) * 0.5 * h, 0.5 + R * std::sin(t);
        }
      IbParams params;
      params.density = rho;
      params.viscosity = mu;
      params.convection = false;
      params.direct_forcing = true;
      params.direct_forcing_iterations = iterations;
      for (Index p = 0; p < X.cols(); ++p) params.fixed_points.push_back(p);
      IbIntegrator integrator(grid, params, {});
      integrator.set_body_force([](double, const VectorField&, double scale, VectorField& f) {
        for (Index c = 0; c < f.size(); ++c) f[0][c] += scale * G;
      });
      IbState s = make_state(grid, X);
      for (int k = 0; k < 100; ++k) integrator.step(s, 2e-3);
      const double speed = integrator.max_speed(s);
      const double slip = integrator.max_fixed_point_speed(s) / speed;
      fmt::print("  {:>4} {:>10} {:>14.4e} {:>14.3e}\n", n, iterations, speed, slip);
      EXPECT_GT(speed, 0.0);
      EXPECT_LT(slip, prev) << "n = " << n << ", " << iterations << " iterations";
      if (iterations == 4) {
        EXPECT_LT(slip, 0.05) << "n = " << n;
      }
      prev = slip;
    }
  }
}

}  // namespace
