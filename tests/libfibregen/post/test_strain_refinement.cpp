// Which strain to trust (docs/ibpost.md): a clamped square membrane (10 mm, h = 0.1 mm,
// E = 5.4 MPa, 16 kPa follower pressure, the paper's even split) solved to static
// equilibrium with ib::statics on successively refined nets, regular (fibres along the
// edges) and irregular (interior nodes jittered by 0.2 h); the maximum first principal strain
// beside the maximum fibre strain. A shear-free net has no stiffness against in-plane shear,
// so the principal strain (which includes the shear) need not converge, while the fibre
// strains should (DESIGN.md). Labelled slow; prints the tables (docs/ibpost.md holds them).
#include "post/element_fields.hpp"

#include "forces/force_sum.hpp"
#include "forces/network_forces.hpp"
#include "statics/static_solver.hpp"
#include "test_networks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace fg {
namespace {

constexpr double side = 10e-3, pressure = 16e3;

struct Row {
  int n = 0;
  bool converged = false;
  double deflection = 0, principal_green = 0, principal_eng = 0, fibre = 0, segment = 0;
  double fibre_at_principal = 0;  // max fibre strain of the element where E1 is largest
  double centre_fibre = 0, centre_principal = 0;  // the element at the membrane's centre
  Index where = -1;
};

// jitter: interior nodes moved by up to this fraction of the spacing (an irregular net).
Row solve(int n, double jitter) {
  const double h = side / n;
  Network net = testing::grid_network(n, n, [h, n, jitter](int i, int j) {
    const bool interior = i > 0 && j > 0 && i < n && j < n;
    const double a = interior ? jitter : 0.0;
    return Eigen::Vector3d((i + a * std::sin(12.9898 * i + 78.233 * j)) * h,
                           (j + a * std::cos(39.3468 * i + 11.135 * j)) * h, 0);
  });
  // Clamp: every point on the boundary (edge midpoints of boundary edges) tethered in place.
  for (Index p = 0; p < net.num_points(); ++p) {
    const Eigen::Vector3d x = net.points.col(p);
    const double tol = 1e-9 * side;
    if (x.x() < tol || x.y() < tol || x.x() > side - tol || x.y() > side - tol)
      net.tethers.push_back({p, x, 1e7});
  }
  ib::ForceSum forces;
  forces.add(ib::make_springs(net));
  forces.add(ib::make_tethers(net));
  forces.add(ib::make_pressure_load(net, "leaflet", {pressure, 1.0, ib::RampShape::linear},
                                    ib::PressureSide::along_normal, ib::PressureSplit::even));
  ib::StaticOptions options;
  options.tolerance = 1e-10;
  // BiCGSTAB preconditioned by the symmetric part's LDLT: sparse LU fill-in makes 64 x 64 slow.
  if (n > 32) options.linear_solver = ib::LinearSolver::bicgstab_ldlt;
  // The irregular net by pseudo-transient continuation (the valves' method): the load-stepped
  // Newton no longer converges on the jittered 32 x 32 net (it stops at 0 % of the load after
  // ~840 Newton and 20 000 relaxation iterations; seen 2026-12-20, already at 406d0f1), while PTC
  // converges in 59 steps. The regular nets keep the load-stepped Newton.
  if (jitter > 0.0) options.method = ib::StaticMethod::ptc;
  const ib::StaticResult r = ib::solve_static(forces, net.points, options);
  std::printf("n = %d: %d Newton, %d relaxation iterations, residual %.3e N, %zu load steps, %s\n", n,
              r.iterations, r.relaxation_iterations, r.residual, r.log.size(),
              r.converged ? "converged" : "NOT converged");
  std::fflush(stdout);

  const PostModel model = build_post_model(net, "membrane");
  const ElementFields f = compute_element_fields(model, r.X);
  Row row;
  row.n = n;
  row.converged = r.converged;
  row.deflection = (r.X.row(2) - net.points.row(2)).cwiseAbs().maxCoeff();
  const std::size_t centre = static_cast<std::size_t>(n / 2) * n + n / 2;  // N1 at the centre
  row.centre_fibre = std::max(f.fibre_strain[0][centre], f.fibre_strain[1][centre]);
  row.centre_principal = f.principal_green_strain[centre];
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double fibre = std::max(f.fibre_strain[0][k], f.fibre_strain[1][k]);
    if (f.principal_green_strain[k] > row.principal_green) {
      row.principal_green = f.principal_green_strain[k];
      row.fibre_at_principal = fibre;
      row.where = static_cast<Index>(k);
    }
    row.principal_eng = std::max(row.principal_eng, f.principal_eng_strain[k]);
    row.fibre = std::max(row.fibre, fibre);
    for (int s = 0; s < 4; ++s) row.segment = std::max(row.segment, f.segment_stretch[s][k] - 1);
  }
  return row;
}

