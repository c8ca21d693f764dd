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
  if (!r.converged) print_log(r);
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

struct Solved {
  double w = 0.0;  // centre deflection [m]
  ib::StaticResult r;
  double seconds = 0.0;
};

Solved solve(MembraneCase& c, const ib::StaticOptions& o = {}) {
  Solved s;
  const auto t0 = std::chrono::steady_clock::now();
  s.r = ib::solve_static(c.forces, c.q.net.points, o);
  s.seconds = seconds_since(t0);
  if (!s.r.converged) print_log(s.r);
  s.w = s.r.X(2, c.centre) - c.q.net.points(2, c.centre);
  return s;
}

double circle_reference(double a) {
  return ib::test::clamped_circle_follower(a, ib::test::membrane_E * ib::test::membrane_h,
                                          ib::test::membrane_p).centre_deflection;
}

// The polar net of the clamped circle against the axisymmetric ODE: error table, and the
// errors of the nets up to `finest` rings.
std::vector<double> circle_table(const std::vector<int>& rings) {
  const double a = 5e-3, w_ref = circle_reference(a);
  std::printf("clamped circle a = 5 mm, h = 0.1 mm, E = 5.4 MPa, 16 kPa follower; reference "
              "(axisymmetric ODE, linear fibres, follower) w = %.5f mm\n", w_ref * 1e3);
  std::printf("%4s %4s %7s %10s %10s %6s %5s %8s\n", "nr", "nt", "dof", "w [mm]", "rel.error", "order", "iter", "time [s]");
  std::vector<double> errors;
  for (const int nr : rings) {
    MembraneCase c = ib::test::clamped_circle(a, nr, 4 * nr);
    const Solved s = solve(c);
    EXPECT_TRUE(s.r.converged) << "nr = " << nr;
    const double err = (s.w - w_ref) / w_ref;
    std::printf("%4d %4d %7ld %10.5f %10.2e %6.2f %5d %8.3f\n", nr, 4 * nr, static_cast<long>(s.r.X.size()),
                s.w * 1e3, err, errors.empty() ? 0.0 : std::log2(std::abs(errors.back() / err)), s.r.iterations, s.seconds);
    errors.push_back(err);
  }
  return errors;
}

TEST(StaticSolver, ClampedCircleAgainstTheAxisymmetricReference) {
  // Stated tolerance: within 2.5 % of the reference at 8 rings, and converging.
  const std::vector<double> e = circle_table({4, 8});
  EXPECT_LT(std::abs(e[1]), 0.025);
  EXPECT_LT(std::abs(e[1]), std::abs(e[0]));
}

TEST(StaticSolverSlow, ClampedCircleRefinement) {
  const std::vector<double> e = circle_table({4, 8, 16, 32});
  EXPECT_LT(std::abs(e[3]), 0.005);
}

// The clamped square (10 mm) by Newton against dynamic relaxation of the same net from the
// flat start (no tangent solves, no load stepping: an independent method).
TEST(StaticSolver, ClampedSquareNewtonAgreesWithDynamicRelaxation) {
  MembraneCase c = ib::test::clamped_square(1e-2, 9);
  const Solved s = solve(c);
  ASSERT_TRUE(s.r.converged);
  Eigen::Matrix3Xd X = c.q.net.points;
  ib::RelaxationOptions ro;
  ro.max_iterations = 50000;
  ro.tolerance = 1e-7 * ib::total_force(*c.forces.models()[2], s.r.X, 1.0).norm();
  const auto t0 = std::chrono::steady_clock::now();
  const ib::RelaxationResult dr = ib::relax(c.forces, 1.0, X, ro);
  const double w_dr = X(2, c.centre) - c.q.net.points(2, c.centre);
  std::printf("clamped square 9 x 9: Newton w = %.7f mm (%d iterations, %.3f s); relaxation w = %.7f mm "
              "(%d iterations, %.3f s, |F| %.2e N); difference %.2e relative; max |dX| %.2e m\n",
              s.w * 1e3, s.r.iterations, s.seconds, w_dr * 1e3, dr.iterations, seconds_since(t0), dr.residual,
              std::abs(w_dr - s.w) / s.w, (X - s.r.X).cwiseAbs().maxCoeff());
  // Relaxation's residual is dominated by the stiff tethers (5e7 N/m: 1e-11 m is 5e-4 N),
  // so compare positions: all within 1e-6 of the deflection.
  EXPECT_LT((X - s.r.X).cwiseAbs().maxCoeff(), 1e-6 * s.w);
  EXPECT_LT(std::abs(w_dr - s.w) / s.w, 1e-8);
}

