// The structure-only static solver: exact equilibria of small spring systems, the clamped
// circular membrane against the independent axisymmetric reference (membrane_reference),
// the clamped square against dynamic relaxation of the same net, and the fallbacks.
#include "statics/static_solver.hpp"

#include "forces/network_forces.hpp"
#include "membrane_cases.hpp"
#include "membrane_tables.hpp"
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

using ib::test::print_log;
using ib::test::solve;
using ib::test::Solved;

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

// A model without an analytic tangent: the solver relaxes dynamically instead of Newton.
class WithoutTangent final : public ib::ForceModel {
 public:
  explicit WithoutTangent(std::unique_ptr<ib::ForceModel> m) : m_(std::move(m)) {}
  void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const override { m_->add_forces(X, t, F); }
  double energy(const Eigen::Matrix3Xd& X, double t) const override { return m_->energy(X, t); }
  std::string name() const override { return m_->name() + " (no tangent)"; }

 private:
  std::unique_ptr<ib::ForceModel> m_;
};

TEST(StaticSolver, ModelWithoutTangentIsRelaxedDynamically) {
  MembraneCase with = ib::test::clamped_square(1e-2, 5);
  const Solved newton = solve(with);
  ASSERT_TRUE(newton.r.converged);
  MembraneCase c = ib::test::clamped_square(1e-2, 5);
  ib::ForceSum forces;
  forces.add(ib::make_springs(c.q.net));
  forces.add(ib::make_tethers(c.q.net));
  forces.add(std::make_unique<WithoutTangent>(ib::make_pressure_load(
      c.q.net, "membrane", ib::test::membrane_ramp(), ib::PressureSide::along_normal, ib::PressureSplit::even)));
  ib::StaticOptions o;
  o.tolerance = 1e-7;
  o.max_relaxation_iterations = 100000;
  const ib::StaticResult r = ib::solve_static(forces, c.q.net.points, o);
  if (!r.converged) print_log(r);
  std::printf("relaxation only: %d iterations, w = %.7f mm (Newton %.7f mm)\n", r.relaxation_iterations,
              r.X(2, c.centre) * 1e3, newton.w * 1e3);
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_GT(r.relaxation_iterations, 0);
  EXPECT_LT((r.X - newton.r.X).cwiseAbs().maxCoeff(), 1e-5 * newton.w);
}

TEST(StaticSolver, ClampedCircleAgainstTheAxisymmetricReference) {
  // Stated tolerance: within 2.5 % of the reference at 8 rings, and converging.
  const std::vector<double> e = ib::test::circle_table({4, 8});
  EXPECT_LT(std::abs(e[1]), 0.025);
  EXPECT_LT(std::abs(e[1]), std::abs(e[0]));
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

TEST(StaticSolver, EvenSplitAgainstCentreOnly) { ib::test::split_table({9, 17}); }

TEST(StaticSolver, ClampedSquareRefinement) { ib::test::square_table({5, 9, 17}); }

}  // namespace
