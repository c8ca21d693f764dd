// The fold angle (crimping indicator, issue 8) on nets with exact answers: a flat grid (0),
// a grid folded along one mesh line by theta (theta beside the line, 0 elsewhere), a closed
// cylinder of N quads around (360/N), a region boundary (neighbours in the other region
// ignored); the summary statistics.
#include "post/element_fields.hpp"
#include "post/fold_angle.hpp"
#include "post/frame_summary.hpp"

#include "test_networks.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

namespace fg {
namespace {

constexpr double h = 1e-3;  // grid spacing [m]
constexpr int nx = 6, ny = 4, fold_column = 3;  // fold along the mesh line x = 3 h

Network regular_grid() {
  return testing::grid_network(nx, ny, [](int i, int j) { return Eigen::Vector3d(i * h, j * h, 0); });
}

// Y with the points whose flat position (in X, z = 0) lies right of the grid line
// x = line h rotated by theta about that line (as it lies in Y: a line that earlier folds
// right of it left alone).
Eigen::Matrix3Xd fold_at(const Eigen::Matrix3Xd& X, Eigen::Matrix3Xd Y, int line, double theta_deg) {
  const Eigen::Vector3d on_line(line * h, 0, 0);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(theta_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (Eigen::Index p = 0; p < X.cols(); ++p)
    if (X(0, p) > line * h + 1e-9 * h) Y.col(p) = on_line + R * (Y.col(p) - on_line);
  return Y;
}

// The points right of the line x = fold_column h rotated about it by theta: the elements of
// columns fold_column - 1 and fold_column meet at theta, all others lie flat against their
// neighbours.
Eigen::Matrix3Xd folded(const Eigen::Matrix3Xd& X, double theta_deg) {
  return fold_at(X, X, fold_column, theta_deg);
}

int column(Index element) { return static_cast<int>(element % nx); }  // grid_network's order

const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -0.4, 0.9).normalized()).toRotationMatrix();
const Eigen::Vector3d shift(1e-3, 2e-3, -3e-3);

TEST(FoldAngle, FlatGridsHaveNoFold) {
  for (const Network& net : {regular_grid(), testing::planar_network(7, 5)}) {
    const PostModel model = build_post_model(net, "test");
    const ElementFields f = compute_element_fields(model, testing::mapped(net.points, rotation, shift));
    double worst = 0, worst_reference = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      worst = std::max(worst, f.fold_angle_deg[k]);
      worst_reference = std::max(worst_reference, model.reference_fold_angle_deg[k]);
    }
    std::printf("flat %zu-element grid: max fold %.3e deg (reference %.3e deg)\n", f.size(), worst,
                worst_reference);
    EXPECT_LT(worst, 1e-12);  // rounding of the rotated coordinates only
    EXPECT_EQ(worst_reference, 0.0);  // z = 0 exactly: the normals are parallel exactly
    double opposite = 0;  // the rebuilt quad's normal: -n_E for a planar quad (docs/ibpost.md)
    for (std::size_t k = 0; k < f.size(); ++k) {
      EXPECT_NEAR(f.fibre_normal[k].norm(), 1.0, 1e-15);
      opposite = std::max(opposite, (f.fibre_normal[k] + f.normal[k]).norm());
    }
    std::printf("  |n_E + rebuilt quad normal| <= %.2e\n", opposite);
    EXPECT_LT(opposite, 1e-14);
  }
}

TEST(FoldAngle, NeighboursShareAnEdgeMidpoint) {
  const Network net = regular_grid();
  const ElementNeighbours nb = element_neighbours(net);
  ASSERT_EQ(nb.offset.size(), net.elements.size() + 1);
  // Each interior edge joins two elements: 2 ((nx-1) ny + nx (ny-1)) entries.
  EXPECT_EQ(nb.adjacent.size(), static_cast<std::size_t>(2 * ((nx - 1) * ny + nx * (ny - 1))));
  EXPECT_EQ(nb.offset[1] - nb.offset[0], 2);  // a corner
  const Index interior = 1 * nx + 2;            // element (2, 1)
  const std::vector<Index> expected = {interior - nx, interior - 1, interior + 1, interior + nx};
  EXPECT_EQ(std::vector<Index>(nb.adjacent.begin() + nb.offset[interior],
                               nb.adjacent.begin() + nb.offset[interior + 1]),
            expected);
}

