// ibpost's per-element quantities on whole test networks: rigid motions, in-plane affine
// stretches and a curved patch, with exact answers; per-region maxima; bad networks.
#include "post/element_fields.hpp"
#include "post/frame_summary.hpp"

#include "network/input_error.hpp"
#include "test_networks.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace fg {
namespace {

using testing::E_leaflet;

double max_abs(const std::vector<double>& v, double offset = 0) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x - offset));
  return m;
}

// Rebuilt nodes against the reference nodes mapped by x -> A x + t.
double node_error(const ElementFields& f, const PostModel& model, const Eigen::Matrix3d& A,
                  const Eigen::Vector3d& t) {
  double e = 0;
  for (std::size_t k = 0; k < f.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      e = std::max(e, (f.nodes[k][i] - (A * model.reference_nodes[k][i] + t)).norm());
      e = std::max(e, (f.displacement[k][i] - (f.nodes[k][i] - model.reference_nodes[k][i])).norm());
    }
  return e;
}

const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, 1, -0.7).normalized()).toRotationMatrix();
const Eigen::Vector3d shift(2e-3, -1e-3, 4e-3);

TEST(ElementFields, RigidMotionOfPlanarAndCurvedMeshes) {
  for (const Network& net : {testing::planar_network(6, 5), testing::curved_network(6, 5)}) {
    const PostModel model = build_post_model(net, "test");
    const ElementFields f = compute_element_fields(model, testing::mapped(net.points, rotation, shift));
    const double nodes = node_error(f, model, rotation, shift);
    const double strain = std::max(max_abs(f.principal_green_strain), max_abs(f.principal_green_strain_2));
    double fibre = 0, piola = 0;
    for (int a = 0; a < 2; ++a) {
      fibre = std::max(fibre, max_abs(f.fibre_strain[a]));
      piola = std::max(piola, max_abs(f.fibre_piola[a]));
    }
    std::printf("rigid motion: node error %.2e m, |E1|,|E2| <= %.2e, |fibre strain| <= %.2e, "
                "|P| <= %.2e Pa\n", nodes, strain, fibre, piola);
    EXPECT_LT(nodes, 1e-16);  // ~ 2e-14 relative to the 5e-3 m coordinates
    EXPECT_LT(strain, 1e-12);
    EXPECT_LT(fibre, 1e-12);
    EXPECT_LT(piola, 1e-12 * E_leaflet);
    for (std::size_t k = 0; k < f.size(); ++k)
      EXPECT_NEAR(f.area[k], net.elements[k].area, 1e-12 * net.elements[k].area) << "element " << k;
  }
}

TEST(ElementFields, InPlaneStretchOfAPlanarMesh) {
  // x -> lambda x on the irregular planar grid: exact rebuilt nodes, principal Green strain
  // (lambda^2 - 1)/2. The grid is irregular, so the fibres are only roughly along x and y:
  // fibre-direction checks use the regular grid below.
  const Network net = testing::planar_network(7, 6);
  const PostModel model = build_post_model(net, "test");
  for (double lambda : {1.05, 1.3, 1.8}) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    A(0, 0) = lambda;
    const ElementFields f = compute_element_fields(model, testing::mapped(net.points, A));
    const double exact = (lambda * lambda - 1) / 2;
    const double nodes = node_error(f, model, A, Eigen::Vector3d::Zero());
    const double e1 = max_abs(f.principal_green_strain, exact);
    std::printf("lambda %.2f: node error %.2e m, max |E1 - (l^2-1)/2| = %.2e, |E2| <= %.2e\n",
                lambda, nodes, e1, max_abs(f.principal_green_strain_2));
    EXPECT_LT(nodes, 1e-16);
    EXPECT_LT(e1, 1e-13);
    EXPECT_LT(max_abs(f.principal_green_strain_2), 1e-13);
    EXPECT_LT(max_abs(f.principal_stretch, lambda), 1e-13);
    EXPECT_LT(max_abs(f.principal_eng_strain, lambda - 1), 1e-13);
  }
}

TEST(ElementFields, PiolaStressAlongAndAcrossTheStretch) {
  // Regular grid: fibre 2 along x, fibre 1 along y. Stretch lambda along x: fibre 2 carries
  // P = E (lambda - 1), fibre 1 nothing.
  const double h = 1e-3;
  const Network net = testing::grid_network(5, 4, [h](int i, int j) { return Eigen::Vector3d(i * h, j * 0.8 * h, 0); });
  const PostModel model = build_post_model(net, "test");
  for (double lambda : {1.1, 1.4}) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    A(0, 0) = lambda;
    const ElementFields f = compute_element_fields(model, testing::mapped(net.points, A));
    const double along = max_abs(f.fibre_piola[1], E_leaflet * (lambda - 1));
    const double across = max_abs(f.fibre_piola[0]);
    std::printf("lambda %.2f: |P_along - E(l-1)| = %.3e Pa (P = %.6e), |P_across| = %.3e Pa, "
                "fibre strain along %.15f\n", lambda, along, f.fibre_piola[1][0], across, f.fibre_strain[1][0]);
    EXPECT_LT(along, 1e-9 * E_leaflet);
    EXPECT_LT(across, 1e-9 * E_leaflet);
    EXPECT_LT(max_abs(f.fibre_strain[1], lambda - 1), 1e-13);
    EXPECT_LT(max_abs(f.fibre_stretch[1], lambda), 1e-13);
    EXPECT_LT(max_abs(f.fibre_strain[0]), 1e-13);
    for (int s : {2, 3}) EXPECT_LT(max_abs(f.segment_stretch[s], lambda), 1e-13);
  }
}

