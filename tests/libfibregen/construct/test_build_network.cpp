// Network construction (Eq. 6, chords, tethers, the bending beams of issue 8) on small meshes
// with numbers worked out by hand, and the invariants: per region sum s r^2 = 2 E h A; per
// chord sum s l^2 = E_c A_c L; fibre 1 and fibre 2 of each element meet at its centre.
#include "construct/build_network.hpp"
#include "construct/fibregen_config.hpp"
#include "construct/segment_owner.hpp"
#include "checks/mesh_checks.hpp"
#include "checks/network_summary.hpp"
#include "element/quad_reconstruction.hpp"
#include "mesh/read_mesh.hpp"
#include "mesh/triangle_split.hpp"
#include "network/input_error.hpp"
#include "../mesh/test_meshes.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace fg {
namespace {

constexpr double E = 5.4e6, h = 1e-4, Ec = 3e8, Ac = 4e-7;

FibregenConfig config(const std::string& extra = "") {
  return parse_fibregen_config(
      R"({"unit": "m", "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4}})" + extra + "}", "test.json");
}

Network build(QuadMesh mesh, const FibregenConfig& c, std::vector<std::string>* warnings_out = nullptr) {
  std::vector<std::string> warnings;
  check_and_repair_mesh(mesh, "test mesh", warnings);
  Network n = build_network(mesh, c, warnings);
  if (warnings_out) *warnings_out = warnings;
  return n;
}

// Sum s r^2 over a region's segments against 2 E h A (Eq. 6 stiffness), as relative error.
double region_energy_error(const Network& n, Index region) {
  const std::vector<SegmentOwner> owner = segment_owners(n);
  double sum = 0, area = 0;
  for (std::size_t k = 0; k < n.segments.size(); ++k)
    if (owner[k].region == region) sum += n.segments[k].stiffness * n.segments[k].rest_length * n.segments[k].rest_length;
  for (const Element& e : n.elements)
    if (e.region == region) area += e.area;
  const Material& m = n.materials[static_cast<std::size_t>(n.regions[static_cast<std::size_t>(region)].material)];
  return std::abs(sum - 2 * m.E * m.thickness * area) / (2 * m.E * m.thickness * area);
}

// Every element's segments are a1-c, c-a3, b1-c, c-b3, c is the midpoint of a1a3 and b1b3,
// and the element rebuilds its quad (Eqs. 7-8).
void expect_fibres_meet_at_centres(const Network& n, const QuadMesh& mesh) {
  ASSERT_EQ(n.segments.size() - [&] { std::size_t c = 0; for (auto& ch : n.chords) c += ch.segments.size(); return c; }(),
            4 * n.elements.size());
  for (std::size_t k = 0; k < n.elements.size(); ++k) {
    const Element& e = n.elements[k];
    const Segment* s = &n.segments[4 * k];
    EXPECT_EQ(s[0].i, e.points[0]); EXPECT_EQ(s[0].j, e.points[4]);
    EXPECT_EQ(s[1].i, e.points[4]); EXPECT_EQ(s[1].j, e.points[1]);
    EXPECT_EQ(s[2].i, e.points[2]); EXPECT_EQ(s[2].j, e.points[4]);
    EXPECT_EQ(s[3].i, e.points[4]); EXPECT_EQ(s[3].j, e.points[3]);
    const Eigen::Vector3d c = n.points.col(e.points[4]);
    EXPECT_LT((c - (n.points.col(e.points[0]) + n.points.col(e.points[1])) / 2).norm(), 1e-15);
    EXPECT_LT((c - (n.points.col(e.points[2]) + n.points.col(e.points[3])) / 2).norm(), 1e-15);
    const ElementPoints p{n.points.col(e.points[0]), n.points.col(e.points[1]), n.points.col(e.points[2]),
                          n.points.col(e.points[3]), c};
    const QuadNodes N = reconstruct_quad(p, e.recon), M = quad_corners(mesh, static_cast<MeshIndex>(k));
    for (int a = 0; a < 4; ++a) EXPECT_LT((N[static_cast<std::size_t>(a)] - M[static_cast<std::size_t>(a)]).norm(), 1e-12);
  }
}

