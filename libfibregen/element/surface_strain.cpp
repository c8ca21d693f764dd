#include "element/surface_strain.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace fg {

Eigen::Matrix<double, 3, 2> convected_base_vectors(const ElementPoints& p) {
  Eigen::Matrix<double, 3, 2> B;
  B.col(0) = (p.a3 - p.a1) / 2;
  B.col(1) = (p.b3 - p.b1) / 2;
  return B;
}

SurfaceStrain surface_strain(const ElementPoints& reference, const ElementPoints& current) {
  const Eigen::Matrix<double, 3, 2> g = convected_base_vectors(reference);
  const Eigen::Matrix<double, 3, 2> G = convected_base_vectors(current);
  const Eigen::Matrix2d g_cov = g.transpose() * g;              // g_ab
  const Eigen::Matrix2d E_cov = (G.transpose() * G - g_cov) / 2;  // E~_ab (Appendix A)
  const Eigen::Matrix2d g_con = g_cov.inverse();                 // g^ab

  SurfaceStrain s;
  // Cartesian components eps = E~_mn g^m (x) g^n with the contravariant vectors g^m = g^mk g_k.
  const Eigen::Matrix<double, 3, 2> g_up = g * g_con;
  s.green = g_up * E_cov * g_up.transpose();

  // Principal values: the eigenvalues of the strain in an orthonormal basis (t1, t2) of the
  // undeformed tangent plane, S = T^T eps T (symmetric 2 x 2). Closed form with hypot, which
  // stays accurate at equal eigenvalues (tr/2 +- sqrt(tr^2/4 - det) loses half the digits).
  Eigen::Matrix<double, 3, 2> T;
  T.col(0) = g.col(0).normalized();
  T.col(1) = (g.col(1) - g.col(1).dot(T.col(0)) * T.col(0)).normalized();
  const Eigen::Matrix2d S = T.transpose() * s.green * T;
  const double mean = (S(0, 0) + S(1, 1)) / 2;
  const double radius = std::hypot((S(0, 0) - S(1, 1)) / 2, S(0, 1));
  s.principal_green = mean + radius;
  s.principal_green_2 = mean - radius;

  // Direction of E1: angle theta = atan2(2 S01, S00 - S11) / 2 in (t1, t2) (t1 when the strain
  // is isotropic), carried to the deformed surface by the map g_a -> G_a.
  const double theta = std::atan2(2 * S(0, 1), S(0, 0) - S(1, 1)) / 2;
  const Eigen::Vector3d V = std::cos(theta) * T.col(0) + std::sin(theta) * T.col(1);
  const Eigen::Vector2d v = g_con * (g.transpose() * V);  // convected components of V
  const Eigen::Vector3d d = G * v;
  const double n = d.norm();
  s.principal_direction = n > 0 ? Eigen::Vector3d(d / n) : V;
  return s;
}

double stretch_from_green(double E) { return std::sqrt(std::max(0.0, 1 + 2 * E)); }

}  // namespace fg