TEST(FoldAngle, GridFoldedAlongAMeshLineGivesTheFoldAngle) {
  const Network net = regular_grid();
  const PostModel model = build_post_model(net, "test");
  for (double theta : {1.0, 5.0, 29.0, 31.0, 60.0, 90.0, 135.0, 175.0, 179.9}) {  // 29, 31: either side of the crimp threshold
    // Folded, then moved rigidly: the angle is a property of the shape only.
    const Eigen::Matrix3Xd X = testing::mapped(folded(net.points, theta), rotation, shift);
    const ElementFields f = compute_element_fields(model, X);
    double beside = 0, elsewhere = 0;  // largest errors against theta and against 0
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int i = column(static_cast<Index>(k));
      if (i == fold_column - 1 || i == fold_column)
        beside = std::max(beside, std::abs(f.fold_angle_deg[k] - theta));
      else
        elsewhere = std::max(elsewhere, f.fold_angle_deg[k]);
    }
    std::printf("fold theta = %6.2f deg: beside the line %.15g deg (max |error| %.2e), elsewhere max %.2e deg\n",
                theta, f.fold_angle_deg[fold_column], beside, elsewhere);
    EXPECT_LT(beside, 1e-9);
    EXPECT_LT(elsewhere, 1e-9);

    // summary.json statistics: 2 ny of nx ny elements are folded by theta.
    const FrameSummary s = summarise_frame(model, f, compute_segment_fields(model, X), X, 0, 0);
    const FoldAngleStats& st = s.regions[0].fold_angle;
    const double folded_fraction = 2.0 / nx;
    EXPECT_EQ(st.count, nx * ny);
    EXPECT_NEAR(st.max, theta, 1e-9);
    EXPECT_NEAR(st.mean, theta * folded_fraction, 1e-9);
    EXPECT_NEAR(st.p95, theta, 1e-9);  // rank 0.95 * 23 = 21.85 lies among the 8 folded ones
    EXPECT_EQ(st.fraction_above, theta > fold_angle_crimp_deg ? folded_fraction : 0.0);
    EXPECT_EQ(s.regions[0].reference_fold_angle.max, 0.0);
  }
}

TEST(FoldAngle, TwoFoldsGiveTheLargerBetweenThem) {
  // Folds theta1 on the line x = 2 h and theta2 on x = 3 h: column 2 lies between them and
  // sees both; the pairs straddle 90 degrees, where the widest neighbour changes how it is
  // picked (fold_angle.cpp).
  const Network net = regular_grid();
  const PostModel model = build_post_model(net, "test");
  for (auto [theta1, theta2] : {std::pair{80.0, 100.0}, {100.0, 80.0}, {120.0, 170.0}, {170.0, 120.0},
                                {10.0, 60.0}, {60.0, 10.0}, {0.5, 179.5}}) {
    const Eigen::Matrix3Xd X = fold_at(net.points, fold_at(net.points, net.points, 3, theta2), 2, theta1);
    const ElementFields f = compute_element_fields(model, X);
    const std::array<double, nx> expected = {0, theta1, std::max(theta1, theta2), theta2, 0, 0};
    double err = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
      err = std::max(err, std::abs(f.fold_angle_deg[k] - expected[column(static_cast<Index>(k))]));
    std::printf("folds %5.1f and %5.1f deg: columns 1-3 %.12g %.12g %.12g deg (max |error| %.2e)\n", theta1,
                theta2, f.fold_angle_deg[1], f.fold_angle_deg[2], f.fold_angle_deg[3], err);
    EXPECT_LT(err, 1e-9);
  }
}

// An nx x 2 strip wrapped into a closed cylinder of n_around planar quads: the midpoints of
// the seam (grid_network's last column of "vertical" edges) are merged into the first.
Network cylinder(int n_around, double radius) {
  const int rows = 2;
  Network net = testing::grid_network(n_around, rows, [=](int i, int j) {
    const double phi = 2 * std::numbers::pi * i / n_around;
    return Eigen::Vector3d(radius * std::cos(phi), radius * std::sin(phi), j * h);
  });
  const Index nh = static_cast<Index>(n_around) * (rows + 1);
  auto v_edge = [&](int i, int j) { return nh + static_cast<Index>(j * (n_around + 1) + i); };
  for (int j = 0; j < rows; ++j) {
    const Index seam = v_edge(n_around, j), first = v_edge(0, j);
    for (Element& e : net.elements)
      for (Index& p : e.points)
        if (p == seam) p = first;
    for (Segment& s : net.segments) {
      if (s.i == seam) s.i = first;
      if (s.j == seam) s.j = first;
    }
  }
  return net;  // the seam's old points stay, unused
}