TEST(ElementFields, SegmentFieldsAndChords) {
  Network net = testing::planar_network(3, 3);
  // A chord from a leaflet point to a new papillary point, two segments.
  const Index top = net.num_points();
  net.points.conservativeResize(3, top + 2);
  net.points.col(top) = net.points.col(0) + Eigen::Vector3d(0, 0, -2e-3);
  net.points.col(top + 1) = net.points.col(0) + Eigen::Vector3d(0, 0, -4e-3);
  const double Ec = 3e8, Ac = 4e-7;
  const Index s0 = static_cast<Index>(net.segments.size());
  net.segments.push_back({0, top, Ec * Ac / 2e-3, 2e-3});
  net.segments.push_back({top, top + 1, Ec * Ac / 2e-3, 2e-3});
  net.chords.push_back({"chord_1", Ec, Ac, {0, top, top + 1}, {s0, s0 + 1}});
  const PostModel model = build_post_model(net, "test");
  Eigen::Matrix3Xd X = net.points;
  X.col(top + 1).z() -= 0.1e-3;  // stretch the lower chord segment by 5 %
  const SegmentFields f = compute_segment_fields(model, X);
  EXPECT_NEAR(f.stretch[s0 + 1], 1.05, 1e-12);
  EXPECT_NEAR(f.stress[s0 + 1], Ec * 0.05, 1e-6 * Ec);
  EXPECT_NEAR(f.stress[s0], 0.0, 1e-6);
  const ElementFields ef = compute_element_fields(model, X);
  const FrameSummary s = summarise_frame(model, ef, f, X, 0.5, 7);
  ASSERT_EQ(s.chords.size(), 1u);
  EXPECT_EQ(s.chords[0].stress.index, s0 + 1);
  EXPECT_NEAR(s.chords[0].tension.value, Ec * Ac * 0.05, 1e-9);
  EXPECT_EQ(s.point_displacement.index, top + 1);
  EXPECT_NEAR(s.point_displacement.value, 0.1e-3, 1e-15);
}

TEST(FrameSummary, FindsTheRegionMaximumAndWhereItIs) {
  Network net = testing::planar_network(4, 4);
  net.regions.push_back({"other", 0});
  for (std::size_t k = 8; k < net.elements.size(); ++k) net.elements[k].region = 1;
  const PostModel model = build_post_model(net, "test");
  Eigen::Matrix3Xd X = net.points;
  const Index c = net.elements[10].points[4];
  X.col(c).x() += 0.2e-3;  // moves element 10's centre: its fibres strain the most
  const ElementFields f = compute_element_fields(model, X);
  const FrameSummary s = summarise_frame(model, f, compute_segment_fields(model, X), X, 0.0, 0);
  ASSERT_EQ(s.regions.size(), 2u);
  EXPECT_EQ(s.regions[0].num_elements, 8);
  EXPECT_EQ(s.regions[1].num_elements, 8);
  const auto& names = s.regions[1].names;
  const auto q = std::find(names.begin(), names.end(), "fibre2_strain") - names.begin();
  EXPECT_EQ(s.regions[1].maxima[q].index, 10);
  EXPECT_LT((s.regions[1].maxima[q].position - X.col(c)).norm(), 1e-15);
  EXPECT_EQ(s.point_displacement.index, c);
}

TEST(PostModel, RejectsAnElementWithoutItsSprings) {
  Network net = testing::planar_network(2, 2);
  net.segments.erase(net.segments.begin() + 5);  // element 1's c-a3 spring
  try {
    build_post_model(net, "net.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    std::printf("message: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("net.json: elements[1]"), std::string::npos);
  }
}

TEST(PostModel, RejectsADegenerateElement) {
  Network net = testing::planar_network(2, 2);
  const Element& e = net.elements[0];
  net.points.col(e.points[2]) = net.points.col(e.points[4]) + (net.points.col(e.points[0]) - net.points.col(e.points[4]));
  net.points.col(e.points[3]) = 2 * net.points.col(e.points[4]) - net.points.col(e.points[2]);
  EXPECT_THROW(build_post_model(net, "net.json"), InputError);
}

}  // namespace
}  // namespace fg