void study(double jitter) {
  std::vector<Row> rows;
  std::printf("\njitter %.2f h\n| n x n | converged | centre deflection [mm] | max principal Green E1 | "
              "max principal eng. strain | max fibre strain (whole fibre) | max segment strain | "
              "fibre strain where E1 is max | centre element: E1 | centre element: fibre strain |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n", jitter);
  // IBPOST_REFINEMENT_SIZES="8,16,32,64" picks the nets (default 8, 16, 32).
  std::vector<int> sizes = {8, 16, 32};
  if (const char* env = std::getenv("IBPOST_REFINEMENT_SIZES")) {
    sizes.clear();
    for (const char* p = env; *p;) {
      char* end = nullptr;
      sizes.push_back(static_cast<int>(std::strtol(p, &end, 10)));
      p = *end ? end + 1 : end;
    }
  }
  for (int n : sizes) {
    const Row r = rows.emplace_back(solve(n, jitter));
    std::printf("| %d x %d | %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.5f | %.5f |\n", r.n, r.n,
                r.converged ? "yes" : "NO", r.deflection * 1e3, r.principal_green, r.principal_eng,
                r.fibre, r.segment, r.fibre_at_principal, r.centre_principal, r.centre_fibre);
    std::fflush(stdout);
  }
  for (const Row& r : rows) EXPECT_TRUE(r.converged) << r.n;
  // Pointwise quantities converge: successive changes of the deflection shrink (and on the
  // regular net those of the centre's fibre strain). The maxima sit at the clamped edge and
  // move with the element centres; the table shows how much they settle.
  ASSERT_GE(rows.size(), 3u);
  const auto m = rows.size();
  auto change = [&](auto get, std::size_t i) { return std::abs(get(rows[i]) - get(rows[i - 1])); };
  const auto deflection = [](const Row& r) { return r.deflection; };
  const auto centre = [](const Row& r) { return r.centre_fibre; };
  std::printf("changes: deflection %.2e, %.2e m; centre fibre strain %.2e, %.2e; max fibre strain %.2e, %.2e; "
              "max E1 %.2e, %.2e\n", change(deflection, m - 2), change(deflection, m - 1), change(centre, m - 2),
              change(centre, m - 1), change([](const Row& r) { return r.fibre; }, m - 2),
              change([](const Row& r) { return r.fibre; }, m - 1),
              change([](const Row& r) { return r.principal_green; }, m - 2),
              change([](const Row& r) { return r.principal_green; }, m - 1));
  EXPECT_LT(change(deflection, m - 1), change(deflection, m - 2));
  if (jitter == 0) {
    EXPECT_LT(change(centre, m - 1), change(centre, m - 2));
  }
}

TEST(StrainRefinement, ClampedSquareMembraneRegularNet) { study(0.0); }
TEST(StrainRefinement, ClampedSquareMembraneIrregularNet) { study(0.2); }

}  // namespace
}  // namespace fg
