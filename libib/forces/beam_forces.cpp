#include "forces/beam_forces.hpp"

#include "forces/beam_kernel.hpp"
#include "forces/spring_kernel.hpp"

#include <algorithm>
#include <cmath>

namespace ib {

void BeamForces::append(std::span<const fg::Beam> beams, fg::Index point_offset) {
  for (const fg::Beam& b : beams) {
    points_.push_back({b.i + point_offset, b.k + point_offset, b.j + point_offset, b.frame + point_offset});
    kb_.push_back(b.stiffness);
    rest_.push_back(b.rest_curvature);
  }
}

namespace {

BeamState state_of(const Eigen::Matrix3Xd& X, const std::array<fg::Index, 4>& p, double kb,
                   const Eigen::Vector3d& c) {
  return beam_state(X.col(p[0]), X.col(p[1]), X.col(p[2]), X.col(p[3]), kb, c);
}

}  // namespace

void BeamForces::add_forces(const Eigen::Matrix3Xd& X, double /*t*/, Eigen::Matrix3Xd& F) const {
  for (std::size_t b = 0; b < kb_.size(); ++b) {
    const BeamState s = state_of(X, points_[b], kb_[b], rest_[b]);
    for (int m = 0; m < 4; ++m) F.col(points_[b][static_cast<std::size_t>(m)]) -= s.grad[static_cast<std::size_t>(m)];
  }
}

double BeamForces::energy(const Eigen::Matrix3Xd& X, double /*t*/) const {
  double e = 0.0;
  for (std::size_t b = 0; b < kb_.size(); ++b) e += state_of(X, points_[b], kb_[b], rest_[b]).energy;
  return e;
}

bool BeamForces::add_tangent(const Eigen::Matrix3Xd& X, double /*t*/,
                             std::vector<Eigen::Triplet<double>>& K) const {
  constexpr std::array<double, 3> s = {1.0, -2.0, 1.0};
  for (std::size_t b = 0; b < kb_.size(); ++b) {
    const auto& p = points_[b];
    if (rest_[b].isZero(0.0)) {
      for (std::size_t m = 0; m < 3; ++m)
        for (std::size_t l = 0; l < 3; ++l)
          add_block(p[m], p[l], (kb_[b] * s[m] * s[l]) * Eigen::Matrix3d::Identity(), K);
      continue;
    }
    // Central differences of the gradient over the beam's 12 coordinates, with a step of
    // ~1e-6 of the beam's size (balances truncation h^2 and round-off eps/h), symmetrised
    // (the exact Hessian is symmetric; the static solver's factorisations expect that).
    std::array<Eigen::Vector3d, 4> x = {X.col(p[0]), X.col(p[1]), X.col(p[2]), X.col(p[3])};
    const double size = std::max((x[2] - x[0]).norm(), (x[3] - x[1]).norm());
    const double h = 1e-6 * size;
    Eigen::Matrix<double, 12, 12> H;
    for (std::size_t l = 0; l < 4; ++l)
      for (int a = 0; a < 3; ++a) {
        const double x0 = x[l][a];
        x[l][a] = x0 + h;
        const BeamState plus = beam_state(x[0], x[1], x[2], x[3], kb_[b], rest_[b]);
        x[l][a] = x0 - h;
        const BeamState minus = beam_state(x[0], x[1], x[2], x[3], kb_[b], rest_[b]);
        x[l][a] = x0;
        for (std::size_t m = 0; m < 4; ++m)
          H.block<3, 1>(static_cast<Eigen::Index>(3 * m), static_cast<Eigen::Index>(3 * l) + a) =
              (plus.grad[m] - minus.grad[m]) / (2.0 * h);
      }
    const Eigen::Matrix<double, 12, 12> Hs = 0.5 * (H + H.transpose());
    for (std::size_t m = 0; m < 4; ++m)
      for (std::size_t l = 0; l < 4; ++l)
        add_block(p[m], p[l], Hs.block<3, 3>(static_cast<Eigen::Index>(3 * m), static_cast<Eigen::Index>(3 * l)), K);
  }
  return true;
}

}  // namespace ib
