// Clamped edges (fibregen tethers "clamp": true; construct/beam_network.cpp, add_clamp_beams):
// the ghost points and beams fibregen makes, and, through libib's forces, a strip clamped at
// one edge under a tip load against Euler-Bernoulli beam theory, P L^3 / (3 EI).
#include "construct/build_network.hpp"
#include "construct/fibregen_config.hpp"
#include "checks/mesh_checks.hpp"
#include "forces/force_sum.hpp"
#include "forces/network_forces.hpp"
#include "network/input_error.hpp"
#include "../mesh/test_meshes.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace fg {
namespace {

Network build(QuadMesh mesh, const std::string& config_json, std::vector<std::string>* warnings_out = nullptr) {
  std::vector<std::string> warnings;
  check_and_repair_mesh(mesh, "test mesh", warnings);
  Network n = build_network(mesh, parse_fibregen_config(config_json, "clamp.json"), warnings);
  if (warnings_out) *warnings_out = warnings;
  return n;
}

std::string strip_config(double bending, bool clamp, double tether = 1e4) {
  return R"({"unit": "m", "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4, "bending": )" + std::to_string(bending) +
         R"(}}, "tethers": {"bottom": {"stiffness": )" + std::to_string(tether) + R"(, "clamp": )" +
         (clamp ? "true" : "false") + "}}}";
}

TEST(ClampBeams, GhostPointsMirrorTheCentresAndAreTethered) {
  // 4 x 3 quads of 2 mm (x) by 1 mm (y), the curve "bottom" (y = 0) tethered and clamped: its
  // 4 edge midpoints are each the a1 of one element, whose fibre a1-c-a3 runs along y. Each gets a
  // ghost G = 2 m - c at y = -0.5 mm, tethered with m's stiffness, and the straight beam
  // c - m - G with the element's in-fibre stiffness D (A/l) / (l/2)^3.
  const double hx = 2e-3, hy = 1e-3, D = 2 * 5.4e6 * 1e-12 / 12, k_y = D * hx / std::pow(hy / 2, 3);
  const QuadMesh mesh = test::grid_mesh(4, 3, hx, hy);
  const Network hinged = build(mesh, strip_config(2, false));
  const Network n = build(mesh, strip_config(2, true));
  ASSERT_EQ(n.num_points(), hinged.num_points() + 4);
  ASSERT_EQ(n.beams.size(), hinged.beams.size() + 4);
  ASSERT_EQ(n.tethers.size(), hinged.tethers.size() + 4);
  EXPECT_EQ(hinged.tethers.size(), 4u);
  double worst_mirror = 0, worst_stiffness = 0;
  for (std::size_t q = 0; q < 4; ++q) {
    const Beam& b = n.beams[hinged.beams.size() + q];
    const Tether& t = n.tethers[hinged.tethers.size() + q];
    const Element& e = n.elements[q];  // the bottom row
    EXPECT_EQ(b.i, e.points[4]);
    EXPECT_EQ(b.k, e.points[0]);
    EXPECT_EQ(b.j, t.point);
    EXPECT_GE(t.point, hinged.num_points());
    const Eigen::Vector3d G = n.points.col(b.j);
    worst_mirror = std::max(worst_mirror, (G - (2 * n.points.col(b.k) - n.points.col(b.i))).norm());
    EXPECT_NEAR(G.y(), -hy / 2, 1e-15);
    EXPECT_EQ(t.anchor, G);
    EXPECT_EQ(t.stiffness, 1e4);
    EXPECT_EQ(b.rest_curvature, Eigen::Vector3d::Zero());
    worst_stiffness = std::max(worst_stiffness, std::abs(b.stiffness - k_y) / k_y);
  }
  std::printf("clamped edge: 4 ghost points, max mirror error %.1e m, max relative stiffness error %.1e\n",
              worst_mirror, worst_stiffness);
  EXPECT_LT(worst_mirror, 1e-18);
  EXPECT_LT(worst_stiffness, 1e-12);
  // The points, segments and elements before the ghosts are those of the hinged network.
  EXPECT_EQ(n.points.leftCols(hinged.num_points()), hinged.points);
  EXPECT_EQ(n.segments.size(), hinged.segments.size());
}

TEST(ClampBeams, WithoutBendingNothingIsClampedAndItSaysSo) {
  std::vector<std::string> warnings;
  const Network n = build(test::grid_mesh(2, 2, 1e-3, 1e-3),
                          R"({"unit": "m", "surfaces": {"*": {"E": 1e6, "thickness": 1e-4}},
                              "tethers": {"bottom": {"stiffness": 1e4, "clamp": true}}})",
                          &warnings);
  EXPECT_TRUE(n.beams.empty());
  EXPECT_EQ(n.tethers.size(), 2u);
  bool said = false;
  for (const auto& w : warnings) said = said || w.find("\"clamp\" holds no edge") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(ClampBeams, ClampMustBeABoolean) {
  try {
    parse_fibregen_config(R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}},
                              "tethers": {"annulus": {"stiffness": 1e4, "clamp": 1}}})", "bad.json");
    FAIL() << "a numeric clamp was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: tethers.\"annulus\".clamp: expected true or false, got 1"),
              std::string::npos)
        << e.what();
  }
}

