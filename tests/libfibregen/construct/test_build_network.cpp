// Network construction (Eq. 6, chords, tethers) on small meshes with numbers worked out by
// hand, and the invariants: per region sum s r^2 = 2 E h A; per chord sum s l^2 = E_c A_c L;
// fibre 1 and fibre 2 of each element meet at its centre.
#include "construct/build_network.hpp"
#include "construct/fibregen_config.hpp"
#include "construct/segment_owner.hpp"
#include "checks/mesh_checks.hpp"
#include "element/quad_reconstruction.hpp"
#include "mesh/read_mesh.hpp"
#include "mesh/triangle_split.hpp"
#include "network/input_error.hpp"
#include "../mesh/test_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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
      R"({"surfaces": {"*": {"E": 1, "thickness": 1}, "anterior": {"E": 2, "thickness": 3, "material": "stiff"}}})",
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
  expect_error(mesh, R"({"surfaces": {"anterior": {"E": 1, "thickness": 1}}})", "'anterior'");
  expect_error(mesh, R"({"surfaces": {"post*": {"E": 1, "thickness": 1}}})", "no material for surface 'leaflet'");
  expect_error(mesh, R"({"surfaces": {"*": {"E": 1, "thickness": 1}}, "chords": {"chord_9": {"E": 1, "area": 1}}})",
               "no curve named 'chord_9'");
  expect_error(mesh, R"({"surfaces": {"*": {"E": 1, "thickness": 1}}, "tethers": {"rim": {"stiffness": 1}}})",
               "no group named 'rim'");
  std::vector<std::string> warnings;
  build(mesh, parse_fibregen_config(R"({"surfaces": {"*": {"E": 1, "thickness": 1}}, "tethers": {"pap*": {"stiffness": 1}}})", "c.json"),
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
  const Network n = build(mesh, parse_fibregen_config(R"({"surfaces": {"*": {"E": 1, "thickness": 1}},
      "tethers": {"corner": {"stiffness": 5}, "bottom": {"stiffness": 7}}})", "c.json"), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("group 'corner' holds no network point"), std::string::npos) << warnings[0];
  EXPECT_EQ(n.tethers.size(), 2u);  // the two "bottom" edge midpoints
}

TEST(BuildNetwork, ChordErrorsNameTheChord) {
  QuadMesh mesh = test::grid_mesh(2, 2, 1, 1);
  const std::string cfg = R"({"surfaces": {"*": {"E": 1, "thickness": 1}}, "chords": {"c*": {"E": 1, "area": 1}}})";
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
  fails_with(R"({"surfaces": {}, "colour": 1})", "colour: unknown key");
  fails_with(R"({"surfaces": {"a": {"E": 1, "thickness": 1, "nu": 0.3}}})", "surfaces.\"a\".nu: unknown key");
  fails_with(R"({"surfaces": {"a": {"thickness": 1}}})", "surfaces.\"a\".E: missing");
  fails_with(R"({"surfaces": {"a": {"E": -1, "thickness": 1}}})", "surfaces.\"a\".E: expected a number > 0, got -1");
  fails_with(R"({"unit": "inch", "surfaces": {}})", "unit: expected one of");
  fails_with(R"({"chords": {}})", "surfaces: missing");
  fails_with(R"({"surfaces": {}, "tethers": {"a": {"stiffness": "big"}}})", "tethers.\"a\".stiffness: expected a number");
  fails_with(R"({"surfaces": )", "not valid JSON");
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
