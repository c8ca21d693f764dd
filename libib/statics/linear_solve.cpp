#include "statics/linear_solve.hpp"

#include <algorithm>

namespace ib {

namespace {

// Whether A has the pattern stored in `pattern` (outer then inner indices); stores it if not.
bool same_pattern(const Eigen::SparseMatrix<double>& A, std::vector<int>& pattern) {
  const auto n_outer = static_cast<std::size_t>(A.outerSize() + 1);
  const auto n_inner = static_cast<std::size_t>(A.nonZeros());
  const bool same = pattern.size() == n_outer + n_inner &&
                    std::equal(A.outerIndexPtr(), A.outerIndexPtr() + n_outer, pattern.begin()) &&
                    std::equal(A.innerIndexPtr(), A.innerIndexPtr() + n_inner, pattern.begin() + static_cast<std::ptrdiff_t>(n_outer));
  if (!same) {
    pattern.assign(A.outerIndexPtr(), A.outerIndexPtr() + n_outer);
    pattern.insert(pattern.end(), A.innerIndexPtr(), A.innerIndexPtr() + n_inner);
  }
  return same;
}

}  // namespace

bool LinearSolve::factorize_lu(const Eigen::SparseMatrix<double>& K) {
  if (!same_pattern(K, lu_pattern_) || !lu_analysed_) {
    lu_.analyzePattern(K);
    lu_analysed_ = true;
  }
  lu_.factorize(K);
  lu_ready_ = lu_.info() == Eigen::Success;
  return lu_ready_;
}

bool LinearSolve::factorize(const Eigen::SparseMatrix<double>& K) {
  K_ = K;
  K_.makeCompressed();
  lu_ready_ = false;
  if (kind_ == LinearSolver::sparse_lu) return factorize_lu(K_);
  Eigen::SparseMatrix<double> A(K_.transpose());
  A = 0.5 * (A + K_);
  A.makeCompressed();
  if (!same_pattern(A, ldlt_pattern_) || !ldlt_analysed_) {
    ldlt_.analyzePattern(A);
    ldlt_analysed_ = true;
  }
  ldlt_.factorize(A);
  return ldlt_.info() == Eigen::Success || factorize_lu(K_);
}

bool LinearSolve::solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx) {
  if (kind_ == LinearSolver::bicgstab_ldlt && !lu_ready_ && ldlt_.info() == Eigen::Success) {
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, LdltPreconditioner> krylov;
    krylov.preconditioner().ldlt = &ldlt_;
    krylov.setTolerance(1e-12);
    krylov.setMaxIterations(50);
    krylov.compute(K_);
    dx = krylov.solve(r);
    krylov_iterations_ += static_cast<int>(krylov.iterations());
    if (krylov.info() == Eigen::Success && dx.allFinite()) return true;
    if (!factorize_lu(K_)) return false;  // BiCGSTAB failed: solve exactly
  }
  if (!lu_ready_) return false;
  dx = lu_.solve(r);
  return dx.allFinite();
}

}  // namespace ib
