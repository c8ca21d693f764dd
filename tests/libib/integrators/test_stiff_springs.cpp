// Semi-implicit stiff springs (IbParams::stiff_springs, issue 8; integrators/stiff_springs.hpp).
// Checked: the kernel-overlap matrix against a real spread followed by an interpolation;
// a pre-stretched chord between two tethered ends in a periodic box, which blows up with
// explicit springs at a step where the semi-implicit chord stays stable, and reaches the
// same equilibrium (the exact one of springs in series) in both; the solve is the identity
// when the stiff points' forces vanish.

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
#include "forces/spring_forces.hpp"
#include "forces/tether_forces.hpp"
#include "integrators/ib_integrator.hpp"
#include "integrators/stiff_springs.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>
#include <vector>

namespace {

using namespace ib;

TEST(KernelOverlap, MatchesSpreadThenInterpolate) {
  const Grid grid({1.0, 0.8, 1.2}, {16, 12, 20});
  ThreadPool pool(1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (KernelType kernel : {KernelType::ib4, KernelType::ib3, KernelType::ib6, KernelType::bspline4}) {
    const Index n = 40;
    Eigen::Matrix3Xd X(3, n), F(3, n);
    for (Index p = 0; p < n; ++p) {
      // clustered near one corner, so that pairs overlap across the periodic seams too
      for (int d = 0; d < 3; ++d) X(d, p) = grid.L[std::size_t(d)] * (u01(rng) < 0.5 ? 0.15 * u01(rng) : 1.0 - 0.15 * u01(rng));
      F.col(p) = Eigen::Vector3d(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5);
    }
    DeltaWeights w;
    compute_weights(grid, kernel, X, pool, w);
    VectorField f(grid);
    std::vector<VectorField> scratch;
    spread(w, F, grid, pool, f, scratch);
    Eigen::Matrix3Xd U;
    interpolate(w, f, pool, U);
    const Eigen::SparseMatrix<double> M = kernel_overlap_matrix(grid, w);
    const Eigen::Matrix3Xd U_matrix = (M * F.transpose()).transpose();
    const double err = (U - U_matrix).cwiseAbs().maxCoeff() / U.cwiseAbs().maxCoeff();
    std::printf("%s: %lld nonzeros of %lld, max |J S F - M F| / max |J S F| = %.2e\n", to_string(kernel).c_str(),
                static_cast<long long>(M.nonZeros()), static_cast<long long>(n * n), err);
    EXPECT_LT(err, 1e-13) << to_string(kernel);
    if (kernel != KernelType::ib6) {
      EXPECT_LT(M.nonZeros(), n * n);  // not every pair overlaps
    }
  }
}

// A chord of 25 points along x, spacing h/3, its 24 springs (stiffness s) at rest length
// 0.8 of that spacing, its two end points tethered (stiffness s) to where they start, in a
// 24^3 periodic box of 1 m (rho = 1, mu = 0.02, Stokes). It contracts to the equilibrium of
// 24 springs in series between two tethers: the ends move in by
//     delta = s (d0 - L0) / (s_t + 2 s / 24)   (d0 the starting spacing, L0 the rest length),
// the inner points spaced evenly between them.
struct Chord {
  Grid grid{{1.0, 1.0, 1.0}, {24, 24, 24}};
  Eigen::Matrix3Xd X0;
  SpringForces springs;
  TetherForces tethers;
  StiffSprings stiff;
  double s = 0.0, d0 = 0.0, L0 = 0.0;

  explicit Chord(double stiffness) : s(stiffness) {
    const int n = 25;
    const double h = 1.0 / 24;
    d0 = h / 3;
    L0 = 0.8 * d0;
    X0.resize(3, n);
    for (int p = 0; p < n; ++p) X0.col(p) << 0.3 + p * d0, 0.51, 0.47;
    std::vector<fg::Segment> seg;
    for (int p = 0; p + 1 < n; ++p) {
      seg.push_back({p, p + 1, s, L0});
      stiff.segment_i.push_back(p);
      stiff.segment_j.push_back(p + 1);
      stiff.segment_stiffness.push_back(s);
      stiff.segment_rest.push_back(L0);
    }
    springs.append(seg);
    const std::vector<fg::Tether> teth{{0, X0.col(0), s}, {n - 1, X0.col(n - 1), s}};
    tethers.append(teth);
    stiff.tether_point = {0, n - 1};
    stiff.tether_stiffness = {s, s};
  }

  double exact_delta() const { return s * (d0 - L0) / (s + 2.0 * s / 24.0); }

  // The largest distance of a point from its exact equilibrium place [m].
  double equilibrium_error(const Eigen::Matrix3Xd& X) const {
    const Index n = X0.cols();
    const double left = X0(0, 0) + exact_delta(), right = X0(0, n - 1) - exact_delta();
    double e = 0.0;
    for (Index p = 0; p < n; ++p) {
      const Eigen::Vector3d x(left + (right - left) * double(p) / double(n - 1), X0(1, p), X0(2, p));
      e = std::max(e, (X.col(p) - x).norm());
    }
    return e;
  }
};

struct ChordRun {
  bool blew_up = false;
  int steps = 0;
  double error = 0.0;  // equilibrium_error at the end [m]
};

ChordRun run_chord(const Chord& c, double dt, double T, bool semi_implicit, double theta = 1.0,
                   StiffModel model = StiffModel::row_sum) {
  IbParams params;
  params.density = 1.0;
  params.viscosity = 0.02;
  params.convection = false;
  if (semi_implicit) {
    params.stiff_springs = c.stiff;
    params.stiff_springs.theta = theta;
    params.stiff_springs.model = model;
  }
  IbIntegrator integrator(c.grid, params, {&c.springs, &c.tethers});
  IbState st = make_state(c.grid, c.X0);
  ChordRun r;
  const int steps = int(std::lround(T / dt));
  for (; r.steps < steps; ++r.steps) {
    integrator.step(st, dt);
    const double moved = (st.X - c.X0).cwiseAbs().maxCoeff();
    if (!std::isfinite(moved) || moved > 0.1) {
      r.blew_up = true;
      break;
    }
  }
  r.error = c.equilibrium_error(st.X);
  return r;
}

TEST(StiffSprings, ChordStableAtManyTimesTheExplicitStepSameEquilibrium) {
  const Chord c(1.0e3);
  const double h = 1.0 / 24, T = 4.0;
  const double scale = std::sqrt(1.0 * h * h * h / c.s);  // sqrt(rho h^3 / s)
  // The explicit limit of this chord lies between 8 and 10 sqrt(rho h^3 / s) (measured,
  // 2026-12-20): 4 is stable, 12 is not.
  struct Case {
    const char* name;
    double factor;
    bool semi_implicit;
    double theta;
    ChordRun run;
    StiffModel model = StiffModel::row_sum;
  };
  std::vector<Case> cases{{"explicit", 4.0, false, 1.0, {}},      {"explicit", 12.0, false, 1.0, {}},
                          {"semi-implicit", 4.0, true, 1.0, {}},  {"semi-implicit", 40.0, true, 1.0, {}},
                          {"semi-implicit", 200.0, true, 1.0, {}}, {"theta = 1/2", 40.0, true, 0.5, {}},
                          {"full overlap", 40.0, true, 1.0, {}, StiffModel::overlap},
                          {"full overlap", 200.0, true, 1.0, {}, StiffModel::overlap}};
  const double d = c.exact_delta();
  std::printf("chord of 25 points, s = %g N/m: sqrt(rho h^3/s) = %.3g s; the ends move in by %.4g m (h = %.4g m)\n", c.s,
              scale, d, h);
  for (Case& k : cases) {
    k.run = run_chord(c, k.factor * scale, T, k.semi_implicit, k.theta, k.model);
    if (k.run.blew_up)
      std::printf("  %-14s dt = %5.0f sqrt(rho h^3/s): blew up at step %d\n", k.name, k.factor, k.run.steps + 1);
    else
      std::printf("  %-14s dt = %5.0f sqrt(rho h^3/s): stable for %4d steps; at t = %g s max |X - X_exact| = %.2e of the move\n",
                  k.name, k.factor, k.run.steps, T, k.run.error / d);
  }
  ASSERT_FALSE(cases[0].run.blew_up);
  EXPECT_TRUE(cases[1].run.blew_up);  // the explicit chord at 12
  for (std::size_t k = 2; k < cases.size(); ++k) ASSERT_FALSE(cases[k].run.blew_up) << cases[k].name << " " << cases[k].factor;
  // The explicit chord and the full-overlap model reach the exact equilibrium of springs in
  // series to 0.2 % of the ends' travel by t = 4 s. The row-sum model over-estimates the
  // mobility more, so it approaches more slowly (measured 0.24 % at 40x, 2 % at 200x; the
  // equilibrium itself is exact: EquilibriumIsAFixedPoint below).
  for (const Case& k : cases) {
    if (k.run.blew_up) continue;
    const bool lumped = k.semi_implicit && k.model == StiffModel::row_sum;
    EXPECT_LT(k.run.error, (lumped ? (k.factor > 100.0 ? 3e-2 : 3e-3) : 2e-3) * d) << k.name << " " << k.factor;
  }
}

// Started at the exact equilibrium (fluid at rest), every variant stays there: the solve maps
// a vanishing total force to zero, so semi-implicit springs leave equilibria unchanged.
TEST(StiffSprings, EquilibriumIsAFixedPoint) {
  Chord c(1.0e3);
  const Index n = c.X0.cols();
  const double left = c.X0(0, 0) + c.exact_delta(), right = c.X0(0, n - 1) - c.exact_delta();
  Eigen::Matrix3Xd X_eq = c.X0;
  for (Index p = 0; p < n; ++p) X_eq(0, p) = left + (right - left) * double(p) / double(n - 1);
  const double h = 1.0 / 24, scale = std::sqrt(h * h * h / c.s);
  for (StiffModel model : {StiffModel::row_sum, StiffModel::overlap}) {
    IbParams params;
    params.density = 1.0;
    params.viscosity = 0.02;
    params.convection = false;
    params.stiff_springs = c.stiff;
    params.stiff_springs.model = model;
    IbIntegrator integrator(c.grid, params, {&c.springs, &c.tethers});
    IbState st = make_state(c.grid, X_eq);
    for (int k = 0; k < 50; ++k) integrator.step(st, 200.0 * scale);
    const double moved = (st.X - X_eq).cwiseAbs().maxCoeff();
    std::printf("%s: started at the exact equilibrium, after 50 steps of 200 sqrt(rho h^3/s) max |X - X_eq| = %.2e m "
                "(%.2e of the ends' travel), max |u| = %.2e m/s\n",
                model == StiffModel::row_sum ? "row_sum" : "overlap", moved, moved / c.exact_delta(),
                integrator.max_speed(st));
    EXPECT_LT(moved, 1e-10 * c.exact_delta());
  }
}

TEST(StiffSprings, ForcesThatVanishStayZeroAndOthersAreUntouched) {
  const Chord c(1.0e3);
  std::vector<char> fixed(std::size_t(c.X0.cols() + 3), 0);
  StiffSpringStep step(c.stiff, fixed);
  EXPECT_EQ(step.points().size(), std::size_t(c.X0.cols()));
  ThreadPool pool(1);
  Eigen::Matrix3Xd X(3, c.X0.cols() + 3);
  X << c.X0, Eigen::Matrix3d::Constant(0.9);
  Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Zero(3, X.cols());
  F.rightCols(3).setConstant(2.5);  // points that are not stiff keep their forces
  step.apply(c.grid, KernelType::ib4, pool, X, 1e-2, 1.0, F);
  EXPECT_EQ(F.leftCols(c.X0.cols()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(F.rightCols(3).minCoeff(), 2.5);
  EXPECT_EQ(F.rightCols(3).maxCoeff(), 2.5);
}

}  // namespace