// The tangent (linear theory: the flat, unstretched strip) of a 2 x ny strip along y (width 2 W,
// length L) whose bottom edge is tethered, with or without "clamp".
struct Strip {
  Network net;
  Eigen::MatrixXd K;
};

Strip strip(int ny, bool clamp, double L, double W) {
  Strip s{build(test::grid_mesh(2, ny, W, L / ny), strip_config(1, clamp, 1e7)), {}};
  ib::ForceSum forces;
  forces.add(ib::make_springs(s.net));
  forces.add(ib::make_tethers(s.net));
  forces.add(ib::make_beams(s.net));
  Eigen::SparseMatrix<double> K;
  EXPECT_TRUE(ib::tangent_matrix(forces, s.net.points, 0.0, K));
  s.K = Eigen::MatrixXd(K);
  return s;
}

TEST(ClampBeams, ClampedStripMatchesCantileverTheory) {
  // P/2 along z at each of the two top edge midpoints (the a3 of the top elements): both fibre
  // lines along y bend alike and the lines across stay straight, so the strip is a cantilever
  // of EI = D 2W (D = E h^3 / 12, Poisson's ratio 0). Along a fibre line the points are evenly
  // ds = L / (2 ny) apart, from G at -ds through m at 0: with both held, the discrete clamp sits
  // at -ds/2, so the tip deflection converges to P L^3 / (3 EI) at first order and to
  // P (L + ds/2)^3 / (3 EI) at second order (as the tethered-pair cantilever of
  // tests/libib/forces/test_beam_forces.cpp).
  const double L = 1e-2, W = 1e-3, P = 1e-6, EI = 5.4e6 * 1e-12 / 12 * 2 * W;
  const double exact = P * L * L * L / (3 * EI);
  double previous = 0.0;
  for (int ny : {8, 16, 32, 64}) {
    const double ds = L / (2 * ny);
    const Strip s = strip(ny, true, L, W);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(s.K.rows());
    const Index tip[2] = {s.net.elements[2 * ny - 2].points[1], s.net.elements[2 * ny - 1].points[1]};
    for (const Index t : tip) f(3 * t + 2) = P / 2;
    const Eigen::VectorXd u = s.K.ldlt().solve(f);
    const double w = (u(3 * tip[0] + 2) + u(3 * tip[1] + 2)) / 2;
    const double err = std::abs(w - exact) / exact;
    const double clamp_err = std::abs(w / (P * std::pow(L + ds / 2, 3) / (3 * EI)) - 1);
    const double order = previous > 0 ? std::log2(previous / err) : 0.0;
    std::printf("clamped strip ny = %2d: tip %.6e m (beam theory %.6e), relative error %.2e, order %.2f; "
                "against the clamp at -ds/2: %.1e\n",
                ny, w, exact, err, order, clamp_err);
    // The two lines alike, to the rounding of a tangent that spans the 1e7 N/m tethers down to
    // the strip's 3 EI / L^3 ~ 1e-3 N/m (a twist would differ at order 1).
    EXPECT_LT(std::abs(u(3 * tip[0] + 2) - u(3 * tip[1] + 2)), 1e-6 * w);
    if (previous > 0) {
      EXPECT_GT(order, 0.95);
    }
    EXPECT_LT(clamp_err, 0.5 / (ny * ny));
    previous = err;
  }
  EXPECT_LT(previous, 0.015);
}

TEST(ClampBeams, HingedStripIsAMechanism) {
  // The same strip tethered without "clamp": its first row turns about the tethered midpoints
  // without bending a beam, a zero-energy mode of the tangent; clamped, the tangent is definite.
  const double L = 1e-2, W = 1e-3;
  auto smallest = [&](bool clamp) {
    const Strip s = strip(8, clamp, L, W);
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.K, Eigen::EigenvaluesOnly).eigenvalues()(0) /
           s.net.beams.front().stiffness;
  };
  const double hinged = smallest(false), clamped = smallest(true);
  std::printf("strip 2 x 8: smallest eigenvalue of the tangent / k_b: hinged %.2e, clamped %.2e\n", hinged, clamped);
  EXPECT_LT(std::abs(hinged), 1e-9);
  EXPECT_GT(clamped, 1e-6);
}

}  // namespace
}  // namespace fg
