// BeamForces (libib/forces/beam_kernel.hpp): the three-point beam in its rotating frame.
// Verified against: zero force on a straight fibre; the analytic curvature force -EI X''''
// on a circle (second order in the spacing); F = -dW/dX and the tangent by finite
// differences; zero net force and torque; a rigidly moved curved beam stays unloaded; and a
// clamped cantilever under a tip load against P L^3 / (3 EI).
#include "forces/beam_forces.hpp"

#include "fd_check.hpp"
#include "forces/network_forces.hpp"
#include "network/beam_frame.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace {

constexpr double pi = std::numbers::pi;

// Beams along a closed or open chain of points 0..n-1; frame points are the next-but-one
// point (any point off the local line does), or `frame` if given.
std::vector<fg::Beam> chain_beams(const Eigen::Matrix3Xd& X, double kb, bool closed, bool rest_initial) {
  std::vector<fg::Beam> beams;
  const fg::Index n = X.cols();
  for (fg::Index k = closed ? 0 : 1; k < (closed ? n : n - 1); ++k) {
    const fg::Index i = (k + n - 1) % n, j = (k + 1) % n, p = (k + 2) % n;
    fg::Beam b{i, k, j, p, kb, Eigen::Vector3d::Zero()};
    if (rest_initial) b.rest_curvature = fg::beam_curvature_in_frame(X.col(i), X.col(k), X.col(j), X.col(p));
    beams.push_back(b);
  }
  return beams;
}

Eigen::Matrix3Xd circle(int n, double R) {
  Eigen::Matrix3Xd X(3, n);
  for (int k = 0; k < n; ++k) X.col(k) << R * std::cos(2 * pi * k / n), R * std::sin(2 * pi * k / n), 0.0;
  return X;
}

Eigen::Matrix3Xd random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix3Xd X(3, n);
  for (int k = 0; k < n; ++k) X.col(k) << 0.3 * k + 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng);
  return X;
}

TEST(BeamForces, StraightFibreFeelsNoForce) {
  Eigen::Matrix3Xd X(3, 9);
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, -0.5).normalized();
  for (int k = 0; k < 9; ++k) X.col(k) = Eigen::Vector3d(0.1, 0.2, 0.3) + (1e-3 * k * (1 + 0.1 * (k % 3))) * dir;
  ib::BeamForces beams;
  beams.append(chain_beams(X, 7.0, false, false));  // straight at rest; unevenly spaced points
  const Eigen::Matrix3Xd F = ib::total_force(beams, X, 0.0);
  // Unevenly spaced points on a line have B along the line: the straight beam pulls them even.
  // Evenly spaced ones feel exactly nothing:
  for (int k = 0; k < 9; ++k) X.col(k) = Eigen::Vector3d(0.1, 0.2, 0.3) + (1e-3 * k) * dir;
  const double across = (F - dir * (dir.transpose() * F)).cwiseAbs().maxCoeff();
  const double even = ib::total_force(beams, X, 0.0).cwiseAbs().maxCoeff();
  std::printf("straight fibre: max force across the line %.2e N (uneven spacing), max force %.2e N (even)\n",
              across, even);
  const double scale = 7.0 * 1e-3;  // k_b ds: the force of a unit-order bend
  EXPECT_LT(across, 1e-12 * scale);
  EXPECT_LT(even, 1e-12 * scale);
}

