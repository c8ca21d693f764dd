// PressureLoad (Section 2.3, Eqs. 7-8): exact p A n on a flat element, zero total on closed
// surfaces, even split and centre-only give the same total, ramps, the side option, and the
// analytic follower-load tangent against finite differences.
#include "forces/pressure_load.hpp"

#include "element/quad_reconstruction.hpp"
#include "fd_check.hpp"
#include "forces/network_forces.hpp"
#include "network/input_error.hpp"
#include "quad_net.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace {

using ib::PressureSide;
using ib::PressureSplit;

ib::PressureRamp constant(double p) { return {p, 0.0, ib::RampShape::linear}; }

// Moves every mesh node by a random vector of size up to `amp` and returns the fibre
// points of the deformed mesh (Eq. 6).
Eigen::Matrix3Xd perturbed(const ib::test::QuadMesh& m, const ib::test::QuadNet& q, double amp,
                           unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  const Eigen::Matrix3Xd nodes = m.nodes + Eigen::Matrix3Xd::NullaryExpr(3, m.nodes.cols(), [&] { return u(rng); });
  return q.points_of_nodes(nodes);
}

TEST(PressureLoad, FlatElementGetsExactlyPressureTimesAreaAlongNormal) {
  // One 3 x 2 rectangle in the plane z = 1, tilted nodes order: n = +z, A = 6.
  const ib::test::QuadMesh m = ib::test::square_grid(3.0, 2.0, 1, 1, 1.0);
  const ib::test::QuadNet q = ib::test::build_quad_net(m, 1e6, 1e-4);
  for (const PressureSplit split : {PressureSplit::even, PressureSplit::centre}) {
    const auto load = ib::make_pressure_load(q.net, "membrane", constant(250.0),
                                             PressureSide::along_normal, split);
    const Eigen::Matrix3Xd F = ib::total_force(*load, q.net.points, 0.0);
    EXPECT_EQ(F.rowwise().sum(), Eigen::Vector3d(0, 0, 250.0 * 6.0));
    if (split == PressureSplit::even)
      for (const fg::Index k : q.net.elements[0].points) EXPECT_EQ(F.col(k), Eigen::Vector3d(0, 0, 300.0));
    else
      EXPECT_EQ(F.col(q.net.elements[0].points[4]), Eigen::Vector3d(0, 0, 1500.0));
  }
  const auto against = ib::make_pressure_load(q.net, "membrane", constant(250.0),
                                              PressureSide::against_normal, PressureSplit::even);
  EXPECT_EQ(ib::total_force(*against, q.net.points, 0.0).rowwise().sum(), Eigen::Vector3d(0, 0, -1500.0));
}

