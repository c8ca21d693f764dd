#pragma once
// Interpolation J and spreading S = J^* between grid fields and Lagrangian points
// (Eqs. 3 and 5 of the paper, discretised with the delta kernel delta_h):
//
//   (J u)(X_k) = sum_x u(x) delta_h(x - X_k) hx hy hz        interpolation  [units of u]
//   (S F)(x)   = sum_k F_k delta_h(x - X_k)                  spreading      [F / m^3]
//
// so that <S F, u>_h = sum_x (S F)(x).u(x) hx hy hz = sum_k F_k.(J u)(X_k) = <F, J u>
// exactly (the same weights both ways): spreading conserves momentum and power.
// F is a nodal force [N] per point; the spread field is a force density [N/m^3].

#include "coupling/delta_weights.hpp"
#include "grid/field.hpp"

#include <vector>

namespace ib {

// U (3 x #points) = J u at the points of `weights` (resized).
void interpolate(const DeltaWeights& weights, const VectorField& u, ThreadPool& pool,
                 Eigen::Matrix3Xd& U);
// U = J (a + b) / 2 without forming a + b on the grid (one pass over the points instead of
// one over the grid: the midpoint velocity of the IB step), and J b into Ub when given
// (free: both fields are interpolated anyway).
void interpolate_mean(const DeltaWeights& weights, const VectorField& a, const VectorField& b,
                      ThreadPool& pool, Eigen::Matrix3Xd& U, Eigen::Matrix3Xd* Ub = nullptr);
// s (#points) = J q.
void interpolate(const DeltaWeights& weights, const ScalarField& q, ThreadPool& pool,
                 Eigen::VectorXd& s);

// The same interpolations at the points X (3 x #points [m]) without a DeltaWeights: each
// point's weights are made and used at once (the integrator's J(X^n) u^n, probes). Cheaper
// than compute_weights + interpolate when the weights are used once (docs/benchmarks.md);
// the result is bit-identical to theirs. Throws on non-finite positions.
void interpolate_at(const Grid& grid, KernelType kernel, const Eigen::Matrix3Xd& X, const VectorField& u,
                    ThreadPool& pool, Eigen::Matrix3Xd& U);
void interpolate_at(const Grid& grid, KernelType kernel, const Eigen::Matrix3Xd& X, const ScalarField& q,
                    ThreadPool& pool, Eigen::VectorXd& s);

// f += scale S F for the forces F (3 x #points) [N] at the points of `weights`. scale
// folds a factor such as dt / rho into the spread itself (no scaled copy of F).
// scratch: per-thread grids for SpreadStrategy::buffers (resized as needed; unused
// otherwise).
void spread(const DeltaWeights& weights, const Eigen::Matrix3Xd& F, const Grid& grid,
            ThreadPool& pool, VectorField& f, std::vector<VectorField>& scratch, double scale = 1.0);

}  // namespace ib
