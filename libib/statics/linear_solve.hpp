#pragma once
// The sparse linear solve of a Newton step, K dx = r, with K the tangent -dF/dX. The
// follower-pressure tangent makes K non-symmetric: SparseLU solves the exact system;
// LDLT solves with the symmetric part (K + K^T)/2 (cheaper; a quasi-Newton step).
// The symbolic analysis is reused while the sparsity pattern stays the same.

#include <Eigen/SparseCholesky>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include <vector>

namespace ib {

enum class LinearSolver { sparse_lu, ldlt_symmetric_part };

class LinearSolve {
 public:
  explicit LinearSolve(LinearSolver kind) : kind_(kind) {}

  // Factorises K; returns false if the factorisation failed (singular or not finite).
  bool factorize(const Eigen::SparseMatrix<double>& K);
  // Solves with the last factorisation; returns false if the solution is not finite.
  bool solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx);

 private:
  bool same_pattern(const Eigen::SparseMatrix<double>& A) const;

  LinearSolver kind_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::AMDOrdering<int>> lu_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  bool analysed_ = false;
  std::vector<int> outer_, inner_;  // pattern of the last analysed matrix
};

}  // namespace ib
