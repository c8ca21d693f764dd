#pragma once
// Semi-implicit stiff springs (issue 8; docs/stability.md, "Stiff springs: the semi-implicit option").
//
// The explicit IB step evaluates every spring at the predicted X^{n+1/2}, so the stiffest
// spring s limits dt to ~ sqrt(rho h^3 / s): the chords (3e5 N/m) and tethers of a valve set
// a step many times smaller than its leaflets would. For the springs listed here the step
// evaluates the force instead at the position the points will actually reach,
//     F_s = F_s(X^{n+1/2}) - theta dt K (U - U_pred),
// with K the springs' tangent (its positive part: the material term and the geometric term
// of a stretched spring) and U - U_pred the change of the points' midpoint velocity that
// this step's forces cause. That change is taken from a local model of the fluid: a force G
// on the stiff points moves them by B G with
//     B = dt / (2 rho) J S          (their kernel overlap, (J S)_qp = sum_x phi_q phi_p / (hx hy hz)),
// the fluid's one-step response without the projection and the viscous smoothing. Solving
// G = F_e - theta dt K B G for the total force G on the stiff points (F_e: the sum of all
// force models there, stiff springs included, explicit) gives
//     (I + theta dt K B) G = F_e,
// and G replaces F_e at those points before spreading; the real fluid then responds to G.
//
// Why this model and not the true one: the true response J P (I - aL)^{-1} S is smaller
// (P <= I and (I - aL)^{-1} <= I commute; update_overlap in ib_integrator.cpp), so B
// over-estimates the mobility in every mode, the force comes out no larger than the
// implicit one, and on the model oscillator that is stable for every dt (theta = 1; theta
// = 1/2 needs an exact B). StiffModel::row_sum (the default) goes one step further and
// lumps B into its row sums, R = diag(B 1): the entries of B are >= 0, so R >= B
// (diagonally dominant difference) and it over-estimates too; then the system is
// R^{1/2}-similar to I + theta dt R^{1/2} K R^{1/2}, symmetric positive definite with the
// springs' own sparsity (a chain for a chord, the diagonal for tethers), factorised by a
// sparse LDL^T, and R costs one spread and one
// interpolation of the stiff points: O(#points) where the full overlap is O(#points^2)
// (thousands of tethered housing points). Solving with the true response would need a fluid solve (6
// FFTs) per iteration, and the explicit-force-plus-correction form needs the response to
// within 1/(omega dt)^2 (docs/stability.md has both measured on the oscillator). At rest
// U - U_pred = 0, so equilibria where the stiff points' total force vanishes (chords,
// tethers of points that carry no pressure) are unchanged; where it does not vanish at
// equilibrium (a stiff surface holding a pressure jump, balanced by the fluid's pressure),
// B G is not the true (zero) response and the spring comes out softer.

#include "coupling/delta_weights.hpp"
#include "grid/grid.hpp"
#include "grid/thread_pool.hpp"
#include "kernels/kernel_type.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace ib {

// The local model of the fluid's response (above).
enum class StiffModel { row_sum, overlap };

// Which springs a step treats semi-implicitly (IbParams::stiff_springs); point indices are
// global. Tethers need no anchor: a zero-rest-length spring's tangent is s I.
struct StiffSprings {
  std::vector<Index> segment_i, segment_j;
  std::vector<double> segment_stiffness, segment_rest;  // [N/m], [m]
  std::vector<Index> tether_point;
  std::vector<double> tether_stiffness;  // [N/m]
  // 1: backward-Euler weight on the velocity change (damps the unresolved stiff modes, keeps
  // second order: U - U_pred = O(dt)); 1/2: the implicit midpoint rule (undamped).
  double theta = 1.0;
  StiffModel model = StiffModel::row_sum;
  bool empty() const { return segment_i.empty() && tether_point.empty(); }
};

// The kernel overlap J S of the points with weights w (n x n, symmetric) [1/m^3]: entry
// (p, q) = sum_x phi_p(x) phi_q(x) / (hx hy hz), the velocity a unit force at q gives at p
// per unit dt/rho before the projection (periodic images included). Pairs are found by
// trying all of them, each rejected after the first axis along which the kernel supports
// share no node (S^2 compares): O(n^2), cheap for the few hundred points of a valve's chords.
Eigen::SparseMatrix<double> kernel_overlap_matrix(const Grid& grid, const DeltaWeights& w);

// Applies the semi-implicit stiff springs to a step's forces (see the top of the file).
class StiffSpringStep {
 public:
  // springs: as above; fixed[p] != 0 for points that never move (held): they are left out.
  StiffSpringStep(const StiffSprings& springs, const std::vector<char>& fixed);
  ~StiffSpringStep();
  StiffSpringStep(const StiffSpringStep&) = delete;
  StiffSpringStep& operator=(const StiffSpringStep&) = delete;

  // F (3 x #points, the step's total force at X) at the stiff springs' points <- G, the
  // solution of (I + theta dt K B) G = F there.
  void apply(const Grid& grid, KernelType kernel, ThreadPool& pool, const Eigen::Matrix3Xd& X, double dt,
             double density, Eigen::Matrix3Xd& F);

  // The points it acts on (global indices, increasing).
  const std::vector<Index>& points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ib