TEST(BuildNetwork, RegularGridByHand) {
  // 3 x 2 quads of 2 mm (x) by 1 mm (y): A = 2e-6 m^2. Fibre 1 joins the midpoints of N1N2
  // and N3N4, so it runs along y: l = 1 mm, s = 2 E h A / l^2 = 2 * 5.4e6 * 1e-4 * 2e-6 / 1e-6
  // = 2160 N/m, rest 0.5 mm; fibre 2 runs along x: l = 2 mm, s = 540 N/m, rest 1 mm.
  // Points: 3*3 + 2*4 = 17 edges + 6 centres = 23.
  const QuadMesh mesh = test::grid_mesh(3, 2, 2e-3, 1e-3);
  const Network n = build(mesh, config());
  EXPECT_EQ(n.num_points(), 23);
  EXPECT_EQ(n.segments.size(), 24u);
  ASSERT_EQ(n.elements.size(), 6u);
  for (std::size_t k = 0; k < n.segments.size(); ++k) {
    const bool fibre1 = k % 4 < 2;
    EXPECT_NEAR(n.segments[k].stiffness, fibre1 ? 2160.0 : 540.0, 1e-9);
    EXPECT_NEAR(n.segments[k].rest_length, fibre1 ? 0.5e-3 : 1e-3, 1e-18);
  }
  for (const Element& e : n.elements) {
    EXPECT_NEAR(e.area, 2e-6, 1e-20);
    EXPECT_NEAR(e.recon[0], 1.0, 1e-12);  // N1 = c + (a1 - c) + (b1 - c) on a parallelogram
    EXPECT_NEAR(e.recon[1], 1.0, 1e-12);
    EXPECT_NEAR(e.recon[2], 0.0, 1e-12);
  }
  // Neighbours share their edge midpoints: element 0's b3 is element 1's b1 (fibre 2 continues
  // in +x), element 0's a3 is element 3's a1 (fibre 1 continues in +y).
  EXPECT_EQ(n.elements[0].points[3], n.elements[1].points[2]);
  EXPECT_EQ(n.elements[0].points[1], n.elements[3].points[0]);
  EXPECT_EQ(n.materials.size(), 1u);
  EXPECT_EQ(n.regions.at(0).name, "leaflet");
  std::printf("regular grid: energy invariant error %.2e\n", region_energy_error(n, 0));
  EXPECT_LT(region_energy_error(n, 0), 1e-14);
  expect_fibres_meet_at_centres(n, mesh);
}

TEST(BuildNetwork, JitteredQuadByHand) {
  // One quad N = (0,0), (1.2,0.1), (1.0,0.9), (-0.1,1.1) [m]. Shoelace area:
  // (0*0.1 - 1.2*0) + (1.2*0.9 - 1.0*0.1) + (1.0*1.1 - (-0.1)*0.9) + (-0.1*0 - 0*1.1) = 0.98 + 1.19
  // = 2.17 -> A = 1.085. a1 = (0.6, 0.05), a3 = (0.45, 1.0): l1^2 = 0.15^2 + 0.95^2 = 0.925;
  // b1 = (-0.05, 0.55), b3 = (1.1, 0.5): l2^2 = 1.15^2 + 0.05^2 = 1.325.
  QuadMesh m;
  m.nodes.resize(3, 4);
  m.nodes << 0, 1.2, 1.0, -0.1, 0, 0.1, 0.9, 1.1, 0, 0, 0, 0;
  m.quads.resize(4, 1);
  m.quads << 0, 1, 2, 3;
  m.quad_surface = {0};
  m.surface_names = {""};  // unnamed: matched by "*"
  const Network n = build(m, config());
  ASSERT_EQ(n.elements.size(), 1u);
  EXPECT_NEAR(n.elements[0].area, 1.085, 1e-14);
  const double s1 = 2 * E * h * 1.085 / 0.925, s2 = 2 * E * h * 1.085 / 1.325;
  EXPECT_NEAR(n.segments[0].stiffness, s1, 1e-9 * s1);
  EXPECT_NEAR(n.segments[1].stiffness, s1, 1e-9 * s1);
  EXPECT_NEAR(n.segments[2].stiffness, s2, 1e-9 * s2);
  EXPECT_NEAR(n.segments[0].rest_length, std::sqrt(0.925) / 2, 1e-15);
  EXPECT_NEAR(n.segments[2].rest_length, std::sqrt(1.325) / 2, 1e-15);
  EXPECT_LT((n.points.col(n.elements[0].points[4]) - Eigen::Vector3d(0.525, 0.525, 0)).norm(), 1e-15);
  expect_fibres_meet_at_centres(n, m);
}

TEST(BuildNetwork, JitteredGridInvariants) {
  const QuadMesh mesh = test::grid_mesh(12, 9, 1e-3, 1.3e-3, 0.3);
  const Network n = build(mesh, config());
  double area = 0;
  for (const Element& e : n.elements) area += e.area;
  // Only interior nodes move, so the outline and the total area stay 12 mm x 11.7 mm.
  std::printf("jittered grid: area %.15g (exact 1.404e-4), energy invariant error %.2e\n", area,
              region_energy_error(n, 0));
  EXPECT_NEAR(area, 12e-3 * 11.7e-3, 1e-18);
  EXPECT_LT(region_energy_error(n, 0), 1e-13);
  expect_fibres_meet_at_centres(n, mesh);
}

