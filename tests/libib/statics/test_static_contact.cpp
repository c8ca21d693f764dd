// Penalty contact in the static solver: two clamped leaflets 1 mm apart, pressed into each
// other by 16 kPa each (alone each would bulge 2.26 mm, through the other), stay apart by at
// least the contact distance minus a tolerance.
#include "forces/contact_penalty.hpp"
#include "forces/network_forces.hpp"
#include "membrane_cases.hpp"
#include "statics/static_solver.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

namespace {

TEST(StaticContact, PressedLeafletsStayApart) {
  const double L = 1e-2, gap = 1e-3;
  const int n = 9;
  const ib::test::QuadMesh m = ib::test::two_sheets(L, L, n, gap);
  ib::test::QuadNet q = ib::test::build_quad_net(m, ib::test::membrane_E, ib::test::membrane_h, {"lower", "upper"});
  double s_max = 0.0;
  for (const fg::Segment& s : q.net.segments) s_max = std::max(s_max, s.stiffness);
  ib::test::clamp_boundary(q, 1e4 * s_max);

  // Fibre points are h/2 = 0.56 mm apart: a contact distance of 1.4 x that cannot be slipped through.
  const ib::ContactParams contact{0.8e-3, s_max};
  const ib::PressureRamp ramp = ib::test::membrane_ramp();
  ib::ForceSum forces;
  forces.add(ib::make_springs(q.net));
  forces.add(ib::make_tethers(q.net));
  forces.add(ib::make_pressure_load(q.net, "lower", ramp, ib::PressureSide::along_normal, ib::PressureSplit::even));
  forces.add(ib::make_pressure_load(q.net, "upper", ramp, ib::PressureSide::against_normal, ib::PressureSplit::even));
  forces.add(ib::make_region_contact(q.net, 0, contact));
  ASSERT_EQ(forces.models().size(), 5u);

  const auto t0 = std::chrono::steady_clock::now();
  const ib::StaticResult r = ib::solve_static(forces, q.net.points);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& s : r.log)
    std::printf("  t %.4f  step %.4f  %-24s it %3d  |F| %.3e N  %s\n", s.t, s.step, s.method.c_str(),
                s.iterations, s.residual, s.converged ? "ok" : "FAILED");
  ASSERT_TRUE(r.converged);

  // Smallest distance between a point of one leaflet and a point of the other (brute force).
  std::vector<fg::Index> lower, upper;
  for (fg::Index k = 0; k < q.net.num_points(); ++k) (q.net.points(2, k) < gap / 2 ? lower : upper).push_back(k);
  double d_min = 1e30, z_lower = -1e30, z_upper = 1e30;
  for (const fg::Index a : lower) {
    z_lower = std::max(z_lower, r.X(2, a));
    for (const fg::Index b : upper) d_min = std::min(d_min, (r.X.col(a) - r.X.col(b)).norm());
  }
  for (const fg::Index b : upper) z_upper = std::min(z_upper, r.X(2, b));
  std::printf("contact distance %.3f mm: smallest leaflet-leaflet distance %.4f mm; highest lower point "
              "z = %.4f mm, lowest upper point z = %.4f mm; %d Newton iterations, %.2f s, %zu contact pairs\n",
              contact.distance * 1e3, d_min * 1e3, z_lower * 1e3, z_upper * 1e3, r.iterations, seconds,
              static_cast<const ib::ContactPenalty&>(*forces.models()[4]).pairs(r.X).size());
  EXPECT_GT(d_min, 0.9 * contact.distance);
  EXPECT_LT(z_lower, z_upper);  // no point passed through the other leaflet
}

}  // namespace
