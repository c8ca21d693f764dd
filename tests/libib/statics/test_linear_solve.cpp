// The sparse solves of the static solver's Newton steps (libib/statics/linear_solve.hpp):
// UMFPACK's LU, BiCGSTAB preconditioned by the LDLT of the symmetric part, its inexact
// (tolerance) mode, the fall-back to the LU where the symmetric part is indefinite, and the
// reuse of the symbolic analysis when only the values change.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "statics/linear_solve.hpp"

namespace {

using Sparse = Eigen::SparseMatrix<double>;

// A 1-D chain of n dof with a tangent-like pattern: diagonal `diag`, off-diagonals -1, and a
// small skew part (as the follower pressure adds), so K is non-symmetric.
Sparse chain(int n, double diag, double skew) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, diag);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0 + skew);
      t.emplace_back(i + 1, i, -1.0 - skew);
    }
  }
  Sparse K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

Eigen::VectorXd random_vector(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) r[i] = u(rng);
  return r;
}

double relative_residual(const Sparse& K, const Eigen::VectorXd& dx, const Eigen::VectorXd& r) {
  return (K * dx - r).norm() / r.norm();
}

TEST(LinearSolve, SparseLuSolvesANonSymmetricSystemExactly) {
  const Sparse K = chain(500, 2.5, 0.1);
  const Eigen::VectorXd r = random_vector(500);
  ib::LinearSolve solver(ib::LinearSolver::sparse_lu);
  ASSERT_TRUE(solver.factorize(K));
  Eigen::VectorXd dx;
  ASSERT_TRUE(solver.solve(r, dx));
  const double res = relative_residual(K, dx, r);
  std::printf("UMFPACK LU: relative residual %.2e\n", res);
  EXPECT_LT(res, 1e-13);
}

TEST(LinearSolve, PreconditionedKrylovMeetsTheRequestedTolerance) {
  const Sparse K = chain(500, 2.5, 0.1);
  const Eigen::VectorXd r = random_vector(500);
  for (double tolerance : {1e-12, 1e-6, 1e-1}) {
    ib::LinearSolve solver(ib::LinearSolver::bicgstab_ldlt);
    ASSERT_TRUE(solver.factorize(K));
    Eigen::VectorXd dx;
    ASSERT_TRUE(solver.solve(r, dx, tolerance));
    const double res = relative_residual(K, dx, r);
    std::printf("BiCGSTAB + LDLT, tolerance %.0e: relative residual %.2e after %d iterations\n",
                tolerance, res, solver.krylov_iterations());
    EXPECT_LE(res, tolerance * 1.0001);
  }
}

// Diagonal +2, -2, +2, ... and a skew coupling +-c between neighbours: the symmetric part is
// the indefinite diagonal, K itself is well conditioned (each 2 x 2 block has det -4 - c^2).
Sparse indefinite(int n, double c) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, i % 2 == 0 ? 2.0 : -2.0);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, c);
      t.emplace_back(i + 1, i, -c);
    }
  }
  Sparse K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

TEST(LinearSolve, AnIndefiniteSymmetricPartStillGivesTheExactSolution) {
  const Sparse K = indefinite(400, 1.5);
  const Eigen::VectorXd r = random_vector(400);
  ib::LinearSolve solver(ib::LinearSolver::bicgstab_ldlt);
  int iterations_after_first = -1;
  for (int round = 0; round < 3; ++round) {  // after the first failure the LU is taken at once
    ASSERT_TRUE(solver.factorize(K));
    Eigen::VectorXd dx;
    ASSERT_TRUE(solver.solve(r, dx));
    const double res = relative_residual(K, dx, r);
    std::printf("indefinite symmetric part, solve %d: relative residual %.2e (%d Krylov iterations so far)\n",
                round + 1, res, solver.krylov_iterations());
    EXPECT_LT(res, 1e-10);
    if (round == 0) iterations_after_first = solver.krylov_iterations();
  }
  EXPECT_EQ(solver.krylov_iterations(), iterations_after_first)
      << "after one failed BiCGSTAB on an indefinite LDLT, later such matrices go to the LU directly";
}

TEST(LinearSolve, NewValuesOnTheSamePatternAreFactorisedAnew) {
  const Eigen::VectorXd r = random_vector(300);
  for (auto kind : {ib::LinearSolver::sparse_lu, ib::LinearSolver::bicgstab_ldlt}) {
    ib::LinearSolve solver(kind);
    for (double diag : {3.0, 2.2, 5.0}) {
      const Sparse K = chain(300, diag, 0.05);
      ASSERT_TRUE(solver.factorize(K));
      Eigen::VectorXd dx;
      ASSERT_TRUE(solver.solve(r, dx));
      EXPECT_LT(relative_residual(K, dx, r), 1e-10) << "diag " << diag;
    }
  }
}

}  // namespace