TEST(BuildNetwork, CylinderByHand) {
  // n = 16 around, m = 5 along, R = 5 mm, H = 10 mm: each quad a rectangle of c = 2 R sin(pi/16)
  // by dz = 2 mm. Fibre 1 runs along z (l = dz), fibre 2 around (l = c). The seam is shared:
  // points = 16*6 + 16*5 edges + 80 centres = 256.
  const double R = 5e-3, H = 10e-3, c = 2 * R * std::sin(std::numbers::pi / 16), dz = 2e-3;
  const QuadMesh mesh = test::cylinder_mesh(16, 5, R, H);
  const Network n = build(mesh, config(R"(, "tethers": {"inlet": {"stiffness": 2e3}})"));
  EXPECT_EQ(n.num_points(), 256);
  const double A = c * dz;
  for (const Element& e : n.elements) EXPECT_NEAR(e.area, A, 1e-12 * A);
  EXPECT_NEAR(n.segments[0].stiffness, 2 * E * h * A / (dz * dz), 1e-9);
  EXPECT_NEAR(n.segments[2].stiffness, 2 * E * h * A / (c * c), 1e-9);
  EXPECT_NEAR(n.segments[2].rest_length, c / 2, 1e-15);
  ASSERT_EQ(n.tethers.size(), 16u);  // the 16 inlet edge midpoints, at z = 0
  for (const Tether& t : n.tethers) {
    EXPECT_EQ(t.anchor.z(), 0.0);
    EXPECT_EQ(t.anchor, Eigen::Vector3d(n.points.col(t.point)));
    EXPECT_NEAR(t.anchor.head<2>().norm(), R * std::cos(std::numbers::pi / 16), 1e-15);
    EXPECT_EQ(t.stiffness, 2e3);
  }
  std::printf("cylinder: energy invariant error %.2e\n", region_energy_error(n, 0));
  EXPECT_LT(region_energy_error(n, 0), 1e-13);
  expect_fibres_meet_at_centres(n, mesh);
}

TEST(BuildNetwork, LeafletWithChordAndPapillaryPointByHand) {
  // tests/data/meshes/leaflet_chord_22.msh (see make_test_meshes.py): four 1 mm quads; the
  // chord runs along x = 1 through leaflet edges 2-5 and 5-8 and leaves the leaflet at node 8
  // (1, 2, 0) down to the papillary point (1, 2, -2) via node 11 (1, 2, -1).
  // Chord points from the papillary end: P = (1,2,-2), (1,2,-1.5), (1,2,-0.5) of its own,
  // then the leaflet's midpoints (1,1.5,0) and (1,0.5,0): segments 0.5, 1, sqrt(0.5), 1 mm.
  const FibregenConfig c = parse_fibregen_config(
      R"({"unit": "mm", "surfaces": {"leaflet": {"E": 5.4e6, "thickness": 1e-4}},
          "chords": {"chord_*": {"E": 3e8, "area": 4e-7}},
          "tethers": {"annulus": {"stiffness": 1e4}, "papillary_*": {"stiffness": 1e5}}})",
      "test.json");
  std::vector<std::string> warnings;
  const QuadMesh mesh = read_mesh(IB_SOURCE_DIR "/tests/data/meshes/leaflet_chord_22.msh", {1e-3, 0}, warnings);
  const Network n = build(mesh, c);
  EXPECT_EQ(n.num_points(), 12 + 4 + 3);
  EXPECT_EQ(n.segments.size(), 16u + 4u);
  ASSERT_EQ(n.chords.size(), 1u);
  const Chord& ch = n.chords[0];
  EXPECT_EQ(ch.name, "chord_1");
  const std::vector<Eigen::Vector3d> expected = {{1e-3, 2e-3, -2e-3}, {1e-3, 2e-3, -1.5e-3}, {1e-3, 2e-3, -0.5e-3},
                                                 {1e-3, 1.5e-3, 0}, {1e-3, 0.5e-3, 0}};
  ASSERT_EQ(ch.points.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_LT((n.points.col(ch.points[k]) - expected[k]).norm(), 1e-15) << "chord point " << k;
  // The leaflet part uses the leaflet's own fibre points (ids below 16 = 12 midpoints + 4 centres).
  EXPECT_LT(ch.points[3], 16);
  EXPECT_LT(ch.points[4], 16);
  EXPECT_GE(ch.points[0], 16);
  const double lengths[] = {0.5e-3, 1e-3, std::sqrt(0.5) * 1e-3, 1e-3};
  double sum = 0, L = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const Segment& s = n.segments[static_cast<std::size_t>(ch.segments[k])];
    EXPECT_NEAR(s.rest_length, lengths[k], 1e-18);
    EXPECT_NEAR(s.stiffness, Ec * Ac / lengths[k], 1e-9);
    sum += s.stiffness * s.rest_length * s.rest_length;
    L += lengths[k];
  }
  std::printf("chord: sum s l^2 = %.15g, E_c A_c L = %.15g\n", sum, Ec * Ac * L);
  EXPECT_NEAR(sum, Ec * Ac * L, 1e-14 * Ec * Ac * L);
  // Tethers: the two annulus edge midpoints (1e4) and the papillary point (1e5).
  ASSERT_EQ(n.tethers.size(), 3u);
  int annulus = 0, papillary = 0;
  for (const Tether& t : n.tethers) {
    if (t.point == ch.points[0]) {
      ++papillary;
      EXPECT_EQ(t.stiffness, 1e5);
    } else {
      ++annulus;
      EXPECT_EQ(t.stiffness, 1e4);
      EXPECT_EQ(t.anchor.y(), 0.0);
    }
  }
  EXPECT_EQ(annulus, 2);
  EXPECT_EQ(papillary, 1);
  for (std::size_t k = 0; k < 16; ++k) EXPECT_NEAR(n.segments[k].stiffness, 2 * E * h, 1e-9);  // A = l^2
  EXPECT_LT(region_energy_error(n, 0), 1e-14);
  expect_fibres_meet_at_centres(n, mesh);
}