TEST(BeamForces, CircleMatchesTheAnalyticCurvatureForceAtSecondOrder) {
  // A ring of radius R, straight at rest, k_b = EI / ds^3: the continuum force per length is
  // -EI X'''' = -EI X / R^4, i.e. EI / R^3 towards the centre, so each point feels EI ds / R^3.
  const double R = 5e-3, EI = 2e-9;
  double previous = 0.0;
  for (int n : {16, 32, 64, 128}) {
    const Eigen::Matrix3Xd X = circle(n, R);
    const double ds = 2 * pi * R / n;
    ib::BeamForces beams;
    beams.append(chain_beams(X, EI / (ds * ds * ds), true, false));
    const Eigen::Matrix3Xd F = ib::total_force(beams, X, 0.0);
    double err = 0.0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d exact = -(EI * ds / (R * R * R)) * X.col(k).normalized();
      err = std::max(err, (F.col(k) - exact).norm() / exact.norm());
    }
    const double order = previous > 0 ? std::log2(previous / err) : 0.0;
    std::printf("circle n = %3d: max relative error %.3e, order %.2f\n", n, err, order);
    if (previous > 0) {
      EXPECT_GT(order, 1.9);
    }
    previous = err;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(BeamForces, ForceIsMinusEnergyGradientAndTangentMatches) {
  const Eigen::Matrix3Xd X0 = random_points(7, 3);
  ib::BeamForces beams;
  beams.append(chain_beams(X0, 5.0, false, true));  // curved at rest (X0)
  Eigen::Matrix3Xd X = random_points(7, 4);          // and deformed
  const double fe = ib::test::force_energy_error(beams, X, 0.0, 1e-6);
  const double te = ib::test::tangent_error(beams, X, 0.0, 1e-6);
  std::printf("curved beams: |F + dW/dX| / |F| = %.2e, tangent error %.2e\n", fe, te);
  EXPECT_LT(fe, 1e-7);
  EXPECT_LT(te, 1e-5);
  ib::BeamForces straight;
  straight.append(chain_beams(X0, 5.0, false, false));
  EXPECT_LT(ib::test::force_energy_error(straight, X, 0.0, 1e-6), 1e-7);
  EXPECT_LT(ib::test::tangent_error(straight, X, 0.0, 1e-6), 1e-7);
}

TEST(BeamForces, ForcesSumToZeroAndCarryNoTorque) {
  const Eigen::Matrix3Xd X0 = random_points(8, 5);
  ib::BeamForces beams;
  beams.append(chain_beams(X0, 3.0, true, true));
  const Eigen::Matrix3Xd X = random_points(8, 6);
  const Eigen::Matrix3Xd F = ib::total_force(beams, X, 0.0);
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (int k = 0; k < 8; ++k) torque += X.col(k).cross(F.col(k));
  const double scale = F.cwiseAbs().maxCoeff();
  std::printf("net force %.2e, net torque %.2e (max nodal force %.2e)\n", F.rowwise().sum().norm(), torque.norm(),
              scale);
  EXPECT_LT(F.rowwise().sum().norm(), 1e-13 * scale);
  EXPECT_LT(torque.norm(), 1e-13 * scale);
}

TEST(BeamForces, RigidlyMovedCurvedBeamStaysUnloaded) {
  // The rest curvature turns with the beam's frame: a rotated and shifted ring that is
  // curved at rest feels nothing. A rest curvature fixed in space would pull it back with
  // about k_b |C| per point.
  const Eigen::Matrix3Xd X0 = circle(24, 4e-3);
  const double kb = 11.0;
  ib::BeamForces beams;
  beams.append(chain_beams(X0, kb, true, true));
  EXPECT_LT(ib::total_force(beams, X0, 0.0).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::Matrix3d Rot = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1.0, 0.4).normalized()).toRotationMatrix();
  const Eigen::Matrix3Xd X = (Rot * X0).colwise() + Eigen::Vector3d(1e-2, -3e-3, 2e-3);
  const double moved = ib::total_force(beams, X, 0.0).cwiseAbs().maxCoeff();
  const double curvature = (X0.col(0) - 2 * X0.col(1) + X0.col(2)).norm();
  std::printf("rotated by 1.1 rad: max force %.2e N (k_b |C| = %.2e N)\n", moved, kb * curvature);
  EXPECT_LT(moved, 1e-12 * kb * curvature);
  EXPECT_LT(beams.energy(X, 0.0), 1e-24);
}

