#include "statics/linear_solve.hpp"

#include <Eigen/UmfPackSupport>

#include <algorithm>
#include <utility>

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

// UMFPACK (SuiteSparse) rather than Eigen's SparseLU because it is faster: on the mitral
// valve's tangents (35 148 dof, ~4e5 non-zeros) a refactorisation took 0.065 s against
// SparseLU's 0.148 s (CPU time, best of 3), a first factorisation after a pattern change
// 0.1-0.2 s against 0.36-0.44 s (docs/benchmarks.md, "Static solver"). Without iterative
// refinement (UMFPACK_IRSTEP 0): the relative residual is ~1e-14 without it, and its
// default two steps made a solve 3-4 times slower.
struct LinearSolve::Lu {
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  Lu() { lu.umfpackControl()(UMFPACK_IRSTEP) = 0; }
};

LinearSolve::LinearSolve(LinearSolver kind) : kind_(kind), lu_(std::make_unique<Lu>()) {}
LinearSolve::~LinearSolve() = default;

bool LinearSolve::factorize_lu(const Eigen::SparseMatrix<double>& K) {
  if (!same_pattern(K, lu_pattern_) || !lu_analysed_) {
    lu_->lu.analyzePattern(K);
    lu_analysed_ = true;
  }
  lu_->lu.factorize(K);
  lu_ready_ = lu_->lu.info() == Eigen::Success;
  return lu_ready_;
}

bool LinearSolve::factorize(const Eigen::SparseMatrix<double>& K) { return factorize(Eigen::SparseMatrix<double>(K)); }

bool LinearSolve::factorize(Eigen::SparseMatrix<double>&& K) {
  K_ = std::move(K);
  K_.makeCompressed();
  lu_ready_ = false;
  if (kind_ == LinearSolver::sparse_lu) return factorize_lu(K_);
  return factorize_ldlt();
}

bool LinearSolve::factorize_ldlt() {
  Eigen::SparseMatrix<double> A(K_.transpose());
  A = 0.5 * (A + K_);
  A.makeCompressed();
  if (!same_pattern(A, ldlt_pattern_) || !ldlt_analysed_) {
    ldlt_.analyzePattern(A);
    ldlt_analysed_ = true;
  }
  ldlt_.factorize(A);
  ldlt_valid_ = ldlt_.info() == Eigen::Success;
  if (!ldlt_valid_) return factorize_lu(K_);
  // An indefinite symmetric part (a near-equilibrium valve under follower pressure: its
  // near-singular modes are where the skew part matters) can make the preconditioned
  // BiCGSTAB diverge; once that has happened, such matrices go to the LU at once instead of
  // spending 50 iterations first (the mitral valve's last ~25 pseudo-time steps).
  negative_pivots_ = static_cast<int>((ldlt_.vectorD().array() < 0.0).count());
  if (negative_pivots_ > 0 && indefinite_fails_) return factorize_lu(K_);
  return true;
}

bool LinearSolve::krylov_solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx, double tolerance) {
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, LdltPreconditioner> krylov;
  krylov.preconditioner().ldlt = &ldlt_;
  krylov.setTolerance(tolerance);
  krylov.setMaxIterations(50);
  krylov.compute(K_);
  dx = krylov.solve(r);
  krylov_iterations_ += static_cast<int>(krylov.iterations());
  return krylov.info() == Eigen::Success && dx.allFinite();
}

bool LinearSolve::solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx, double tolerance) {
  if (kind_ == LinearSolver::bicgstab_ldlt && !lu_ready_ && ldlt_valid_) {
    if (krylov_solve(r, dx, tolerance)) return true;
    if (negative_pivots_ > 0) indefinite_fails_ = true;
    if (!factorize_lu(K_)) return false;  // BiCGSTAB failed: solve exactly
  }
  if (!lu_ready_) return false;
  dx = lu_->lu.solve(r);
  return dx.allFinite();
}

}  // namespace ib
