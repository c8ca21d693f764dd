// SpringForces: internal forces are balanced (no net force or torque), F = -dE/dX, the
// analytic tangent matches finite differences (stretched and compressed springs), and
// appending with a point offset shifts the indices.
#include "forces/spring_forces.hpp"

#include "fd_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace {

struct RandomSprings {
  Eigen::Matrix3Xd X;
  std::vector<fg::Segment> segments;
};

// n points in a unit box, m springs with rest lengths from 0.5 to 1.5 times their length
// (so some are compressed, some stretched).
RandomSprings random_springs(int n, int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomSprings r;
  r.X = Eigen::Matrix3Xd::NullaryExpr(3, n, [&] { return u(rng); });
  std::uniform_int_distribution<fg::Index> pick(0, n - 1);
  while (static_cast<int>(r.segments.size()) < m) {
    const fg::Index i = pick(rng), j = pick(rng);
    if (i == j) continue;
    const double len = (r.X.col(i) - r.X.col(j)).norm();
    r.segments.push_back({i, j, 1.0 + 9.0 * u(rng), len * (0.5 + u(rng))});
  }
  return r;
}

TEST(SpringForces, InternalForcesSumToZeroAndExertNoTorque) {
  const RandomSprings r = random_springs(50, 200, 1);
  ib::SpringForces springs;
  springs.append(r.segments);
  const Eigen::Matrix3Xd F = ib::total_force(springs, r.X, 0.0);
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < r.X.cols(); ++k) torque += r.X.col(k).cross(F.col(k));
  const double scale = F.cwiseAbs().maxCoeff();
  std::printf("max |F| %.3e N, |sum F| %.3e N, |sum X x F| %.3e N m\n", scale,
              F.rowwise().sum().norm(), torque.norm());
  EXPECT_LT(F.rowwise().sum().norm(), 1e-13 * scale * 200);
  EXPECT_LT(torque.norm(), 1e-13 * scale * 200);
}

TEST(SpringForces, ForceIsMinusEnergyGradient) {
  const RandomSprings r = random_springs(20, 60, 2);
  ib::SpringForces springs;
  springs.append(r.segments);
  const double err = ib::test::force_energy_error(springs, r.X, 0.0, 1e-6);
  std::printf("max |F + dE/dX| / max |F| = %.2e\n", err);
  EXPECT_LT(err, 1e-7);
}

TEST(SpringForces, TangentMatchesFiniteDifferences) {
  const RandomSprings r = random_springs(15, 40, 3);
  ib::SpringForces springs;
  springs.append(r.segments);
  const double err = ib::test::tangent_error(springs, r.X, 0.0, 1e-6);
  std::printf("tangent: max |K - K_fd| / max |K_fd| = %.2e\n", err);
  EXPECT_LT(err, 1e-7);
  // The tangent is symmetric (springs are conservative).
  const Eigen::MatrixXd K = ib::test::analytic_tangent(springs, r.X, 0.0);
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-14 * K.cwiseAbs().maxCoeff());
}

TEST(SpringForces, CompressedSpringHasNegativeGeometricStiffness) {
  // One spring along x, compressed to half its rest length: the transverse stiffness is
  // s (1 - L/|d|) = -s, exactly.
  ib::SpringForces springs;
  const fg::Segment seg{0, 1, 2.0, 2.0};
  springs.append(std::span(&seg, 1));
  Eigen::Matrix3Xd X(3, 2);
  X << 0, 1, 0, 0, 0, 0;
  const Eigen::MatrixXd K = ib::test::analytic_tangent(springs, X, 0.0);
  EXPECT_DOUBLE_EQ(K(0, 0), 2.0);   // axial: s
  EXPECT_DOUBLE_EQ(K(1, 1), -2.0);  // transverse: s (1 - L/|d|)
  EXPECT_DOUBLE_EQ(K(2, 2), -2.0);
  const Eigen::Matrix3Xd F = ib::total_force(springs, X, 0.0);
  EXPECT_DOUBLE_EQ(F(0, 0), -2.0);  // pushed apart: s (|d| - L) = -2 along +x on point 0
  EXPECT_DOUBLE_EQ(springs.energy(X, 0.0), 1.0);
}

// Tension-only springs (mode "static", static.tension_only): compressed springs drop out of
// force, energy and tangent; stretched ones are unchanged; the tangent still matches FD.
TEST(SpringForces, TensionOnlySpringsIgnoreCompression) {
  const RandomSprings r = random_springs(12, 30, 7);
  ib::SpringForces linear, tension;
  linear.append(r.segments);
  tension.append(r.segments);
  tension.set_tension_only(true);
  ib::SpringForces stretched;
  std::vector<fg::Segment> taut;
  for (const auto& g : r.segments)
    if ((r.X.col(g.j) - r.X.col(g.i)).norm() > g.rest_length) taut.push_back(g);
  ASSERT_GT(taut.size(), 3u);
  ASSERT_LT(taut.size(), r.segments.size());
  stretched.append(taut);
  const Eigen::Matrix3Xd F = ib::total_force(tension, r.X, 0.0), Fs = ib::total_force(stretched, r.X, 0.0);
  EXPECT_LT((F - Fs).norm(), 1e-12 * Fs.norm());
  EXPECT_GT((ib::total_force(linear, r.X, 0.0) - Fs).norm(), 1e-3 * Fs.norm());
  EXPECT_NEAR(tension.energy(r.X, 0.0), stretched.energy(r.X, 0.0), 1e-12);
  const double et = ib::test::tangent_error(tension, r.X, 0.0, 1e-7);
  std::printf("tension-only: %zu of %zu springs taut, tangent vs FD %.2e\n", taut.size(), r.segments.size(), et);
  EXPECT_LT(et, 1e-6);
}

TEST(SpringForces, AppendShiftsIndicesByTheOffset) {
  const RandomSprings r = random_springs(10, 20, 4);
  ib::SpringForces one, two;
  one.append(r.segments);
  two.append(r.segments, 10);  // the same structure placed after 10 other points
  Eigen::Matrix3Xd X2 = Eigen::Matrix3Xd::Zero(3, 20);
  X2.rightCols(10) = r.X;
  const Eigen::Matrix3Xd F1 = ib::total_force(one, r.X, 0.0), F2 = ib::total_force(two, X2, 0.0);
  EXPECT_EQ(F2.leftCols(10).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((F2.rightCols(10) - F1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(one.energy(r.X, 0.0), two.energy(X2, 0.0));
}

}  // namespace