TEST(BeamForces, FramePointOnTheLineFallsBackToStraight) {
  Eigen::Matrix3Xd X(3, 4);
  X << 0, 1, 2, 3, 0, 0.1, 0, 0, 0, 0, 0, 0;
  ib::BeamForces beams;
  beams.append(std::vector<fg::Beam>{{0, 1, 2, 3, 2.0, Eigen::Vector3d(0.0, 0.1, 0.0)}});
  X.col(3) = X.col(1) + 2.0 * (X.col(2) - X.col(0)).normalized();  // on the line through X_k along t
  const Eigen::Matrix3Xd F = ib::total_force(beams, X, 0.0);
  EXPECT_TRUE(F.allFinite());
  EXPECT_NEAR(F(1, 1), -2.0 * 2.0 * 0.2, 1e-12);  // the straight beam: F_k = 2 k_b B, B = (0, -0.2, 0)
}

TEST(BeamForces, CantileverTipDeflectionConvergesToBeamTheory) {
  // A fibre of length L along x, clamped by tethering its first two points (at x = -ds and
  // 0), stiff segments, beams of k_b = EI / ds^3, a tip load P along y, solved in linear
  // theory (K u = P with the tangent at the straight fibre). Euler-Bernoulli: the tip
  // deflection is P L^3 / (3 EI). The two tethered points fix the slope between them, so the
  // discrete clamp sits at x = -ds/2: the error is first order, 1.5 ds / L, and against a
  // clamp at -ds/2 it is second order.
  const double L = 1e-2, EI = 1e-8, P = 1e-6;
  const double exact = P * L * L * L / (3 * EI);
  double previous = 0.0;
  for (int n : {8, 16, 32, 64, 128}) {
    const double ds = L / n;
    fg::Network net;
    net.points.resize(3, n + 2);
    for (int k = 0; k < n + 2; ++k) net.points.col(k) << (k - 1) * ds, 0.0, 0.0;
    const double kb = EI / (ds * ds * ds);
    for (int k = 0; k + 1 < n + 2; ++k) net.segments.push_back({k, k + 1, 1e3 * kb, ds});
    net.tethers.push_back({0, net.points.col(0), 1e6 * kb});
    net.tethers.push_back({1, net.points.col(1), 1e6 * kb});
    for (int k = 1; k + 1 < n + 2; ++k) net.beams.push_back({k - 1, k, k + 1, k + 1, kb, Eigen::Vector3d::Zero()});
    ib::ForceSum forces;
    forces.add(ib::make_springs(net));
    forces.add(ib::make_tethers(net));
    forces.add(ib::make_beams(net));
    Eigen::SparseMatrix<double> K;
    ASSERT_TRUE(ib::tangent_matrix(forces, net.points, 0.0, K));
    // The straight fibre has no transverse stiffness from its unstretched segments, and
    // none along z from anything but the beams: all of it comes from the beams.
    Eigen::VectorXd f = Eigen::VectorXd::Zero(K.rows());
    f(3 * (n + 1) + 1) = P;
    const Eigen::VectorXd u = Eigen::MatrixXd(K).ldlt().solve(f);
    const double tip = u(3 * (n + 1) + 1);
    const double err = std::abs(tip - exact) / exact;
    const double clamp_err = std::abs(tip / (P * std::pow(L + ds / 2, 3) / (3 * EI)) - 1);
    const double order = previous > 0 ? std::log2(previous / err) : 0.0;
    std::printf("cantilever n = %3d: tip deflection %.6e m (beam theory %.6e), relative error %.2e, order %.2f;"
                " against the clamp at -ds/2: %.1e\n",
                n, tip, exact, err, order, clamp_err);
    if (previous > 0) {
      EXPECT_GT(order, 0.95);
    }
    EXPECT_LT(clamp_err, 0.5 / (n * n));
    previous = err;
  }
  EXPECT_LT(previous, 0.015);
}

}  // namespace