TEST(FoldAngle, CylinderOfNQuadsAroundGives360OverN) {
  for (int n : {3, 8, 12, 36, 100}) {
    const Network net = cylinder(n, 4e-3);
    const PostModel model = build_post_model(net, "test");
    const ElementFields f = compute_element_fields(model, testing::mapped(net.points, rotation, shift));
    const double expected = 360.0 / n;
    double err = 0, err_reference = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      err = std::max(err, std::abs(f.fold_angle_deg[k] - expected));
      err_reference = std::max(err_reference, std::abs(model.reference_fold_angle_deg[k] - expected));
    }
    std::printf("cylinder N = %3d: fold %.15g deg, expected %.15g (max |error| %.2e, reference %.2e)\n",
                n, f.fold_angle_deg[0], expected, err, err_reference);
    EXPECT_LT(err, 1e-9);
    EXPECT_LT(err_reference, 1e-9);
    // Every element has its two ring neighbours and one along the axis: the seam is closed.
    for (std::size_t k = 0; k < f.size(); ++k)
      EXPECT_EQ(model.neighbours.offset[k + 1] - model.neighbours.offset[k], 3) << k;
  }
}

TEST(FoldAngle, NeighboursInAnotherRegionAreIgnored) {
  // The fold line is the boundary between two regions: no element sees a fold.
  Network net = regular_grid();
  net.regions.push_back({"other", 0});
  for (std::size_t k = 0; k < net.elements.size(); ++k)
    net.elements[k].region = column(static_cast<Index>(k)) >= fold_column ? 1 : 0;
  const PostModel model = build_post_model(net, "test");
  EXPECT_EQ(model.neighbours.adjacent.size(),
            static_cast<std::size_t>(2 * ((nx - 1) * ny + nx * (ny - 1)) - 2 * ny));
  for (std::size_t k = 0; k < net.elements.size(); ++k)
    for (Index q = model.neighbours.offset[k]; q < model.neighbours.offset[k + 1]; ++q)
      EXPECT_EQ(net.elements[model.neighbours.adjacent[q]].region, net.elements[k].region);
  const double theta = 90.0;
  const ElementFields f = compute_element_fields(model, folded(net.points, theta));
  double worst = 0;
  for (double a : f.fold_angle_deg) worst = std::max(worst, a);
  std::printf("fold of %.0f deg on a region boundary: max fold angle %.3e deg (expected 0)\n", theta, worst);
  EXPECT_LT(worst, 1e-9);

  // The same fold one column inside region 0 is seen there, and not by region 1.
  for (std::size_t k = 0; k < net.elements.size(); ++k)
    net.elements[k].region = column(static_cast<Index>(k)) >= fold_column + 1 ? 1 : 0;
  const PostModel inside = build_post_model(net, "test");
  const Eigen::Matrix3Xd X = folded(net.points, theta);
  const ElementFields g = compute_element_fields(inside, X);
  const FrameSummary s = summarise_frame(inside, g, compute_segment_fields(inside, X), X, 0, 0);
  std::printf("fold inside region 0: region 0 max %.15g deg, region 1 max %.3e deg\n",
              s.regions[0].fold_angle.max, s.regions[1].fold_angle.max);
  EXPECT_NEAR(s.regions[0].fold_angle.max, theta, 1e-9);
  EXPECT_LT(s.regions[1].fold_angle.max, 1e-9);
  EXPECT_EQ(s.fold_angle.count, nx * ny);  // over the whole network
  EXPECT_NEAR(s.fold_angle.max, theta, 1e-9);
  EXPECT_NEAR(s.fold_angle.mean, theta * 2 * ny / (nx * ny), 1e-9);
}

TEST(FoldAngle, Statistics) {
  std::vector<double> v;
  for (int i = 100; i >= 0; --i) v.push_back(i);  // 0, 1, ..., 100 in reverse
  const FoldAngleStats s = fold_angle_stats(v);
  EXPECT_EQ(s.count, 101);
  EXPECT_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(s.mean, 50.0);
  EXPECT_DOUBLE_EQ(s.p95, 95.0);  // numpy.percentile(range(101), 95)
  EXPECT_DOUBLE_EQ(s.fraction_above, 70.0 / 101);  // 31 .. 100; exactly 30 is not above
  // Linear between order statistics: numpy.percentile([0, 10, 20, 40], 95) = 37.
  EXPECT_NEAR(fold_angle_stats({40, 0, 20, 10}).p95, 37.0, 1e-12);
  EXPECT_EQ(fold_angle_stats({7.5}).p95, 7.5);
  EXPECT_EQ(fold_angle_stats({}).count, 0);
}

}  // namespace
}  // namespace fg
