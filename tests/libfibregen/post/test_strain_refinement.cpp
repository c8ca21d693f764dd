// Which strain to trust (docs/ibpost.md): a clamped square membrane (10 mm, h = 0.1 mm,
// E = 5.4 MPa, 16 kPa follower pressure, the paper's even split) solved to static
// equilibrium with ib::statics on successively refined regular nets; the maximum first
// principal strain beside the maximum fibre strain. A shear-free net has no stiffness
// against in-plane shear, so the principal strain (which includes the shear) need not
// converge, while the fibre strains should (DESIGN.md). Labelled slow; prints the table.
#include "post/element_fields.hpp"

#include "forces/force_sum.hpp"
#include "forces/network_forces.hpp"
#include "statics/static_solver.hpp"
#include "test_networks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace fg {
namespace {

constexpr double side = 10e-3, pressure = 16e3;

struct Row {
  int n = 0;
  bool converged = false;
  double deflection = 0, principal_green = 0, principal_eng = 0, fibre = 0, segment = 0;
  double fibre_at_principal = 0;  // max fibre strain of the element where E1 is largest
  Index where = -1;
};

Row solve(int n) {
  const double h = side / n;
  Network net = testing::grid_network(n, n, [h](int i, int j) { return Eigen::Vector3d(i * h, j * h, 0); });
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
  const ib::StaticResult r = ib::solve_static(forces, net.points, options);

  const PostModel model = build_post_model(net, "membrane");
  const ElementFields f = compute_element_fields(model, r.X);
  Row row;
  row.n = n;
  row.converged = r.converged;
  row.deflection = (r.X.row(2) - net.points.row(2)).cwiseAbs().maxCoeff();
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

TEST(StrainRefinement, ClampedSquareMembrane) {
  std::vector<Row> rows;
  std::printf("\n| n x n | converged | centre deflection [mm] | max principal Green E1 | "
              "max principal eng. strain | max fibre strain (whole fibre) | max segment strain | "
              "fibre strain where E1 is max |\n|---|---|---|---|---|---|---|---|\n");
  for (int n : {8, 16, 32, 64}) {
    const Row r = rows.emplace_back(solve(n));
    std::printf("| %d x %d | %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f |\n", r.n, r.n,
                r.converged ? "yes" : "NO", r.deflection * 1e3, r.principal_green, r.principal_eng,
                r.fibre, r.segment, r.fibre_at_principal);
    std::fflush(stdout);
  }
  for (const Row& r : rows) EXPECT_TRUE(r.converged) << r.n;
  // The fibre strain converges: successive changes shrink.
  const double d1 = std::abs(rows[2].fibre - rows[1].fibre), d2 = std::abs(rows[3].fibre - rows[2].fibre);
  std::printf("fibre strain changes: %.2e, %.2e\n", d1, d2);
  EXPECT_LT(d2, d1);
}

}  // namespace
}  // namespace fg