TEST(BuildNetwork, TriangleMeshSplitIntoQuadsByHand) {
  // A unit square as two triangles: the split gives 6 quads of area 1/6 each (the medians cut
  // a triangle into six equal parts; each quad holds two), 11 nodes (4 + 5 edge midpoints +
  // 2 centroids) and a warning with the count.
  QuadMesh m;
  m.nodes.resize(3, 4);
  m.nodes << 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0;
  m.surface_names = {"square"};
  m.curves = {{"edge", {{0, 1}}}};
  const MeshIndex split = split_triangles_into_quads(m, {{{0, 1, 2}, 0}, {{0, 2, 3}, 0}});
  EXPECT_EQ(split, 2);
  EXPECT_EQ(m.num_quads(), 6);
  EXPECT_EQ(m.num_nodes(), 11);
  ASSERT_EQ(m.curves[0].lines.size(), 2u);  // the curve along 0-1 now runs through its midpoint
  EXPECT_LT((m.nodes.col(m.curves[0].lines[0][1]) - Eigen::Vector3d(0.5, 0, 0)).norm(), 1e-16);
  const Network n = build(m, config(R"(, "tethers": {"edge": {"stiffness": 1}})"));
  for (const Element& e : n.elements) EXPECT_NEAR(e.area, 1.0 / 6, 1e-15);
  EXPECT_EQ(n.tethers.size(), 2u);  // midpoints of the two halves of edge 0-1
  EXPECT_LT(region_energy_error(n, 0), 1e-14);
  expect_fibres_meet_at_centres(n, m);
}

TEST(BuildNetwork, MaterialsFollowExactNamesBeforeGlobs) {
  QuadMesh mesh = test::grid_mesh(2, 1, 1, 1);
  mesh.surface_names = {"anterior", "posterior"};
  mesh.quad_surface = {0, 1};
  const FibregenConfig c = parse_fibregen_config(
      R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}, "anterior": {"E": 2, "thickness": 3, "material": "stiff"}}})",
      "c.json");
  const Network n = build(mesh, c);
  ASSERT_EQ(n.regions.size(), 2u);
  EXPECT_EQ(n.materials[static_cast<std::size_t>(n.regions[0].material)].name, "stiff");
  EXPECT_EQ(n.materials[static_cast<std::size_t>(n.regions[0].material)].E, 2.0);
  EXPECT_EQ(n.materials[static_cast<std::size_t>(n.regions[1].material)].name, "*");
}

void expect_error(const QuadMesh& mesh, const std::string& cfg, const std::string& needle) {
  try {
    build(mesh, parse_fibregen_config(cfg, "c.json"));
    ADD_FAILURE() << "no error; expected one naming " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(BuildNetwork, ConfigErrorsNameTheGroup) {
  const QuadMesh mesh = test::grid_mesh(2, 2, 1, 1);
  expect_error(mesh, R"({"unit": "m", "surfaces": {"anterior": {"E": 1, "thickness": 1}}})", "'anterior'");
  expect_error(mesh, R"({"unit": "m", "surfaces": {"post*": {"E": 1, "thickness": 1}}})", "no material for surface 'leaflet'");
  expect_error(mesh, R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "chords": {"chord_9": {"E": 1, "area": 1}}})",
               "no curve named 'chord_9'");
  expect_error(mesh, R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "tethers": {"rim": {"stiffness": 1}}})",
               "no group named 'rim'");
  std::vector<std::string> warnings;
  build(mesh, parse_fibregen_config(R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "tethers": {"pap*": {"stiffness": 1}}})", "c.json"),
        &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("\"pap*\" matches no group"), std::string::npos) << warnings[0];
}

TEST(BuildNetwork, TetherOnALeafletNodeWarnsThatItHoldsNoPoint) {
  // A physical point at a leaflet corner node: nodes are not fibre points (Eq. 6 uses edge
  // midpoints and centres), so nothing is tethered there, and fibregen says so.
  QuadMesh mesh = test::grid_mesh(2, 2, 1, 1);
  mesh.points = {{"corner", {0}}};
  std::vector<std::string> warnings;
  const Network n = build(mesh, parse_fibregen_config(R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}},
      "tethers": {"corner": {"stiffness": 5}, "bottom": {"stiffness": 7}}})", "c.json"), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("group 'corner' holds no network point"), std::string::npos) << warnings[0];
  EXPECT_EQ(n.tethers.size(), 2u);  // the two "bottom" edge midpoints
}