// The square's deflection under refinement: a sequence that converges at second order
// (DESIGN.md), its limit by Richardson extrapolation.
void square_table(const std::vector<int>& ns) {
  std::printf("clamped square L = 10 mm, h = 0.1 mm, E = 5.4 MPa, 16 kPa follower, even split\n");
  std::printf("%4s %7s %10s %12s %6s %5s %8s\n", "n", "dof", "w [mm]", "w - w_prev", "order", "iter", "time [s]");
  std::vector<double> w;
  for (const int n : ns) {
    MembraneCase c = ib::test::clamped_square(1e-2, n);
    const Solved s = solve(c);
    EXPECT_TRUE(s.r.converged) << "n = " << n;
    const double d = w.empty() ? 0.0 : s.w - w.back();
    const double order = w.size() >= 2 ? std::log2(std::abs((w[w.size() - 1] - w[w.size() - 2]) / d)) : 0.0;
    std::printf("%4d %7ld %10.5f %12.3e %6.2f %5d %8.3f\n", n, static_cast<long>(s.r.X.size()), s.w * 1e3, d * 1e3,
                order, s.r.iterations, s.seconds);
    w.push_back(s.w);
  }
  if (w.size() >= 3) {
    const double n1 = w[w.size() - 1], n0 = w[w.size() - 2];
    std::printf("Richardson (order 2) limit: %.5f mm\n", (4 * n1 - n0) / 3 * 1e3);
  }
}

// Even split (the paper) against centre-only pressure (DESIGN.md): the centre deflection
// and the local bulge of interior edge midpoints out of the line of their fibre,
// z_mid - (z_c1 + z_c2)/2 with c1, c2 the centres the midpoint's two segments lead to.
void split_table(const std::vector<int>& ns) {
  std::printf("clamped square 10 mm at 16 kPa: even split vs centre only\n");
  std::printf("%4s %12s %12s %10s %16s %16s\n", "n", "w even [mm]", "w centre", "rel.diff", "bulge even [um]",
              "bulge centre");
  for (const int n : ns) {
    double w[2], bulge[2];
    for (const int k : {0, 1}) {
      MembraneCase c = ib::test::clamped_square(1e-2, n, k == 0 ? ib::PressureSplit::even : ib::PressureSplit::centre);
      const Solved s = solve(c);
      EXPECT_TRUE(s.r.converged);
      w[k] = s.w;
      std::vector<std::vector<fg::Index>> nb(static_cast<std::size_t>(c.q.net.num_points()));
      for (const fg::Segment& g : c.q.net.segments) {
        nb[static_cast<std::size_t>(g.i)].push_back(g.j);
        nb[static_cast<std::size_t>(g.j)].push_back(g.i);
      }
      std::vector<char> is_centre(nb.size(), 0);
      for (const fg::Element& e : c.q.net.elements) is_centre[static_cast<std::size_t>(e.points[4])] = 1;
      bulge[k] = -1e30;
      for (std::size_t p = 0; p < nb.size(); ++p)
        if (!is_centre[p] && nb[p].size() == 2)
          bulge[k] = std::max(bulge[k], s.r.X(2, static_cast<Eigen::Index>(p)) -
                                            0.5 * (s.r.X(2, nb[p][0]) + s.r.X(2, nb[p][1])));
    }
    std::printf("%4d %12.5f %12.5f %10.2e %16.3f %16.3f\n", n, w[0] * 1e3, w[1] * 1e3, (w[1] - w[0]) / w[0],
                bulge[0] * 1e6, bulge[1] * 1e6);
  }
}

TEST(StaticSolver, EvenSplitAgainstCentreOnly) { split_table({9, 17}); }
TEST(StaticSolverSlow, EvenSplitAgainstCentreOnlyFine) { split_table({9, 17, 33, 65}); }

TEST(StaticSolver, ClampedSquareRefinement) { square_table({5, 9, 17}); }
TEST(StaticSolverSlow, ClampedSquareRefinementFine) { square_table({5, 9, 17, 33, 65}); }

}  // namespace