TEST(PressureLoad, VectorAreaIsTheRebuiltQuads) {
  // element_vector_area (Eqs. 7-8 via fg::reconstruct_quad) against the closed form
  // 2 (a3 - b1) x (b1 - a1) used by the tangent, on distorted non-planar points.
  const ib::test::QuadMesh m = ib::test::square_grid(1.0, 1.0, 3, 3);
  const ib::test::QuadNet q = ib::test::build_quad_net(m, 1e6, 1e-4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const Eigen::Matrix3Xd X = q.net.points + Eigen::Matrix3Xd::NullaryExpr(3, q.net.num_points(), [&] { return u(rng); });
  double err = 0.0;
  for (const fg::Element& e : q.net.elements) {
    const ib::PressureElement pe{e.points, e.recon};
    const Eigen::Vector3d a1 = X.col(e.points[0]), a3 = X.col(e.points[1]), b1 = X.col(e.points[2]);
    err = std::max(err, (ib::element_vector_area(X, pe) - 2 * (a3 - b1).cross(b1 - a1)).norm());
  }
  std::printf("max |A_rebuilt - 2 (a3-b1) x (b1-a1)| = %.2e m^2\n", err);
  EXPECT_LT(err, 1e-15);
}

TEST(PressureLoad, ClosedSurfacesFeelNoNetForce) {
  for (const bool sphere : {false, true}) {
    const ib::test::QuadMesh m = sphere ? ib::test::sphere_surface(0.01, 6) : ib::test::cube_surface(0.01, 4);
    const ib::test::QuadNet q = ib::test::build_quad_net(m, 1e6, 1e-4);
    const auto load = ib::make_pressure_load(q.net, "membrane", constant(16e3),
                                             PressureSide::along_normal, PressureSplit::even);
    // A deformed mesh (nodes moved by up to 20 % of an element): Eq. 6 points.
    const Eigen::Matrix3Xd X = perturbed(m, q, sphere ? 1e-3 : 1e-3, 7);
    const Eigen::Matrix3Xd F = ib::total_force(*load, X, 0.0);
    double sum_abs = 0.0;
    for (const fg::Element& e : q.net.elements) sum_abs += 16e3 * ib::element_vector_area(X, {e.points, e.recon}).norm();
    std::printf("%s (%zu quads): |sum f| = %.2e N against sum |f_E| = %.3e N\n",
                sphere ? "sphere" : "cube", q.net.elements.size(), F.rowwise().sum().norm(), sum_abs);
    EXPECT_LT(F.rowwise().sum().norm(), 1e-14 * sum_abs);
    // Outward normals: the pressure does positive work on an expansion, sum f . X > 0.
    EXPECT_GT((F.array() * X.array()).sum(), 0.0);
  }
}

TEST(PressureLoad, EvenSplitAndCentreOnlyGiveTheSameTotal) {
  const ib::test::QuadMesh m = ib::test::square_grid(1e-2, 1e-2, 4, 4);
  const ib::test::QuadNet q = ib::test::build_quad_net(m, 1e6, 1e-4);
  const Eigen::Matrix3Xd X = perturbed(m, q, 5e-4, 9);
  const auto even = ib::make_pressure_load(q.net, "membrane", constant(1e3), PressureSide::along_normal, PressureSplit::even);
  const auto centre = ib::make_pressure_load(q.net, "membrane", constant(1e3), PressureSide::along_normal, PressureSplit::centre);
  const Eigen::Vector3d fe = ib::total_force(*even, X, 0.0).rowwise().sum();
  const Eigen::Vector3d fc = ib::total_force(*centre, X, 0.0).rowwise().sum();
  EXPECT_LT((fe - fc).norm(), 1e-14 * fe.norm());
}

TEST(PressureLoad, RampsReachTheFinalValue) {
  const ib::PressureRamp lin{16e3, 2.0, ib::RampShape::linear};
  const ib::PressureRamp smooth{16e3, 2.0, ib::RampShape::smooth};
  EXPECT_EQ(lin.at(-1.0), 0.0);
  EXPECT_EQ(lin.at(0.0), 0.0);
  EXPECT_DOUBLE_EQ(lin.at(0.5), 4e3);
  EXPECT_DOUBLE_EQ(lin.at(1.0), 8e3);
  EXPECT_EQ(lin.at(2.0), 16e3);
  EXPECT_EQ(lin.at(5.0), 16e3);
  EXPECT_EQ(smooth.at(0.0), 0.0);
  EXPECT_NEAR(smooth.at(0.5), 16e3 * (1 - std::cos(std::numbers::pi / 4)) / 2, 1e-9);
  EXPECT_NEAR(smooth.at(1.0), 8e3, 1e-9);
  EXPECT_EQ(smooth.at(2.0), 16e3);
  // The smooth ramp starts and ends with zero slope.
  EXPECT_LT(smooth.at(1e-3) / 1e-3, 1e-2 * 16e3 / 2.0);
  EXPECT_NEAR((smooth.at(2.0) - smooth.at(2.0 - 1e-4)) / 1e-4, 0.0, 1.0);
  const ib::PressureRamp step{16e3, 0.0, ib::RampShape::smooth};
  EXPECT_EQ(step.at(0.0), 16e3);
  // A late start: zero before it, the same ramp shifted after it.
  const ib::PressureRamp late{16e3, 2.0, ib::RampShape::linear, 0.35};
  EXPECT_EQ(late.at(0.0), 0.0);
  EXPECT_EQ(late.at(0.3499), 0.0);
  EXPECT_EQ(late.at(0.35), 0.0);
  EXPECT_DOUBLE_EQ(late.at(1.35), 8e3);
  EXPECT_EQ(late.at(2.35), 16e3);
  EXPECT_DOUBLE_EQ(late.full_at(), 2.35);
  const ib::PressureRamp late_step{16e3, 0.0, ib::RampShape::linear, 0.35};
  EXPECT_EQ(late_step.at(0.34), 0.0);
  EXPECT_EQ(late_step.at(0.35), 16e3);
}

TEST(PressureLoad, FollowerTangentMatchesFiniteDifferences) {
  const ib::test::QuadMesh m = ib::test::square_grid(1e-2, 1e-2, 2, 2);
  const ib::test::QuadNet q = ib::test::build_quad_net(m, 1e6, 1e-4);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  // Arbitrary points, not those of any quad: the tangent is exact for any configuration.
  const Eigen::Matrix3Xd X = q.net.points + Eigen::Matrix3Xd::NullaryExpr(3, q.net.num_points(), [&] { return u(rng); });
  for (const PressureSplit split : {PressureSplit::even, PressureSplit::centre})
    for (const PressureSide side : {PressureSide::along_normal, PressureSide::against_normal}) {
      const auto load = ib::make_pressure_load(q.net, "membrane", {16e3, 1.0, ib::RampShape::smooth}, side, split);
      const double err = ib::test::tangent_error(*load, X, 0.7, 1e-7);
      std::printf("pressure tangent (%s, %s): max |K - K_fd| / max |K_fd| = %.2e\n",
                  split == PressureSplit::even ? "even" : "centre",
                  side == PressureSide::along_normal ? "+n" : "-n", err);
      EXPECT_LT(err, 1e-8);
    }
}

TEST(PressureLoad, UnknownRegionIsAnInputError) {
  const ib::test::QuadNet q = ib::test::build_quad_net(ib::test::square_grid(1, 1, 1, 1), 1e6, 1e-4);
  try {
    (void)ib::make_pressure_load(q.net, "leaflet", constant(1.0), PressureSide::along_normal, PressureSplit::even);
    FAIL() << "no throw";
  } catch (const fg::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"leaflet\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("membrane"), std::string::npos) << e.what();
  }
}

}  // namespace
