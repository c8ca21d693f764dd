#include "forces/spring_forces.hpp"

#include "forces/spring_kernel.hpp"



namespace ib {

void SpringForces::append(std::span<const fg::Segment> segments, fg::Index point_offset) {
  const std::size_t n = s_.size() + segments.size();
  i_.reserve(n);
  j_.reserve(n);
  s_.reserve(n);
  rest_.reserve(n);
  for (const fg::Segment& seg : segments) {
    i_.push_back(seg.i + point_offset);
    j_.push_back(seg.j + point_offset);
    s_.push_back(seg.stiffness);
    rest_.push_back(seg.rest_length);
  }
}

void SpringForces::add_forces(const Eigen::Matrix3Xd& X, double /*t*/, Eigen::Matrix3Xd& F) const {
  const std::size_t n = s_.size();
  if (tension_only_) {  // a separate loop: the dynamics' hot loop stays branch-free
    for (std::size_t k = 0; k < n; ++k) {
      const fg::Index i = i_[k], j = j_[k];
      const Eigen::Vector3d d = X.col(j) - X.col(i);
      if (d.squaredNorm() <= rest_[k] * rest_[k]) continue;
      const Eigen::Vector3d f = spring_force(d, s_[k], rest_[k]);
      F.col(i) += f;
      F.col(j) -= f;
    }
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const fg::Index i = i_[k], j = j_[k];
    const Eigen::Vector3d f = spring_force(X.col(j) - X.col(i), s_[k], rest_[k]);
    F.col(i) += f;
    F.col(j) -= f;
  }
}

double SpringForces::energy(const Eigen::Matrix3Xd& X, double /*t*/) const {
  double e = 0.0;
  for (std::size_t k = 0; k < s_.size(); ++k) {
    const Eigen::Vector3d d = X.col(j_[k]) - X.col(i_[k]);
    if (tension_only_ && d.squaredNorm() <= rest_[k] * rest_[k]) continue;
    e += spring_energy(d, s_[k], rest_[k]);
  }
  return e;
}

bool SpringForces::add_tangent(const Eigen::Matrix3Xd& X, double /*t*/,
                               std::vector<Eigen::Triplet<double>>& K) const {
  K.reserve(K.size() + 36 * s_.size());
  for (std::size_t k = 0; k < s_.size(); ++k) {
    const fg::Index i = i_[k], j = j_[k];
    const Eigen::Vector3d d = X.col(j) - X.col(i);
    if (tension_only_ && d.squaredNorm() <= rest_[k] * rest_[k]) continue;
    add_pair_tangent(i, j, spring_stiffness(d, s_[k], rest_[k]), K);
  }
  return true;
}

}  // namespace ib