TEST(BuildNetwork, ChordErrorsNameTheChord) {
  QuadMesh mesh = test::grid_mesh(2, 2, 1, 1);
  const std::string cfg = R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "chords": {"c*": {"E": 1, "area": 1}}})";
  // Two separate pieces: edges 0-1 and 7-8.
  mesh.curves = {{"c_broken", {{0, 1}, {7, 8}}}};
  expect_error(mesh, cfg, "chord 'c_broken' (chords.\"c*\"): is not one connected path");
  // A branch: three lines meeting at node 4.
  mesh.curves = {{"c_branch", {{1, 4}, {3, 4}, {4, 5}}}};
  expect_error(mesh, cfg, "chord 'c_branch' (chords.\"c*\"): is not one connected path: 3 line elements meet");
  // Entirely off the leaflet.
  mesh.nodes.conservativeResize(3, 11);
  mesh.nodes.col(9) << 0, 0, 1;
  mesh.nodes.col(10) << 0, 0, 2;
  mesh.curves = {{"c_free", {{9, 10}}}};
  expect_error(mesh, cfg, "chord 'c_free' (chords.\"c*\"): touches no leaflet");
  // A closed loop around a quad.
  mesh.curves = {{"c_loop", {{0, 1}, {1, 4}, {4, 3}, {3, 0}}}};
  expect_error(mesh, cfg, "chord 'c_loop' (chords.\"c*\"): is not one connected path: it is a closed loop");
}

TEST(FibregenConfig, ParsesAndRejects) {
  const FibregenConfig c = parse_fibregen_config(
      R"({"unit": "mm", "mesh_size": 0.5, "surfaces": {"anterior": {"E": 5.4e6, "thickness": 1.0e-4}, "*": {"E": 5.4e6, "thickness": 1.0e-4}},
          "chords": {"chord_*": {"E": 3.0e8, "area": 4.0e-7}},
          "tethers": {"annulus": {"stiffness": 1.0e4}, "papillary_*": {"stiffness": 1.0e5}}})",
      "issue.json");
  EXPECT_EQ(c.unit, LengthUnit::mm);
  EXPECT_EQ(metres_per_unit(c.unit), 1e-3);
  EXPECT_EQ(c.mesh_size, 0.5);
  ASSERT_EQ(c.surfaces.size(), 2u);
  EXPECT_EQ(c.surfaces[0].pattern, "anterior");  // file order kept
  EXPECT_EQ(c.tethers[1].stiffness, 1e5);
  const FibregenConfig again = parse_fibregen_config(resolved_config_json(c), "resolved.json");
  EXPECT_EQ(resolved_config_json(again), resolved_config_json(c));

  auto fails_with = [](const std::string& text, const std::string& needle) {
    try {
      parse_fibregen_config(text, "bad.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("bad.json: ", 0), 0u) << e.what();
    }
  };
  fails_with(R"({"unit": "m", "surfaces": {}, "colour": 1})", "colour: unknown key");
  fails_with(R"({"unit": "m", "surfaces": {"a": {"E": 1, "thickness": 1, "nu": 0.3}}})", "surfaces.\"a\".nu: unknown key");
  fails_with(R"({"unit": "m", "surfaces": {"a": {"thickness": 1}}})", "surfaces.\"a\".E: missing");
  fails_with(R"({"unit": "m", "surfaces": {"a": {"E": -1, "thickness": 1}}})", "surfaces.\"a\".E: expected a number > 0, got -1");
  fails_with(R"({"unit": "inch", "surfaces": {}})", "unit: expected one of");
  fails_with(R"({"unit": "m", "chords": {}})", "surfaces: missing");
  fails_with(R"({"surfaces": {"a": {"E": 1, "thickness": 1}}})", "unit: missing");  // no guessed unit
  // Too large to mean anything, and E h^3 / 12 of it would overflow the beams' stiffness.
  fails_with(R"({"unit": "m", "surfaces": {"a": {"E": 1, "thickness": 1e300}}})", "surfaces.\"a\".thickness: expected a number <= 1e+15");
  fails_with(R"({"unit": "m", "surfaces": {}, "tethers": {"a": {"stiffness": "big"}}})", "tethers.\"a\".stiffness: expected a number");
  fails_with(R"({"unit": "m", "surfaces": )", "not valid JSON");
}

// ---- bending beams (issue 8) ----------------------------------------------------------------

bool is_centre(const Network& n, Index p) {
  return std::any_of(n.elements.begin(), n.elements.end(), [&](const Element& e) { return e.points[4] == p; });
}

Eigen::Vector3d X(const Network& n, Index p) { return n.points.col(p); }

// The beam's frame (t, w, n) of network.hpp, recomputed from the points.
Eigen::Matrix3d beam_frame(const Network& n, const Beam& b) {
  const Eigen::Vector3d t = (X(n, b.j) - X(n, b.i)).normalized();
  const Eigen::Vector3d r = X(n, b.frame) - X(n, b.k);
  const Eigen::Vector3d w = (r - t.dot(r) * t).normalized();
  Eigen::Matrix3d f;
  f << t, w, t.cross(w);
  return f;
}

