// Mesh checks and repairs (duplicate nodes, degenerate and non-manifold elements,
// orientation), the gap check between regions, and the summary.
#include "checks/gap_check.hpp"
#include "checks/mesh_checks.hpp"
#include "checks/network_summary.hpp"

#include "construct/build_network.hpp"
#include "network/input_error.hpp"
#include "../mesh/test_meshes.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cstdio>

namespace fg {
namespace {

std::string error_of(QuadMesh mesh) {
  std::vector<std::string> warnings;
  try {
    check_and_repair_mesh(mesh, "m.msh", warnings);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshChecks, CleanMeshPassesUntouched) {
  QuadMesh m = test::cylinder_mesh(12, 3, 1.0, 2.0);
  const QuadArray before = m.quads;
  std::vector<std::string> warnings;
  const MeshRepairCounts c = check_and_repair_mesh(m, "m.msh", warnings);
  EXPECT_EQ(c.merged_nodes, 0);
  EXPECT_EQ(c.flipped_quads, 0);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(m.quads, before);
}

TEST(MeshChecks, DuplicateNodesAreMergedWithACount) {
  // Two quads side by side, each with its own copy of the shared edge's two nodes (as STL
  // and per-object exports write them); the curve on the copy follows the merge.
  QuadMesh m;
  m.nodes.resize(3, 8);
  m.nodes << 0, 1, 1, 0, 1, 2, 2, 1,
             0, 0, 1, 1, 0, 0, 1, 1,
             0, 0, 0, 0, 0, 0, 0, 0;
  m.quads.resize(4, 2);
  m.quads << 0, 4, 1, 5, 2, 6, 3, 7;
  m.quad_surface = {0, 0};
  m.surface_names = {"s"};
  m.curves = {{"c", {{4, 7}}}};
  std::vector<std::string> warnings;
  const MeshRepairCounts c = check_and_repair_mesh(m, "m.msh", warnings);
  EXPECT_EQ(c.merged_nodes, 2);
  EXPECT_EQ(m.quads(0, 1), 1);
  EXPECT_EQ(m.quads(3, 1), 2);
  EXPECT_EQ(m.curves[0].lines[0], (LineElement{1, 2}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("merged 2 duplicate nodes"), std::string::npos) << warnings[0];
}

TEST(MeshChecks, OrientationIsRepairedToTheMajority) {
  QuadMesh m = test::grid_mesh(4, 3, 1, 1);
  for (MeshIndex q : {1, 6, 7}) std::swap(m.quads(1, q), m.quads(3, q));  // 3 of 12 reversed
  std::vector<std::string> warnings;
  const MeshRepairCounts c = check_and_repair_mesh(m, "m.msh", warnings);
  EXPECT_EQ(c.flipped_quads, 3);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("flipped 3 quads"), std::string::npos) << warnings[0];
  for (MeshIndex q = 0; q < m.num_quads(); ++q)  // all normals +z again
    EXPECT_GT((m.nodes.col(m.quads(2, q)) - m.nodes.col(m.quads(0, q)))
                  .cross(m.nodes.col(m.quads(3, q)) - m.nodes.col(m.quads(1, q)))
                  .z(),
              0.0);
}

TEST(MeshChecks, MoebiusBandIsAnError) {
  // A band of 8 quads whose ends are joined with a half twist.
  const int n = 8;
  QuadMesh m;
  m.nodes.resize(3, 2 * n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n, w = 0.3;
    for (int s = 0; s < 2; ++s) {
      const double r = 1 + (s ? w : -w) * std::cos(t / 2), z = (s ? w : -w) * std::sin(t / 2);
      m.nodes.col(2 * i + s) << r * std::cos(t), r * std::sin(t), z;
    }
  }
  m.quads.resize(4, n);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (j == 0)  // the twist: the far end's sides swap
      m.quads.col(i) << 2 * i, 2 * j + 1, 2 * j, 2 * i + 1;
    else
      m.quads.col(i) << 2 * i, 2 * j, 2 * j + 1, 2 * i + 1;
  }
  m.quad_surface.assign(n, 0);
  m.surface_names = {"band"};
  const std::string e = error_of(m);
  EXPECT_NE(e.find("surface 'band' cannot be oriented consistently"), std::string::npos) << e;
}

TEST(MeshChecks, DegenerateElementsAreErrorsNamingThem) {
  QuadMesh m = test::grid_mesh(2, 1, 1, 1);
  m.quads(2, 1) = m.quads(1, 1);  // quad 1 repeats a node
  std::string e = error_of(m);
  EXPECT_NE(e.find("degenerate element: quad 1 of surface 'leaflet'"), std::string::npos) << e;
  EXPECT_NE(e.find("repeats node"), std::string::npos) << e;

  m = test::grid_mesh(2, 1, 1, 1);
  // A sliver 5e-9 high: above the duplicate-node tolerance (1e-9 of the diagonal, 2.2e-9), so
  // no nodes merge, but its area 5e-9 is under 1e-8 l_max^2.
  m.nodes.col(m.quads(2, 0)) = m.nodes.col(m.quads(1, 0)) + Eigen::Vector3d(0, 5e-9, 0);
  m.nodes.col(m.quads(3, 0)) = m.nodes.col(m.quads(0, 0)) + Eigen::Vector3d(0, 5e-9, 0);
  e = error_of(m);
  EXPECT_NE(e.find("degenerate element: quad 0"), std::string::npos) << e;
  EXPECT_NE(e.find("below the tolerance"), std::string::npos) << e;
  EXPECT_NE(e.find("at (1, 5e-09, 0) m"), std::string::npos) << e;  // coordinates named
}

TEST(MeshChecks, NonManifoldEdgeIsAnError) {
  // Three quads on one edge (a T-junction of fins).
  QuadMesh m;
  m.nodes.resize(3, 8);
  m.nodes << 0, 1, 1, 0, 0, 0, -1, -1,
             0, 0, 1, 1, 0, 1, 0, 1,
             0, 0, 0, 0, 1, 1, 0, 0;
  m.quads.resize(4, 3);
  m.quads << 0, 0, 0,   // q0 = 0 1 2 3 (flat), q1 = 0 3 5 4 (upright), q2 = 0 6 7 3 (flat, -x):
             1, 3, 6,   // all three hold the edge 0-3
             2, 5, 7,
             3, 4, 3;
  m.quad_surface = {0, 0, 0};
  m.surface_names = {"fins"};
  const std::string e = error_of(m);
  EXPECT_NE(e.find("non-manifold edge from node 3 at (0, 1, 0) m to node 0 at (0, 0, 0) m"), std::string::npos) << e;
  EXPECT_NE(e.find("quads 0, 1 and 2"), std::string::npos) << e;
}

Network two_plates(double gap) {
  // Two 2 x 2 grids of 1 mm quads, the second lifted by `gap` along z: two regions that share no point.
  QuadMesh a = test::grid_mesh(2, 2, 1e-3, 1e-3), b = a;
  b.nodes.row(2).array() += gap;
  QuadMesh m = a;
  const MeshIndex n0 = a.num_nodes();
  m.nodes.conservativeResize(3, 2 * n0);
  m.nodes.rightCols(n0) = b.nodes;
  m.quads.conservativeResize(4, 8);
  m.quads.rightCols(4) = b.quads.array() + n0;
  m.quad_surface = {0, 0, 0, 0, 1, 1, 1, 1};
  m.surface_names = {"anterior", "posterior"};
  m.curves.clear();
  std::vector<std::string> warnings;
  check_and_repair_mesh(m, "m", warnings);
  return build_network(m, parse_fibregen_config(R"({"unit": "m", "surfaces": {"*": {"E": 1e6, "thickness": 1e-4}}})", "c"),
                       warnings);
}

TEST(GapCheck, ReportsTheClosestPairOfSeparateRegions) {
  const Network n = two_plates(0.3e-3);
  const std::vector<RegionGap> gaps = region_gaps(n);
  ASSERT_EQ(gaps.size(), 1u);
  std::printf("gap found %.6g m (exact 3e-4)\n", gaps[0].distance);
  EXPECT_NEAR(gaps[0].distance, 0.3e-3, 1e-15);
  EXPECT_EQ(gaps[0].region_a, 0);
  EXPECT_EQ(gaps[0].region_b, 1);
  EXPECT_NEAR((n.points.col(gaps[0].point_a) - n.points.col(gaps[0].point_b)).norm(), 0.3e-3, 1e-15);
}

TEST(GapCheck, SkipsRegionsThatSharePoints) {
  QuadMesh m = test::grid_mesh(2, 1, 1, 1);
  m.surface_names = {"a", "b"};
  m.quad_surface = {0, 1};  // joined along one edge: its midpoint is shared
  std::vector<std::string> warnings;
  const Network n = build_network(m, parse_fibregen_config(R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}})", "c"),
                                  warnings);
  EXPECT_TRUE(region_gaps(n).empty());
}

TEST(NetworkSummary, CountsAreasAndTheStiffestSpring) {
  const Network n = two_plates(1e-3);
  const NetworkSummary s = summarize_network(n);
  EXPECT_EQ(s.elements, 8);
  EXPECT_EQ(s.points, 2 * (12 + 4));
  EXPECT_EQ(s.segments, 32);
  ASSERT_EQ(s.region_area.size(), 2u);
  EXPECT_NEAR(s.region_area[0], 4e-6, 1e-20);
  // Square 1 mm quads: s = 2 E h A / l^2 = 2 * 1e6 * 1e-4 = 200 N/m everywhere, rest 0.5 mm.
  EXPECT_NEAR(s.min_stiffness, 200, 1e-10);
  EXPECT_NEAR(s.max_stiffness, 200, 1e-10);
  EXPECT_NEAR(s.max_rest_length, 0.5e-3, 1e-18);
  EXPECT_EQ(s.stiffest_owner, "region 'anterior'");
  const auto lines = summary_lines(n, s);
  EXPECT_NE(lines[0].find("32 points, 32 segments, 8 elements, 0 chords, 0 tethers"), std::string::npos) << lines[0];
}

}  // namespace
}  // namespace fg
