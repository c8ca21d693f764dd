// Eqs. 6-8: a quad rebuilt from its fibre points and stored (alpha, beta, gamma) is the
// original quad, for planar and warped quads and after rigid motions.
#include "element/quad_reconstruction.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace fg {
namespace {

QuadNodes jittered_quad() {
  return {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.2, 0.1, 0.0),
          Eigen::Vector3d(1.0, 0.9, 0.0), Eigen::Vector3d(-0.1, 1.1, 0.0)};
}

QuadNodes warped_quad() {
  auto N = jittered_quad();
  N[1].z() = 0.15;
  N[3].z() = 0.15;
  return N;
}

double max_node_error(const QuadNodes& a, const QuadNodes& b) {
  double e = 0;
  for (int k = 0; k < 4; ++k) e = std::max(e, (a[k] - b[k]).norm());
  return e;
}

TEST(QuadReconstruction, RebuildsInitialQuadExactly) {
  for (const auto& N : {jittered_quad(), warped_quad()}) {
    const Eigen::Vector3d recon = reconstruction_coefficients(N);
    const QuadNodes rebuilt = reconstruct_quad(fibre_points_of_quad(N), recon);
    const double err = max_node_error(rebuilt, N);
    std::printf("rebuild error %.3e\n", err);
    EXPECT_LT(err, 1e-14);
  }
}

TEST(QuadReconstruction, FollowsRigidMotion) {
  const QuadNodes N = warped_quad();
  const Eigen::Vector3d recon = reconstruction_coefficients(N);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -2.0, 5.0);
  QuadNodes moved;
  for (int k = 0; k < 4; ++k) moved[k] = R * N[k] + t;
  const QuadNodes rebuilt = reconstruct_quad(fibre_points_of_quad(moved), recon);
  EXPECT_LT(max_node_error(rebuilt, moved), 1e-13);
}

TEST(QuadReconstruction, FollowsInPlaneAffineStretch) {
  // An affine map keeps midpoints midpoints, and Eq. 7's in-plane terms are affine, so a
  // planar quad stretched in its plane is rebuilt exactly.
  const QuadNodes N = jittered_quad();
  const Eigen::Vector3d recon = reconstruction_coefficients(N);
  EXPECT_NEAR(recon[2], 0.0, 1e-15);  // planar: no out-of-plane component
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  A(0, 0) = 1.3;
  A(0, 1) = 0.2;
  QuadNodes moved;
  for (int k = 0; k < 4; ++k) moved[k] = A * N[k];
  EXPECT_LT(max_node_error(reconstruct_quad(fibre_points_of_quad(moved), recon), moved), 1e-14);
}

TEST(QuadReconstruction, VectorAreaOfUnitSquare) {
  const QuadNodes N = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
                       Eigen::Vector3d(0, 1, 0)};
  const Eigen::Vector3d a = quad_vector_area(N);
  EXPECT_DOUBLE_EQ(a.norm(), 1.0);
  EXPECT_DOUBLE_EQ(a.z(), 1.0);  // counter-clockwise nodes: normal +z
}

}  // namespace
}  // namespace fg