TEST(BuildNetworkBeams, FlatGridCountsStiffnessAndStraightRest) {
  // 4 x 3 quads of 2 mm (x) by 1 mm (y), bending 2: 2 beams per element (24) and one per
  // interior edge (3*3 vertical + 4*2 horizontal = 17) -> 41. Fibre 1 runs along y: l = 1 mm,
  // width A/l = 2 mm, ds = l/2; fibre 2 along x: l = 2 mm, width 1 mm, ds = 1 mm; cross beams
  // (centre - midpoint - centre) have the same ds on a uniform grid.
  const double hx = 2e-3, hy = 1e-3, D = 2 * E * h * h * h / 12;
  const double k_y = D * hx / std::pow(hy / 2, 3), k_x = D * hy / std::pow(hx / 2, 3);
  const QuadMesh mesh = test::grid_mesh(4, 3, hx, hy);
  const Network n = build(mesh, parse_fibregen_config(
      R"({"unit": "m", "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4, "bending": 2}}})", "test.json"));
  ASSERT_EQ(n.beams.size(), 41u);
  int element_beams = 0;
  double max_rest = 0, max_stiffness_error = 0;
  for (const Beam& b : n.beams) {
    const Eigen::Vector3d t = X(n, b.j) - X(n, b.i);
    const bool along_y = std::abs(t.y()) > std::abs(t.x());
    const double k = along_y ? k_y : k_x;
    max_stiffness_error = std::max(max_stiffness_error, std::abs(b.stiffness - k) / k);
    max_rest = std::max(max_rest, b.rest_curvature.norm());
    element_beams += is_centre(n, b.k);
    // k halfway between i and j, the frame point off the line.
    EXPECT_LT((X(n, b.k) - (X(n, b.i) + X(n, b.j)) / 2).norm(), 1e-15);
    EXPECT_GT((X(n, b.frame) - X(n, b.k)).cross(t.normalized()).norm(), 0.4e-3);
  }
  std::printf("flat grid beams: k_b (y) %.6g, (x) %.6g N/m, max relative stiffness error %.2e, max |C| %.2e m\n",
              k_y, k_x, max_stiffness_error, max_rest);
  EXPECT_EQ(element_beams, 24);
  EXPECT_LT(max_stiffness_error, 1e-12);
  // Rounding only: a few ulp of the largest coordinate (8 mm); a bend of radius 1 m would give
  // |C| = ds^2/R = 2.5e-7 m.
  EXPECT_LT(max_rest, 8 * std::numeric_limits<double>::epsilon() * 8e-3);
  const auto lines = summary_lines(n, summarize_network(n));
  EXPECT_NE(lines[0].find(", 41 beams"), std::string::npos) << lines[0];
  EXPECT_NE(lines.back().find("bending beam stiffness"), std::string::npos) << lines.back();
}

TEST(BuildNetworkBeams, BendingZeroOrUnsetGivesNoBeams) {
  const QuadMesh mesh = test::grid_mesh(3, 2, 1e-3, 1e-3);
  EXPECT_TRUE(build(mesh, config()).beams.empty());
  const Network n = build(mesh, parse_fibregen_config(
      R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1, "bending": 0, "bending_rest": "flat"}}})", "test.json"));
  EXPECT_TRUE(n.beams.empty());
  EXPECT_EQ(summary_lines(n, summarize_network(n))[0].find("beams"), std::string::npos);
}

TEST(BuildNetworkBeams, CrossBeamToARegionWithoutBendingHasHalfTheModulus) {
  // Two unit quads side by side, only "anterior" (quad 0) bends: its 2 element beams and the
  // cross beam over the shared edge x = 1, with the mean EI = (EI + 0)/2 and ds = 1/2.
  QuadMesh mesh = test::grid_mesh(2, 1, 1, 1);
  mesh.surface_names = {"anterior", "posterior"};
  mesh.quad_surface = {0, 1};
  const Network n = build(mesh, parse_fibregen_config(
      R"({"unit": "m", "surfaces": {"anterior": {"E": 12, "thickness": 1, "bending": 1, "bending_rest": "flat"},
                       "posterior": {"E": 12, "thickness": 1}}})", "c.json"));
  ASSERT_EQ(n.beams.size(), 3u);
  const double EI = 12.0 / 12 * 1 * 1;  // D = E h^3 / 12 = 1, width = A / l = 1
  EXPECT_NEAR(n.beams[0].stiffness, EI / 0.125, 1e-12);
  EXPECT_NEAR(n.beams[1].stiffness, EI / 0.125, 1e-12);
  EXPECT_NEAR(n.beams[2].stiffness, EI / 2 / 0.125, 1e-12);
  EXPECT_EQ(n.beams[2].i, n.elements[0].points[4]);
  EXPECT_EQ(n.beams[2].k, n.elements[0].points[3]);  // b3 of quad 0 = b1 of quad 1
  EXPECT_EQ(n.beams[2].j, n.elements[1].points[4]);
  EXPECT_EQ(n.beams[2].frame, n.elements[0].points[0]);
}

