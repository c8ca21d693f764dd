#pragma once
// The linear spring law shared by springs, tethers and contact (Section 2.1 of the paper):
// for a spring from point i to point j with d = X_j - X_i, stiffness s and rest length L,
//   F_i = s (|d| - L) d / |d|,   F_j = -F_i,   energy 1/2 s (|d| - L)^2.
// Its stiffness block k = dF_i/dX_j = s [ (1 - L/|d|) I + (L/|d|) d d^T / |d|^2 ]: the
// material term along d plus the geometric term (1 - L/|d|) across it, which is negative
// for a compressed spring. The full tangent K = -dF/dX of the pair is [[k, -k], [-k, k]].

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstdint>
#include <vector>

namespace ib {

// Force on end i (see above); zero for coincident ends, where the direction is undefined.
inline Eigen::Vector3d spring_force(const Eigen::Vector3d& d, double s, double L) {
  const double len = d.norm();
  if (len == 0.0) return Eigen::Vector3d::Zero();
  return (s * (1.0 - L / len)) * d;
}

inline double spring_energy(const Eigen::Vector3d& d, double s, double L) {
  const double e = d.norm() - L;
  return 0.5 * s * e * e;
}

// k = dF_i/dX_j (symmetric); zero for coincident ends.
inline Eigen::Matrix3d spring_stiffness(const Eigen::Vector3d& d, double s, double L) {
  const double len = d.norm();
  if (len == 0.0) return Eigen::Matrix3d::Zero();
  const double r = L / len;
  return s * ((1.0 - r) * Eigen::Matrix3d::Identity() + (r / (len * len)) * (d * d.transpose()));
}

// Adds the 3x3 block B at block position (i, j) of a 3N x 3N matrix.
inline void add_block(std::int64_t i, std::int64_t j, const Eigen::Matrix3d& B,
                      std::vector<Eigen::Triplet<double>>& K) {
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a)
      K.emplace_back(static_cast<int>(3 * i + a), static_cast<int>(3 * j + b), B(a, b));
}

// Adds the tangent [[k, -k], [-k, k]] of the pair (i, j).
inline void add_pair_tangent(std::int64_t i, std::int64_t j, const Eigen::Matrix3d& k,
                             std::vector<Eigen::Triplet<double>>& K) {
  add_block(i, i, k, K);
  add_block(j, j, k, K);
  add_block(i, j, -k, K);
  add_block(j, i, -k, K);
}

}  // namespace ib
