#include "forces/tether_forces.hpp"


namespace ib {

void TetherForces::append(std::span<const fg::Tether> tethers, fg::Index point_offset,
                          const Eigen::Vector3d& translate) {
  const Eigen::Index n0 = anchor_.cols();
  anchor_.conservativeResize(3, n0 + static_cast<Eigen::Index>(tethers.size()));
  for (std::size_t k = 0; k < tethers.size(); ++k) {
    point_.push_back(tethers[k].point + point_offset);
    anchor_.col(n0 + static_cast<Eigen::Index>(k)) = tethers[k].anchor + translate;
    k_.push_back(tethers[k].stiffness);
  }
}

void TetherForces::add_forces(const Eigen::Matrix3Xd& X, double /*t*/, Eigen::Matrix3Xd& F) const {
  for (std::size_t k = 0; k < k_.size(); ++k) {
    const fg::Index p = point_[k];
    F.col(p) -= k_[k] * (X.col(p) - anchor_.col(static_cast<Eigen::Index>(k)));
  }
}

double TetherForces::energy(const Eigen::Matrix3Xd& X, double /*t*/) const {
  double e = 0.0;
  for (std::size_t k = 0; k < k_.size(); ++k)
    e += 0.5 * k_[k] * (X.col(point_[k]) - anchor_.col(static_cast<Eigen::Index>(k))).squaredNorm();
  return e;
}

bool TetherForces::add_tangent(const Eigen::Matrix3Xd& /*X*/, double /*t*/,
                               std::vector<Eigen::Triplet<double>>& K) const {
  for (std::size_t k = 0; k < k_.size(); ++k)
    for (int a = 0; a < 3; ++a)
      K.emplace_back(static_cast<int>(3 * point_[k] + a), static_cast<int>(3 * point_[k] + a), k_[k]);
  return true;
}

}  // namespace ib
