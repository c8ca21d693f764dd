// Pseudo-transient continuation (StaticMethod::ptc, statics/static_solver.hpp) on a leaflet
// with a free edge and Eq. 6's even pressure split: each free-edge midpoint hangs on one
// spring and gets p A / 5 across it, so it must swing round until its spring lies along
// that force: a mechanism, with no stiffness along the swing at the start. Load-stepped
// Newton stalls at 0 % of the load there (test_static_load_path: the reason the example
// scenes use the centre split); the pseudo-time flow gets through it. The equilibrium is
// checked independently of the solver's residual: the springs are internal forces, so the
// tethers' reaction must balance the pressure's total force on the deformed quads.
#include "statics/static_solver.hpp"

#include "forces/network_forces.hpp"
#include "membrane_cases.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <vector>

namespace {

struct Flap {
  ib::test::QuadNet q;
  ib::ForceSum forces;
};

// A 10 mm square leaflet, n x n quads, clamped on three edges (tethers 1e4 x the stiffest
// segment), free along y = L; 16 kPa along +z, split evenly over each element's five points.
Flap flap(int n, bool tension_only) {
  const double L = 1e-2;
  Flap f;
  f.q = ib::test::build_quad_net(ib::test::square_grid(L, L, n, n), ib::test::membrane_E, ib::test::membrane_h);
  double s_max = 0.0;
  for (const fg::Segment& s : f.q.net.segments) s_max = std::max(s_max, s.stiffness);
  for (const fg::Index p : f.q.boundary_points)
    if (f.q.net.points(1, p) < L - 1e-9) f.q.net.tethers.push_back({p, f.q.net.points.col(p), 1e4 * s_max});
  auto springs = ib::make_springs(f.q.net);
  springs->set_tension_only(tension_only);
  f.forces.add(std::move(springs));
  f.forces.add(ib::make_tethers(f.q.net));
  f.forces.add(ib::make_pressure_load(f.q.net, "membrane", ib::test::membrane_ramp(), ib::PressureSide::along_normal,
                                      ib::PressureSplit::even));
  return f;
}

// |tether reaction + total pressure force| / |total pressure force| at X (full load).
double imbalance(const Flap& f, const Eigen::Matrix3Xd& X) {
  Eigen::Vector3d pressure = Eigen::Vector3d::Zero(), reaction = Eigen::Vector3d::Zero();
  for (const auto& e : f.q.net.elements) {
    ib::PressureElement pe{e.points, e.recon};
    pressure += ib::test::membrane_p * ib::element_vector_area(X, pe);
  }
  for (const auto& t : f.q.net.tethers) reaction += t.stiffness * (t.anchor - X.col(t.point));
  return (pressure + reaction).norm() / pressure.norm();
}

ib::StaticOptions ptc_options() {
  ib::StaticOptions o;
  o.method = ib::StaticMethod::ptc;
  return o;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(StaticPtc, FreeEdgedFlapWithEvenSplitNewtonStallsPtcConverges) {
  const Flap f = flap(6, false);
  ib::StaticOptions newton;
  newton.dynamic_relaxation = false;
  auto t0 = std::chrono::steady_clock::now();
  const ib::StaticResult rn = ib::solve_static(f.forces, f.q.net.points, newton);
  std::printf("load-stepped Newton: converged %d at %.1f %% of the load, %d iterations, %.2f s\n", rn.converged,
              100 * rn.load_factor, rn.iterations, seconds_since(t0));
  EXPECT_FALSE(rn.converged);  // the mechanism this test is about; if Newton learns it, drop this line

  t0 = std::chrono::steady_clock::now();
  const ib::StaticResult r = ib::solve_static(f.forces, f.q.net.points, ptc_options());
  const double f_p = ib::total_force(*f.forces.models()[2], r.X, 1.0).norm();
  const double res = ib::total_force(f.forces, r.X, 1.0).norm();
  const double dmax = (r.X - f.q.net.points).colwise().norm().maxCoeff();
  std::printf("pseudo-transient: converged %d, %d steps, residual %.3e N (force scale %.3e N, pressure force "
              "%.3e N), max |u| %.4f mm, force imbalance %.2e, %.2f s\n",
              r.converged, r.iterations, res, r.force_scale, f_p, dmax * 1e3, imbalance(f, r.X), seconds_since(t0));
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.load_factor, 1.0);
  EXPECT_LE(res, 1e-9 * r.force_scale);  // the solver's own criterion, recomputed
  EXPECT_LT(res, 1e-6 * f_p);            // and against the load
  EXPECT_LT(imbalance(f, r.X), 1e-6);    // independent: tethers balance the pressure
  EXPECT_GT(dmax, 1e-4);                 // it bulged
}

// A start that is already deformed (here the flap's equilibrium, as from ibpost
// --export-network): with loaded_start the solve stays there (no step), while the default
// first relaxes it at zero load, which undoes the deformation (and on this flap, with its
// swinging free edge, that relaxation does not even converge).
TEST(StaticPtc, LoadedStartKeepsADeformedStart) {
  const Flap f = flap(6, false);
  ib::StaticOptions ptc = ptc_options();
  const ib::StaticResult first = ib::solve_static(f.forces, f.q.net.points, ptc);
  ASSERT_TRUE(first.converged);
  ptc.force_scale = first.force_scale;  // the same test in both restarts
  ib::StaticOptions loaded = ptc;
  loaded.loaded_start = true;
  const ib::StaticResult a = ib::solve_static(f.forces, first.X, loaded);
  const ib::StaticResult b = ib::solve_static(f.forces, first.X, ptc);
  std::printf("restart from the equilibrium: loaded start %d steps (converged %d, moved %.1e m), unloaded start %d "
              "steps (converged %d)\n", a.iterations, a.converged, (a.X - first.X).cwiseAbs().maxCoeff(), b.iterations,
              b.converged);
  ASSERT_TRUE(a.converged);
  EXPECT_EQ(a.iterations, 0);
  EXPECT_TRUE(a.X == first.X);
  EXPECT_FALSE(b.converged && b.iterations <= 5);  // relaxed at zero load first
}

TEST(StaticPtc, TensionOnlySpringsGiveAnEquilibriumWithoutCompression) {
  const Flap f = flap(6, true);
  const ib::StaticResult r = ib::solve_static(f.forces, f.q.net.points, ptc_options());
  ASSERT_TRUE(r.converged);
  int slack = 0;
  for (const auto& s : f.q.net.segments)
    slack += (r.X.col(s.j) - r.X.col(s.i)).norm() < s.rest_length;
  std::printf("tension-only: %d steps, %d of %zu segments slack, force imbalance %.2e\n", r.iterations, slack,
              f.q.net.segments.size(), imbalance(f, r.X));
  EXPECT_LT(imbalance(f, r.X), 1e-6);
}

// The step trace (StaticOptions::on_ptc_step, ibsolve's ptc.csv) tells every step tried: the
// accepted ones are the solver's iterations, in order, each moving no point further than 4x
// the limit, the last at the result's residual; the rejected ones say why.
TEST(StaticPtc, StepTraceReportsEveryStepTried) {
  const Flap f = flap(6, false);
  std::vector<ib::PtcStep> steps;
  ib::StaticOptions ptc = ptc_options();
  ptc.on_ptc_step = [&](const ib::PtcStep& s) { steps.push_back(s); };
  const ib::StaticResult r = ib::solve_static(f.forces, f.q.net.points, ptc);
  ASSERT_TRUE(r.converged);
  ASSERT_FALSE(steps.empty());
  int accepted = 0, rejected = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const ib::PtcStep& s = steps[k];
    EXPECT_EQ(s.attempt, static_cast<int>(k) + 1);
    EXPECT_GT(s.dtau, 0.0);
    if (s.outcome == ib::PtcOutcome::accepted) {
      ++accepted;
      EXPECT_EQ(s.accepted, accepted);
      EXPECT_LE(s.longest_move, 4.0 * s.move_limit);  // the 99th percentile within the limit, the rest 4x
      EXPECT_GE(s.fastest_point, 0);
      EXPECT_LT(s.fastest_point, f.q.net.points.cols());
    } else {
      ++rejected;
      EXPECT_EQ(s.accepted, accepted);  // a rejected step leaves the count as it was
      if (s.outcome == ib::PtcOutcome::too_long) {
        EXPECT_GT(s.longest_move, s.move_limit);
      }
    }
  }
  std::printf("trace: %zu steps tried, %d accepted, %d rejected; last residual %.3e N (result %.3e N)\n",
              steps.size(), accepted, rejected, steps.back().residual, r.residual);
  EXPECT_EQ(accepted, r.iterations);
  EXPECT_EQ(steps.back().outcome, ib::PtcOutcome::accepted);
  EXPECT_DOUBLE_EQ(steps.back().residual, r.residual);
}

}  // namespace
