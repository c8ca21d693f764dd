#include "statics/linear_solve.hpp"

#include <algorithm>

namespace ib {

bool LinearSolve::same_pattern(const Eigen::SparseMatrix<double>& A) const {
  if (!analysed_ || static_cast<Eigen::Index>(outer_.size()) != A.outerSize() + 1 ||
      static_cast<Eigen::Index>(inner_.size()) != A.nonZeros())
    return false;
  return std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
         std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
}

bool LinearSolve::factorize(const Eigen::SparseMatrix<double>& K) {
  Eigen::SparseMatrix<double> A;
  if (kind_ == LinearSolver::ldlt_symmetric_part) {
    A = Eigen::SparseMatrix<double>(K.transpose());
    A = 0.5 * (A + K);
  } else {
    A = K;
  }
  A.makeCompressed();
  if (!same_pattern(A)) {
    if (kind_ == LinearSolver::sparse_lu) lu_.analyzePattern(A);
    else ldlt_.analyzePattern(A);
    outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
    inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    analysed_ = true;
  }
  if (kind_ == LinearSolver::sparse_lu) {
    lu_.factorize(A);
    return lu_.info() == Eigen::Success;
  }
  ldlt_.factorize(A);
  return ldlt_.info() == Eigen::Success;
}

bool LinearSolve::solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx) {
  dx = kind_ == LinearSolver::sparse_lu ? Eigen::VectorXd(lu_.solve(r)) : Eigen::VectorXd(ldlt_.solve(r));
  return dx.allFinite();
}

}  // namespace ib