TEST(BuildNetworkBeams, CylinderInitialRestCurvatureAndFlat) {
  // n = 32 quads around a circle of R = 5 mm, 3 along H = 6 mm. Around the circle the fibre
  // line alternates edge midpoints m (radius R) and centres c (radius R cos(pi/n)), spaced
  // ds = R sin(pi/n). Within an element the line is straight (c = (b1 + b3)/2): C = 0; at m the
  // polygon turns by 2 pi/n: C = c + c' - 2 m = -2 R sin^2(pi/n) radially = 2 ds^2/R, so the
  // mean over the line is ds^2/R, the continuous circle's |X''| ds^2.
  const int nc = 32, nz = 3;
  const double R = 5e-3, H = 6e-3, ds = R * std::sin(std::numbers::pi / nc);
  const QuadMesh mesh = test::cylinder_mesh(nc, nz, R, H);
  const std::string cfg = R"({"unit": "m", "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4, "bending": 1, "bending_rest": ")";
  const Network n = build(mesh, parse_fibregen_config(cfg + R"(initial"}}})", "test.json"));
  // 2 per element, the n (nz - 1) interior circumferential edges, all n nz axial edges (the seam too).
  ASSERT_EQ(n.beams.size(), static_cast<std::size_t>(2 * nc * nz + nc * (nz - 1) + nc * nz));
  double sum_around = 0, max_ct = 0, max_straight = 0, max_frame_error = 0, min_cn = 1e9, max_cn = 0, min_n_share = 1;
  int around = 0, cross = 0;
  for (const Beam& b : n.beams) {
    const Eigen::Matrix3d f = beam_frame(n, b);
    const Eigen::Vector3d C = X(n, b.i) - 2 * X(n, b.k) + X(n, b.j);
    max_frame_error = std::max(max_frame_error, (f * b.rest_curvature - C).norm() / (ds * ds / R));
    if (std::abs(f.col(0).z()) > 0.5 || is_centre(n, b.k)) {  // axial, or within an element: straight
      max_straight = std::max(max_straight, b.rest_curvature.norm());
      if (std::abs(f.col(0).z()) < 0.5) {
        ++around;
        sum_around += b.rest_curvature.norm();
      }
      continue;
    }
    ++around;
    ++cross;
    sum_around += b.rest_curvature.norm();
    max_ct = std::max(max_ct, std::abs(b.rest_curvature.x()));
    // The component normal to the surface: along the radius at m, pointing inwards.
    const Eigen::Vector3d radial(X(n, b.k).x(), X(n, b.k).y(), 0);
    const double normal = -C.dot(radial.normalized());
    min_cn = std::min(min_cn, normal);
    max_cn = std::max(max_cn, normal);
    // How much of C the frame's n (= t x w, w from the frame point) carries; the rest is in w,
    // as w leans off the tangent plane where X_frame - m dips below it.
    min_n_share = std::min(min_n_share, std::abs(b.rest_curvature.z()) / b.rest_curvature.norm());
    EXPECT_NEAR(b.rest_curvature.norm(), 2 * ds * ds / R, 1e-9 * ds * ds / R);
  }
  const double mean = sum_around / around;
  std::printf("cylinder beams (n = %d, R = %g m, ds = %.6g m): cross beams |C| normal to the surface %.9g .. %.9g "
              "(expected 2 ds^2/R = %.9g), mean |C| around %.9g (ds^2/R = %.9g), max |C.t| %.2e, max |C| of "
              "straight beams %.2e, frame round trip %.2e, min |C.n|/|C| %.6f\n",
              nc, R, ds, min_cn, max_cn, 2 * ds * ds / R, mean, ds * ds / R, max_ct, max_straight, max_frame_error,
              min_n_share);
  EXPECT_EQ(cross, nc * nz);
  EXPECT_EQ(around, 2 * nc * nz);
  EXPECT_NEAR(min_cn, 2 * ds * ds / R, 1e-9 * ds * ds / R);
  EXPECT_NEAR(max_cn, 2 * ds * ds / R, 1e-9 * ds * ds / R);
  EXPECT_NEAR(mean, ds * ds / R, 1e-9 * ds * ds / R);
  EXPECT_LT(max_ct, 1e-12 * ds * ds / R);
  EXPECT_LT(max_straight, 1e-12 * ds * ds / R);
  EXPECT_LT(max_frame_error, 1e-12);

  const Network flat = build(mesh, parse_fibregen_config(cfg + R"(flat"}}})", "test.json"));
  ASSERT_EQ(flat.beams.size(), n.beams.size());
  for (std::size_t k = 0; k < flat.beams.size(); ++k) {
    EXPECT_EQ(flat.beams[k].rest_curvature, Eigen::Vector3d::Zero());
    EXPECT_EQ(flat.beams[k].stiffness, n.beams[k].stiffness);
  }
}

