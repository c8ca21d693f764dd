// Appendix A with convected base vectors: exact Green-Lagrange strains for rigid motions,
// in-plane stretches and simple shear, and the fibre measures of Section 2.3.1.
#include "element/fibre_measures.hpp"
#include "element/surface_strain.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fg {
namespace {

QuadNodes jittered_quad() {
  return {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.2, 0.1, 0.0),
          Eigen::Vector3d(1.0, 0.9, 0.0), Eigen::Vector3d(-0.1, 1.1, 0.0)};
}

QuadNodes warped_quad() {  // non-planar
  auto N = jittered_quad();
  N[1].z() = 0.15;
  N[3].z() = 0.25;
  return N;
}

QuadNodes map(const QuadNodes& N, const Eigen::Matrix3d& A, const Eigen::Vector3d& t) {
  QuadNodes M;
  for (int k = 0; k < 4; ++k) M[k] = A * N[k] + t;
  return M;
}

// Green-Lagrange strain of x -> A x restricted to the plane z = 0 (A maps the plane to itself).
Eigen::Matrix3d green_of(const Eigen::Matrix3d& A) {
  Eigen::Matrix3d E = (A.transpose() * A - Eigen::Matrix3d::Identity()) / 2;
  E.row(2).setZero();
  E.col(2).setZero();
  return E;
}

const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();

TEST(SurfaceStrain, RigidMotionGivesZeroStrain) {
  for (const QuadNodes& N : {jittered_quad(), warped_quad()}) {
    const auto moved = map(N, rotation, Eigen::Vector3d(0.3, -2, 5));
    const SurfaceStrain s = surface_strain(fibre_points_of_quad(N), fibre_points_of_quad(moved));
    const double err = s.green.cwiseAbs().maxCoeff();
    std::printf("rigid motion: max |E_ij| = %.3e, E1 = %.3e, E2 = %.3e\n", err, s.principal_green,
                s.principal_green_2);
    EXPECT_LT(err, 1e-14);
    EXPECT_LT(std::abs(s.principal_green), 1e-14);
    EXPECT_LT(std::abs(s.principal_green_2), 1e-14);
  }
}

TEST(SurfaceStrain, UniaxialStretchGivesHalfLambdaSquaredMinusOne) {
  // Along x, and along an in-plane direction oblique to both fibres of a jittered quad.
  for (double lambda : {0.8, 1.1, 1.5, 2.0})
    for (double angle : {0.0, 0.6}) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
      A(0, 0) = lambda;
      A = R * A * R.transpose();  // stretch lambda along R e_x
      const QuadNodes N = jittered_quad();
      const SurfaceStrain s =
          surface_strain(fibre_points_of_quad(N), fibre_points_of_quad(map(N, A, Eigen::Vector3d::Zero())));
      const double exact = (lambda * lambda - 1) / 2;
      const double e1 = std::max(exact, 0.0), e2 = std::min(exact, 0.0);
      std::printf("lambda %.2f angle %.1f: E1 = %.15f (exact %.15f), E2 = %.2e, tensor err %.2e\n",
                  lambda, angle, s.principal_green, e1, s.principal_green_2,
                  (s.green - green_of(A)).cwiseAbs().maxCoeff());
      EXPECT_NEAR(s.principal_green, e1, 1e-14);
      EXPECT_NEAR(s.principal_green_2, e2, 1e-14);
      EXPECT_LT((s.green - green_of(A)).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_NEAR(stretch_from_green(s.principal_green), std::max(lambda, 1.0), 1e-14);
      if (lambda > 1) {  // the principal direction is the stretch direction (up to sign)
        EXPECT_NEAR(std::abs(s.principal_direction.dot(R.col(0))), 1.0, 1e-12);
      }
    }
}

