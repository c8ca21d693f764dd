// TetherForces: F = -k (X - anchor), F = -dE/dX, tangent k I, anchors move with the placement.
#include "forces/tether_forces.hpp"

#include "fd_check.hpp"

#include <gtest/gtest.h>

namespace {

TEST(TetherForces, LinearRestoringForceEnergyAndTangent) {
  std::vector<fg::Tether> tethers{{0, {1, 2, 3}, 10.0}, {2, {0, 0, 1}, 3.0}};
  ib::TetherForces t;
  t.append(tethers);
  Eigen::Matrix3Xd X(3, 3);
  X << 1.5, 7, 0.2, 2, 7, -0.1, 3, 7, 1.3;
  const Eigen::Matrix3Xd F = ib::total_force(t, X, 0.0);
  EXPECT_NEAR(F(0, 0), -5.0, 1e-14);
  EXPECT_EQ(F.col(1).norm(), 0.0);
  EXPECT_NEAR(F(2, 2), -0.9, 1e-14);
  EXPECT_NEAR(t.energy(X, 0.0), 0.5 * 10 * 0.25 + 0.5 * 3 * (0.04 + 0.01 + 0.09), 1e-14);
  EXPECT_LT(ib::test::force_energy_error(t, X, 0.0, 1e-6), 1e-8);
  EXPECT_LT(ib::test::tangent_error(t, X, 0.0, 1e-6), 1e-8);
}

TEST(TetherForces, AnchorsMoveWithThePlacement) {
  std::vector<fg::Tether> tethers{{1, {1, 2, 3}, 10.0}};
  ib::TetherForces t;
  t.append(tethers, 4, Eigen::Vector3d(0.5, 0, 0));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.point(0), 5);
  EXPECT_EQ(t.anchor(0), Eigen::Vector3d(1.5, 2, 3));
}

}  // namespace