TEST(BuildNetworkBeams, UnstructuredMeshesCountAndFrameRoundTrip) {
  // A jittered grid and a triangle mesh split into quads (where fibres switch family across
  // edges): 2 beams per quad plus one per edge shared by two quads (counted here from the mesh
  // itself); element beams k_b = D (A/l) / (l/2)^3; with "initial" the stored C, turned back
  // by the frame of network.hpp, is X_i - 2 X_k + X_j of the points.
  QuadMesh split;
  split.nodes.resize(3, 5);
  split.nodes << 0, 1, 1, 0, 0.5, 0, 0, 1, 1, 0.5, 0, 0, 0, 0, 0.1;
  split.surface_names = {"fan"};
  split_triangles_into_quads(split, {{{0, 1, 4}, 0}, {{1, 2, 4}, 0}, {{2, 3, 4}, 0}, {{3, 0, 4}, 0}});
  const double D = E * h * h * h / 12;
  for (const QuadMesh& mesh : {test::grid_mesh(6, 5, 1e-3, 1.2e-3, 0.3), split}) {
    std::map<std::pair<MeshIndex, MeshIndex>, int> quads_of_edge;
    for (MeshIndex q = 0; q < mesh.num_quads(); ++q)
      for (int a = 0; a < 4; ++a) {
        const MeshIndex u = mesh.quads(a, q), v = mesh.quads((a + 1) % 4, q);
        ++quads_of_edge[{std::min(u, v), std::max(u, v)}];
      }
    std::size_t interior = 0;
    for (const auto& [edge, count] : quads_of_edge) interior += count == 2;
    const Network n = build(mesh, parse_fibregen_config(
        R"({"unit": "m", "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4, "bending": 1}}})", "test.json"));
    ASSERT_EQ(n.beams.size(), 2 * n.elements.size() + interior);
    double frame_error = 0, stiffness_error = 0, max_C = 0;
    for (std::size_t b = 0; b < n.beams.size(); ++b) {
      const Beam& beam = n.beams[b];
      const Eigen::Vector3d C = X(n, beam.i) - 2 * X(n, beam.k) + X(n, beam.j);
      max_C = std::max(max_C, C.norm());
      frame_error = std::max(frame_error, (beam_frame(n, beam) * beam.rest_curvature - C).norm());
      // Element beams: midpoint - centre - midpoint; cross beams: centre - midpoint - centre.
      const bool element_beam = is_centre(n, beam.k);
      EXPECT_EQ(is_centre(n, beam.i), !element_beam) << "beam " << b;
      EXPECT_EQ(is_centre(n, beam.j), !element_beam) << "beam " << b;
      if (!element_beam) continue;
      const Element& e = *std::find_if(n.elements.begin(), n.elements.end(),
                                       [&](const Element& el) { return el.points[4] == beam.k; });
      const double l = (X(n, beam.j) - X(n, beam.i)).norm(), k = D * e.area / l / std::pow(l / 2, 3);
      stiffness_error = std::max(stiffness_error, std::abs(beam.stiffness - k) / k);
    }
    std::printf("unstructured beams: %zu quads, %zu interior edges, %zu beams, max |C| %.3e m, frame round trip "
                "%.2e m, element-beam stiffness error %.2e\n", n.elements.size(), interior, n.beams.size(), max_C,
                frame_error, stiffness_error);
    EXPECT_LT(frame_error, 1e-12 * max_C);
    EXPECT_LT(stiffness_error, 1e-12);
  }
}

TEST(BuildNetworkBeams, ConfigKeysParseRoundTripAndReject) {
  const FibregenConfig c = parse_fibregen_config(
      R"({"unit": "m", "surfaces": {"a": {"E": 1, "thickness": 1, "bending": 0.5, "bending_rest": "flat"}, "*": {"E": 1, "thickness": 1}}})",
      "b.json");
  EXPECT_EQ(c.surfaces[0].bending, 0.5);
  EXPECT_EQ(c.surfaces[0].bending_rest, BendingRest::flat);
  EXPECT_EQ(c.surfaces[1].bending, 0.0);
  EXPECT_EQ(c.surfaces[1].bending_rest, BendingRest::initial);
  const std::string resolved = resolved_config_json(c);
  EXPECT_NE(resolved.find(R"("bending":0.5,"bending_rest":"flat")"), std::string::npos) << resolved;
  EXPECT_EQ(resolved_config_json(parse_fibregen_config(resolved, "r.json")), resolved);
  auto fails_with = [](const std::string& surface, const std::string& needle) {
    const std::string text = R"({"unit": "m", "surfaces": {"a": {"E": 1, "thickness": 1, )" + surface + "}}}";
    try {
      parse_fibregen_config(text, "bad.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  fails_with(R"("bending": -1)", R"(bad.json: surfaces."a".bending: expected a number >= 0, got -1)");
  fails_with(R"("bending": "stiff")", R"(bad.json: surfaces."a".bending: expected a number >= 0, got "stiff")");
  fails_with(R"("bending_rest": "curved")",
             R"(bad.json: surfaces."a".bending_rest: expected "initial" or "flat", got "curved")");
  fails_with(R"("bending_rest": 1)", R"(bad.json: surfaces."a".bending_rest: expected a string, got 1)");
}

TEST(FibregenConfig, GlobMatching) {
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("*", "anterior"));
  EXPECT_TRUE(glob_match("chord_*", "chord_12"));
  EXPECT_FALSE(glob_match("chord_*", "chord"));
  EXPECT_TRUE(glob_match("p?p*_*", "pap_muscle_1"));
  EXPECT_FALSE(glob_match("a*b", "acbd"));
  EXPECT_TRUE(glob_match("a*b*c", "aXbYbZc"));
  EXPECT_TRUE(is_glob("a*"));
  EXPECT_FALSE(is_glob("annulus"));
}

}  // namespace
}  // namespace fg