TEST(SurfaceStrain, SimpleShearGivesKnownPrincipalValues) {
  // x -> x + k y: E = [[0, k/2], [k/2, k^2/2]], principal values k^2/4 +- (k/2) sqrt(1 + k^2/4).
  for (double k : {0.1, 0.5, 1.0}) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    A(0, 1) = k;
    const QuadNodes N = jittered_quad();
    const SurfaceStrain s =
        surface_strain(fibre_points_of_quad(N), fibre_points_of_quad(map(N, A, Eigen::Vector3d::Zero())));
    const double e1 = k * k / 4 + k / 2 * std::sqrt(1 + k * k / 4);
    const double e2 = k * k / 4 - k / 2 * std::sqrt(1 + k * k / 4);
    std::printf("shear %.1f: E1 = %.15f (exact %.15f), E2 = %.15f (exact %.15f)\n", k,
                s.principal_green, e1, s.principal_green_2, e2);
    EXPECT_NEAR(s.principal_green, e1, 1e-14);
    EXPECT_NEAR(s.principal_green_2, e2, 1e-14);
    EXPECT_LT((s.green - green_of(A)).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(SurfaceStrain, StretchOfAWarpedQuadFollowedByRigidMotion) {
  // A general affine map of a warped quad followed by a rotation: the Green strain is that of
  // the map restricted to the tangent plane of the convected base vectors, g_a . (C - 1) g_b / 2.
  const QuadNodes N = warped_quad();
  Eigen::Matrix3d A;
  A << 1.3, 0.2, 0.1, -0.1, 0.9, 0.05, 0.0, 0.3, 1.1;
  const SurfaceStrain s = surface_strain(fibre_points_of_quad(N),
                                         fibre_points_of_quad(map(N, rotation * A, Eigen::Vector3d(1, 2, 3))));
  const Eigen::Matrix<double, 3, 2> g = convected_base_vectors(fibre_points_of_quad(N));
  const Eigen::Matrix2d expected = g.transpose() * ((A.transpose() * A - Eigen::Matrix3d::Identity()) / 2) * g;
  const Eigen::Matrix2d got = g.transpose() * s.green * g;
  std::printf("warped affine: covariant strain error %.3e\n", (got - expected).cwiseAbs().maxCoeff());
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(SurfaceStrain, NormalisedBaseVectorsWouldLoseTheStretch) {
  // Why we do not normalise as Eqs. 9-10 print: for an equibiaxial stretch the fibre angle is
  // unchanged, so unit base vectors give E~ = 0, while the strain is (lambda^2 - 1)/2.
  const double lambda = 1.3;
  const QuadNodes N = jittered_quad();
  const auto moved = map(N, lambda * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const auto g = convected_base_vectors(fibre_points_of_quad(N));
  const auto G = convected_base_vectors(fibre_points_of_quad(moved));
  const Eigen::Matrix2d printed = (G.colwise().normalized().transpose() * G.colwise().normalized() -
                                   g.colwise().normalized().transpose() * g.colwise().normalized()) / 2;
  EXPECT_LT(printed.cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(surface_strain(fibre_points_of_quad(N), fibre_points_of_quad(moved)).principal_green,
              (lambda * lambda - 1) / 2, 1e-14);
}

TEST(FibreMeasures, UniformStretchGivesPiolaEOfLambdaMinusOne) {
  const double E = 5.4e6, h = 1e-4, A = 2.0e-6, l = 1.5e-3;
  const double s = 2 * E * h * A / (l * l);
  for (double lambda : {0.9, 1.0, 1.2, 1.7}) {
    const SpringState spring{lambda * l / 2, l / 2, s};
    const FibreMeasures m = fibre_measures(spring, spring, h, A);
    std::printf("lambda %.2f: P = %.6e Pa, E (lambda - 1) = %.6e Pa\n", lambda, m.piola, E * (lambda - 1));
    EXPECT_NEAR(m.stretch, lambda, 1e-15);
    EXPECT_NEAR(m.strain, lambda - 1, 1e-15);
    EXPECT_NEAR(m.piola, E * std::abs(lambda - 1), 1e-9 * E);
    EXPECT_NEAR(m.segment_stretch[0], lambda, 1e-15);
  }
}

TEST(FibreMeasures, WholeFibreAveragesUnequalSegments) {
  // Alternating half-segment strains (tapered elements): the whole fibre sees the mean.
  const SpringState a{1.2, 1.0, 10.0}, b{0.9, 1.0, 10.0};
  const FibreMeasures m = fibre_measures(a, b, 1e-4, 1e-6);
  EXPECT_NEAR(m.stretch, 1.05, 1e-15);
  EXPECT_NEAR(m.segment_stretch[0], 1.2, 1e-15);
  EXPECT_NEAR(m.segment_stretch[1], 0.9, 1e-15);
  EXPECT_NEAR(m.force, 0.5, 1e-14);  // (2 - 1)/2 N
}

}  // namespace
}  // namespace fg
