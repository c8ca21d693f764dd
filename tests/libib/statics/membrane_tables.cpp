#include "membrane_tables.hpp"

#include "membrane_reference.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace ib::test {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void print_log(const StaticResult& r) {
  for (const auto& s : r.log)
    std::printf("  t %.4f  step %.4f  %-24s it %3d  |F| %.3e N  %s\n", s.t, s.step, s.method.c_str(),
                s.iterations, s.residual, s.converged ? "ok" : "FAILED");
}

Solved solve(MembraneCase& c, const StaticOptions& o) {
  Solved s;
  const auto t0 = std::chrono::steady_clock::now();
  s.r = solve_static(c.forces, c.q.net.points, o);
  s.seconds = seconds_since(t0);
  if (!s.r.converged) print_log(s.r);
  s.w = s.r.X(2, c.centre) - c.q.net.points(2, c.centre);
  return s;
}

double circle_reference(double a) {
  return clamped_circle_follower(a, membrane_E * membrane_h,
                                          membrane_p).centre_deflection;
}

// The polar net of the clamped circle against the axisymmetric ODE: error table, and the
// relative errors of the centre deflection.
std::vector<double> circle_table(const std::vector<int>& rings) {
  const double a = 5e-3, w_ref = circle_reference(a);
  std::printf("clamped circle a = 5 mm, h = 0.1 mm, E = 5.4 MPa, 16 kPa follower; reference "
              "(axisymmetric ODE, linear fibres, follower) w = %.5f mm\n", w_ref * 1e3);
  std::printf("%4s %4s %7s %10s %10s %6s %5s %8s\n", "nr", "nt", "dof", "w [mm]", "rel.error", "order", "iter", "time [s]");
  std::vector<double> errors;
  for (const int nr : rings) {
    MembraneCase c = clamped_circle(a, nr, 4 * nr);
    const Solved s = solve(c);
    EXPECT_TRUE(s.r.converged) << "nr = " << nr;
    const double err = (s.w - w_ref) / w_ref;
    std::printf("%4d %4d %7ld %10.5f %10.2e %6.2f %5d %8.3f\n", nr, 4 * nr, static_cast<long>(s.r.X.size()),
                s.w * 1e3, err, errors.empty() ? 0.0 : std::log2(std::abs(errors.back() / err)), s.r.iterations, s.seconds);
    errors.push_back(err);
  }
  return errors;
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
      MembraneCase c = clamped_square(1e-2, n, k == 0 ? PressureSplit::even : PressureSplit::centre);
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

// The square's deflection under refinement: a sequence that converges at second order
// (DESIGN.md), its limit by Richardson extrapolation.
void square_table(const std::vector<int>& ns) {
  std::printf("clamped square L = 10 mm, h = 0.1 mm, E = 5.4 MPa, 16 kPa follower, even split\n");
  std::printf("%4s %7s %10s %12s %6s %5s %8s\n", "n", "dof", "w [mm]", "w - w_prev", "order", "iter", "time [s]");
  std::vector<double> w;
  for (const int n : ns) {
    MembraneCase c = clamped_square(1e-2, n);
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

}  // namespace ib::test
