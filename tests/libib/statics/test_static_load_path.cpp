// Load paths that start at zero load (issue 7: the example static scenes stopped at 0 % of
// the load). At zero load the forces in balance are themselves zero, so a residual measured
// only relative to them cannot be reached; and a stress-free leaflet with a free edge has no
// out-of-plane stiffness, so the first Newton step from it is singular. Both must converge.
#include "statics/static_solver.hpp"

#include "forces/network_forces.hpp"
#include "membrane_cases.hpp"
#include "membrane_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

// A 10 mm square leaflet, n x n quads, clamped on three edges (tethers 1e4 x the stiffest
// segment); the edge y = L is free, like a valve leaflet's free edge.
ib::test::MembraneCase flap(int n, ib::PressureSplit split) {
  const double L = 1e-2;
  ib::test::QuadNet q = ib::test::build_quad_net(ib::test::square_grid(L, L, n, n), ib::test::membrane_E,
                                                 ib::test::membrane_h);
  double s_max = 0.0;
  for (const fg::Segment& s : q.net.segments) s_max = std::max(s_max, s.stiffness);
  for (const fg::Index p : q.boundary_points)
    if (q.net.points(1, p) < L - 1e-9) q.net.tethers.push_back({p, q.net.points.col(p), 1e4 * s_max});
  ib::test::MembraneCase c;
  c.forces.add(ib::make_springs(q.net));
  c.forces.add(ib::make_tethers(q.net));
  c.forces.add(ib::make_pressure_load(q.net, "membrane", ib::test::membrane_ramp(), ib::PressureSide::along_normal,
                                      split));
  Eigen::Index best = 0;
  (q.net.points.colwise() - Eigen::Vector3d(L / 2, L, 0)).colwise().squaredNorm().minCoeff(&best);
  c.centre = best;  // the middle of the free edge
  c.q = std::move(q);
  return c;
}

// The pressure on the centre points only: in Eq. 6's net each midpoint of a free edge hangs
// on one spring (to its element's centre), so it has no stiffness across that spring, and
// with the even split its share p A / 5 across it has no equilibrium without the fluid (the
// solver stalls at 0 %). The static examples use "distribution": "centre" for this reason.
TEST(StaticLoadPath, FreeEdgedLeafletFromZeroLoad) {
  ib::test::MembraneCase c = flap(8, ib::PressureSplit::centre);
  const ib::test::Solved s = ib::test::solve(c);
  ib::test::print_log(s.r);
  const double dmax = (s.r.X - c.q.net.points).colwise().norm().maxCoeff();
  std::printf("flap 8 x 8, free edge y = L: load reached %.1f %%, %d Newton iterations, residual %.3e N "
              "(force scale %.3e N), free-edge centre w = %.4f mm, max |u| = %.4f mm, %.3f s\n",
              100 * s.r.load_factor, s.r.iterations, s.r.residual, s.r.force_scale, s.w * 1e3, dmax * 1e3,
              s.seconds);
  ASSERT_TRUE(s.r.converged);
  EXPECT_EQ(s.r.load_factor, 1.0);
  // An equilibrium at the full load: the residual against the pressure's own size.
  const double f_p = ib::total_force(*c.forces.models()[2], s.r.X, 1.0).norm();
  const double f = ib::total_force(c.forces, s.r.X, 1.0).norm();
  std::printf("  |F| / |F_pressure| = %.2e\n", f / f_p);
  EXPECT_LT(f, 1e-6 * f_p);
  EXPECT_GT(s.w, 1e-4);  // it bulged along +z (the normal) by a fraction of a millimetre at least
}

TEST(StaticLoadPath, ZeroLoadStartWithRoundOffResidualConverges) {
  // The clamped square at rest (tethers 10 x the stiffest segment), its untethered points
  // moved in-plane by 1e-14 m (a strain of 1e-11: the round-off of a network file). At
  // t = 0 the forces in balance are that round-off, ~1e-10 N, and a tolerance relative to
  // them alone (1e-19 N) is below what any solve can reach (round-off floor ~1e-11 N here),
  // so the old test failed at zero load; with the springs' scale, s_max x the mean rest
  // length (~1 N), the start is an equilibrium as it stands, and the load path goes on.
  ib::test::MembraneCase c = ib::test::clamped_square(1e-2, 5, ib::PressureSplit::even, 10.0);
  Eigen::Matrix3Xd X0 = c.q.net.points;
  std::vector<char> tethered(static_cast<std::size_t>(X0.cols()), 0);
  for (const fg::Tether& t : c.q.net.tethers) tethered[static_cast<std::size_t>(t.point)] = 1;
  for (Eigen::Index k = 0; k < X0.cols(); ++k)
    if (!tethered[static_cast<std::size_t>(k)]) X0(0, k) += 1e-14 * std::sin(7.0 * static_cast<double>(k));
  const ib::StaticResult r = ib::solve_static(c.forces, X0);
  ib::test::print_log(r);
  ASSERT_FALSE(r.log.empty());
  std::printf("start at zero load: residual %.3e N against the force scale %.3e N\n", r.log.front().residual,
              r.force_scale);
  EXPECT_TRUE(r.log.front().converged);
  EXPECT_EQ(r.log.front().iterations, 0);
  EXPECT_GT(r.log.front().residual, 0.0);  // the start is not exactly at rest
  EXPECT_GT(r.force_scale, 0.0);
  ASSERT_TRUE(r.converged);
  const double w = r.X(2, c.centre) - c.q.net.points(2, c.centre);
  const ib::test::Solved ref = ib::test::solve(c);  // from the exact rest state
  std::printf("  centre deflection %.7f mm (from the exact rest state %.7f mm)\n", w * 1e3, ref.w * 1e3);
  EXPECT_NEAR(w, ref.w, 1e-6 * ref.w);
}

}  // namespace
