#include "element/quad_reconstruction.hpp"

#include <Eigen/Dense>

namespace fg {

ElementPoints fibre_points_of_quad(const QuadNodes& N) {
  return {(N[0] + N[1]) / 2, (N[2] + N[3]) / 2, (N[0] + N[3]) / 2, (N[1] + N[2]) / 2,
          (N[0] + N[1] + N[2] + N[3]) / 4};
}

Eigen::Vector3d reconstruction_coefficients(const QuadNodes& N) {
  const ElementPoints p = fibre_points_of_quad(N);
  const Eigen::Vector3d e1 = p.a1 - p.c, e2 = p.b1 - p.c;
  Eigen::Matrix3d basis;
  basis << e1, e2, e1.cross(e2);
  return basis.partialPivLu().solve(N[0] - p.c);
}

QuadNodes reconstruct_quad(const ElementPoints& p, const Eigen::Vector3d& recon) {
  const Eigen::Vector3d e1 = p.a1 - p.c, e2 = p.b1 - p.c;
  QuadNodes N;
  N[0] = p.c + recon[0] * e1 + recon[1] * e2 + recon[2] * e1.cross(e2);  // Eq. 7
  N[1] = 2 * p.a1 - N[0];                                                 // Eq. 8
  N[3] = 2 * p.b1 - N[0];
  N[2] = 2 * p.a3 - N[3];
  return N;
}

Eigen::Vector3d quad_vector_area(const QuadNodes& N) {
  return (N[2] - N[0]).cross(N[3] - N[1]) / 2;
}

}  // namespace fg
