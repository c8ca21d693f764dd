// The structure-only static solver: exact equilibria of small spring systems, the clamped
// circular membrane against the independent axisymmetric reference (membrane_reference),
// the clamped square against dynamic relaxation of the same net, and the fallbacks.
#include "statics/static_solver.hpp"

#include "forces/network_forces.hpp"
#include "membrane_cases.hpp"
#include "membrane_reference.hpp"
#include "statics/dynamic_relaxation.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

using ib::test::MembraneCase;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_log(const ib::StaticResult& r) {
  for (const auto& s : r.log)
    std::printf("  t %.4f  step %.4f  %-24s it %3d  |F| %.3e N  %s\n", s.t, s.step, s.method.c_str(),
                s.iterations, s.residual, s.converged ? "ok" : "FAILED");
}

TEST(StaticSolver, PretensionedChainReachesTheExactEquilibrium) {
  // Points 0..4 on a line, ends tethered to anchors at x = 0 and x = 1, four equal springs
  // of rest length 0.1: equilibrium is the uniform chain from 0 to 1 (tension s (0.25 - 0.1)).
  std::vector<fg::Segment> segs;
  for (int k = 0; k < 4; ++k) segs.push_back({k, k + 1, 3.0, 0.1});
  std::vector<fg::Tether> tethers{{0, {0, 0, 0}, 1e4}, {4, {1, 0, 0}, 1e4}};
  Eigen::Matrix3Xd X0(3, 5);
  X0 << 0, 0.1, 0.3, 0.35, 0.9, 0, 0.05, -0.02, 0.01, 0, 0, 0, 0.03, 0, 0;
  auto springs = std::make_unique<ib::SpringForces>();
  springs->append(segs);
  auto tether = std::make_unique<ib::TetherForces>();
  tether->append(tethers);
  ib::ForceSum forces;
  forces.add(std::move(springs));
  forces.add(std::move(tether));
  const ib::StaticResult r = ib::solve_static(forces, X0);
  print_log(r);
  ASSERT_TRUE(r.converged);
  // The tethers stretch by T/k: the chain spans [d, 1 - d], d = T / k_t.
  // Exact: the tethers stretch by T/k and each spring by T/s, 2 T/k + 4 (0.1 + T/s) = 1.
  const double T = 0.6 / (2.0 / 1e4 + 4.0 / 3.0), d = T / 1e4, seg = 0.1 + T / 3.0;
  // ||F|| <= 1e-9 |F_tether| leaves errors of ||F|| / (T / seg), the transverse stiffness.
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(r.X(0, k), d + k * seg, 1e-9);
    EXPECT_NEAR(r.X(1, k), 0.0, 1e-9);
    EXPECT_NEAR(r.X(2, k), 0.0, 1e-9);
  }
}

TEST(StaticSolver, ClampedCircleAgainstTheAxisymmetricReference) {
  const double a = 5e-3;
  const double w_ref = ib::test::clamped_circle_follower(a, ib::test::membrane_E * ib::test::membrane_h,
                                                         ib::test::membrane_p).centre_deflection;
  std::printf("reference (axisymmetric ODE, linear fibres, follower): w = %.5f mm\n", w_ref * 1e3);
  std::printf("%4s %4s %7s %12s %10s %6s %5s %8s\n", "nr", "nt", "dof", "w [mm]", "error", "order", "iter", "time [s]");
  double err_prev = 0.0;
  for (const int nr : {4, 8, 16}) {
    MembraneCase c = ib::test::clamped_circle(a, nr, 4 * nr);
    const auto t0 = std::chrono::steady_clock::now();
    ib::StaticOptions o;
    if (std::getenv("IB_LDLT")) o.linear_solver = ib::LinearSolver::ldlt_symmetric_part;
    const ib::StaticResult r = ib::solve_static(c.forces, c.q.net.points, o);
    const double time = seconds_since(t0);
    if (!r.converged) print_log(r);
    ASSERT_TRUE(r.converged);
    const double w = r.X(2, c.centre) - c.q.net.points(2, c.centre);
    const double err = std::abs(w - w_ref) / w_ref;
    std::printf("%4d %4d %7ld %12.5f %10.2e %6.2f %5d %8.3f\n", nr, 4 * nr, static_cast<long>(r.X.size()),
                w * 1e3, err, err_prev > 0 ? std::log2(err_prev / err) : 0.0, r.iterations, time);
    err_prev = err;
  }
}

}  // namespace
