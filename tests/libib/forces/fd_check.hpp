#pragma once
// Test helper: finite-difference checks of a ForceModel (force = -dE/dX, tangent = -dF/dX)
// by central differences, returning the maximum error relative to the largest entry.

#include "forces/force_model.hpp"
#include "forces/force_sum.hpp"

#include <Eigen/Dense>

#include <algorithm>

namespace ib::test {

// Dense -dF/dX by central differences with step h [m].
inline Eigen::MatrixXd fd_tangent(const ForceModel& m, const Eigen::Matrix3Xd& X, double t, double h) {
  const Eigen::Index n = X.size();
  Eigen::MatrixXd K(n, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    Eigen::Matrix3Xd Xp = X, Xm = X;
    Xp.data()[c] += h;
    Xm.data()[c] -= h;
    const Eigen::Matrix3Xd dF = total_force(m, Xp, t) - total_force(m, Xm, t);
    K.col(c) = -Eigen::Map<const Eigen::VectorXd>(dF.data(), n) / (2 * h);
  }
  return K;
}

inline Eigen::MatrixXd analytic_tangent(const ForceModel& m, const Eigen::Matrix3Xd& X, double t) {
  Eigen::SparseMatrix<double> K;
  tangent_matrix(m, X, t, K);
  return Eigen::MatrixXd(K);
}

// max |K_analytic - K_fd| / max |K_fd|
inline double tangent_error(const ForceModel& m, const Eigen::Matrix3Xd& X, double t, double h) {
  const Eigen::MatrixXd Kf = fd_tangent(m, X, t, h);
  return (analytic_tangent(m, X, t) - Kf).cwiseAbs().maxCoeff() / Kf.cwiseAbs().maxCoeff();
}

// max |F + dE/dX| / max |F|
inline double force_energy_error(const ForceModel& m, const Eigen::Matrix3Xd& X, double t, double h) {
  const Eigen::Matrix3Xd F = total_force(m, X, t);
  double err = 0.0;
  for (Eigen::Index c = 0; c < X.size(); ++c) {
    Eigen::Matrix3Xd Xp = X, Xm = X;
    Xp.data()[c] += h;
    Xm.data()[c] -= h;
    const double dE = (m.energy(Xp, t) - m.energy(Xm, t)) / (2 * h);
    err = std::max(err, std::abs(F.data()[c] + dE));
  }
  return err / F.cwiseAbs().maxCoeff();
}

}  // namespace ib::test
