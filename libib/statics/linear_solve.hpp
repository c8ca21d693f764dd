#pragma once
// The sparse linear solve of a Newton step, K dx = r, with K the tangent -dF/dX. The
// follower-pressure tangent makes K non-symmetric, by a little (p l against s per entry):
//  - sparse_lu: UMFPACK's LU (SuiteSparse) of K itself;
//  - bicgstab_ldlt: BiCGSTAB on K preconditioned by the LDLT factorisation (Eigen's
//    SimplicialLDLT, AMD ordering) of its symmetric part (K + K^T)/2: a Cholesky-type
//    factorisation plus a few iterations, to the caller's tolerance (exact Newton steps by
//    default, inexact pseudo-transient steps: static_solver.cpp). It falls back to the LU
//    where the LDLT fails or BiCGSTAB does not converge, and, once BiCGSTAB has failed with
//    an indefinite LDLT, goes to the LU directly for every matrix whose LDLT is indefinite
//    (the mitral valve's last pseudo-time steps, where the symmetric part has ~170 negative
//    pivots and BiCGSTAB diverges).
// bench/bench_forces.cpp compares them; docs/benchmarks.md ("Static solver") has the
// measurements behind these choices (CHOLMOD's supernodal Cholesky was no faster than
// SimplicialLDLT on these matrices, with Debian's reference BLAS). The symbolic analyses are
// reused while the sparsity pattern stays the same.

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <memory>
#include <vector>

namespace ib {

enum class LinearSolver { sparse_lu, bicgstab_ldlt };

class LinearSolve {
 public:
  explicit LinearSolve(LinearSolver kind);
  ~LinearSolve();

  // Factorises K (or its preconditioner); returns false on failure.
  bool factorize(const Eigen::SparseMatrix<double>& K);
  bool factorize(Eigen::SparseMatrix<double>&& K);  // the same, without a copy of K
  // Solves with the last factorisation; returns false if no finite solution was found. The
  // iterative solve stops at ||K dx - r|| <= tolerance ||r|| (an inexact step where the
  // caller allows one); the LU solves are exact whatever the tolerance.
  bool solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx, double tolerance = 1e-12);

  int krylov_iterations() const { return krylov_iterations_; }  // total, for benchmarks
  bool solved_by_lu() const { return lu_ready_; }  // the last factorisation was the LU's

 private:
  bool factorize_lu(const Eigen::SparseMatrix<double>& K);
  bool factorize_ldlt();  // of K_'s symmetric part
  bool krylov_solve(const Eigen::VectorXd& r, Eigen::VectorXd& dx, double tolerance);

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
  struct Lu;  // UMFPACK's LU (linear_solve.cpp: SuiteSparse stays inside that one file)
  std::unique_ptr<Lu> lu_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::SparseMatrix<double> K_;  // the matrix of the iterative solve
  bool lu_analysed_ = false, ldlt_analysed_ = false, lu_ready_ = false;
  bool ldlt_valid_ = false;
  int negative_pivots_ = 0;         // of the last LDLT factorisation
  bool indefinite_fails_ = false;   // BiCGSTAB failed once with an indefinite LDLT (above)
  std::vector<int> lu_pattern_, ldlt_pattern_;  // outer + inner indices last analysed
  int krylov_iterations_ = 0;
};

}  // namespace ib
