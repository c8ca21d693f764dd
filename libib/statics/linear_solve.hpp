#pragma once
// The sparse linear solve of a Newton step, K dx = r, with K the tangent -dF/dX. The
// follower-pressure tangent makes K non-symmetric, by a little (p l against s per entry):
//  - sparse_lu: Eigen's supernodal SparseLU (COLAMD ordering) of K itself;
//  - bicgstab_ldlt: BiCGSTAB on K preconditioned by the LDLT factorisation of its symmetric
//    part (K + K^T)/2, an exact Newton step at the cost of a Cholesky-type factorisation
//    plus a few iterations; it falls back to SparseLU where BiCGSTAB does not converge.
// bench/bench_forces.cpp compares them. The symbolic analysis is reused while the sparsity
// pattern stays the same.

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <vector>

namespace ib {

enum class LinearSolver { sparse_lu, bicgstab_ldlt };

class LinearSolve {
 public:
  explicit LinearSolve(LinearSolver kind) : kind_(kind) {}

  // Factorises K (or its preconditioner); returns false on failure.
  bool factorize(const Eigen::SparseMatrix<double>& K);
  // Solves with the last factorisation; returns false if no finite solution was found.
  bool solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx);

  int krylov_iterations() const { return krylov_iterations_; }  // total, for benchmarks

 private:
  bool factorize_lu(const Eigen::SparseMatrix<double>& K);

  // A preconditioner for Eigen's BiCGSTAB that solves with a given SimplicialLDLT.
  struct LdltPreconditioner {
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>* ldlt = nullptr;
    template <class M> LdltPreconditioner& analyzePattern(const M&) { return *this; }
    template <class M> LdltPreconditioner& factorize(const M&) { return *this; }
    template <class M> LdltPreconditioner& compute(const M&) { return *this; }
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return ldlt->solve(b); }
    Eigen::ComputationInfo info() const { return Eigen::Success; }
  };

  LinearSolver kind_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::SparseMatrix<double> K_;  // the matrix of the iterative solve
  bool lu_analysed_ = false, ldlt_analysed_ = false, lu_ready_ = false;
  std::vector<int> lu_pattern_, ldlt_pattern_;  // outer + inner indices last analysed
  int krylov_iterations_ = 0;
};

}  // namespace ib
