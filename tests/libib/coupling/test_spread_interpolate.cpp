// Spreading S and interpolation J: adjointness <S F, u>_h = <F, J u>, conservation of the
// total force, exactness on constants and linear fields, periodic wrapping, and agreement of
// the threaded strategies with the serial loop. Each test prints its measured deviations.

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
#include "grid/field.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ib {
namespace {

const Grid grid({0.8, 0.6, 0.5}, {16, 12, 10});  // non-cubic, unequal spacings
const KernelType all_kernels[] = {KernelType::ib3, KernelType::ib4, KernelType::ib6, KernelType::bspline4};

Eigen::Matrix3Xd random_points(int n, unsigned seed, double lo = 0.0, double hi = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::Matrix3Xd X(3, n);
  for (int p = 0; p < n; ++p)
    for (int d = 0; d < 3; ++d) X(d, p) = u(rng) * grid.L[std::size_t(d)];
  return X;
}

VectorField random_field(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorField f(grid);
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) f[d][c] = u(rng);
  return f;
}

double inner_h(const VectorField& a, const VectorField& b) {
  double s = 0.0;
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) s += a[d][c] * b[d][c];
  return s * grid.cell_volume();
}

TEST(SpreadInterpolate, SpreadingIsTheAdjointOfInterpolation) {
  ThreadPool pool(1);
  for (KernelType k : all_kernels) {
    const Eigen::Matrix3Xd X = random_points(500, 1);
    const Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Random(3, 500);
    const VectorField u = random_field(2);
    DeltaWeights w;
    compute_weights(grid, k, X, pool, w);
    VectorField f(grid);
    std::vector<VectorField> scratch;
    spread(w, F, grid, pool, f, scratch);
    Eigen::Matrix3Xd U;
    interpolate(w, u, pool, U);
    const double lhs = inner_h(f, u), rhs = (F.array() * U.array()).sum();
    const double rel = std::abs(lhs - rhs) / std::abs(rhs);
    fmt::print("{:>8}: <S F, u>_h = {:+.15e}, <F, J u> = {:+.15e}, relative difference {:.1e}\n",
               to_string(k), lhs, rhs, rel);
    EXPECT_LT(rel, 1e-13);
  }
}

TEST(SpreadInterpolate, SpreadForceSumsToTheLagrangianForce) {
  ThreadPool pool(1);
  for (KernelType k : all_kernels) {
    const Eigen::Matrix3Xd X = random_points(50, 3);
    const Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Random(3, 50);
    DeltaWeights w;
    compute_weights(grid, k, X, pool, w);
    VectorField f(grid);
    std::vector<VectorField> scratch;
    spread(w, F, grid, pool, f, scratch);
    double worst = 0.0;
    for (int d = 0; d < 3; ++d) {
      double total = 0.0;
      for (Index c = 0; c < grid.size(); ++c) total += f[d][c];
      worst = std::max(worst, std::abs(total * grid.cell_volume() - F.row(d).sum()));
    }
    fmt::print("{:>8}: max |sum_x f h^3 - sum_k F_k| = {:.1e} (|F| ~ 1)\n", to_string(k), worst);
    EXPECT_LT(worst, 1e-13);
  }
}

TEST(SpreadInterpolate, ScaleArgumentSpreadsTheScaledForce) {
  ThreadPool pool(1);
  const Eigen::Matrix3Xd X = random_points(200, 5);
  const Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Random(3, 200);
  DeltaWeights w;
  compute_weights(grid, KernelType::ib4, X, pool, w);
  const double scale = 3.7e-4;  // e.g. dt / rho
  VectorField scaled(grid), reference(grid);
  std::vector<VectorField> scratch;
  spread(w, F, grid, pool, scaled, scratch, scale);
  const Eigen::Matrix3Xd F_scaled = scale * F;
  spread(w, F_scaled, grid, pool, reference, scratch);
  double worst = 0.0, largest = 0.0;
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) {
      worst = std::max(worst, std::abs(scaled[d][c] - reference[d][c]));
      largest = std::max(largest, std::abs(reference[d][c]));
    }
  fmt::print("spread(F, scale) against spread(scale F): max difference {:.1e} of max {:.3e}\n", worst, largest);
  EXPECT_GT(largest, 0.0);
  EXPECT_LE(worst, 1e-14 * largest);
}

TEST(SpreadInterpolate, InterpolationIsExactForConstantAndLinearFields) {
  ThreadPool pool(1);
  for (KernelType k : all_kernels) {
    // Linear in x away from the periodic seam (points in the middle of the box).
    VectorField u(grid);
    for (int kk = 0; kk < grid.n[2]; ++kk)
      for (int j = 0; j < grid.n[1]; ++j)
        for (int i = 0; i < grid.n[0]; ++i) {
          const Eigen::Vector3d x = grid.node(i, j, kk);
          u[0](i, j, kk) = 2.5;
          u[1](i, j, kk) = 3.0 * x[0] - 1.0 * x[1] + 0.5 * x[2];
        }
    const Eigen::Matrix3Xd X = random_points(200, 4, 0.35, 0.65);
    DeltaWeights w;
    compute_weights(grid, k, X, pool, w);
    Eigen::Matrix3Xd U;
    interpolate(w, u, pool, U);
    double e_const = 0.0, e_lin = 0.0;
    for (Index p = 0; p < X.cols(); ++p) {
      e_const = std::max(e_const, std::abs(U(0, p) - 2.5));
      e_lin = std::max(e_lin, std::abs(U(1, p) - (3.0 * X(0, p) - X(1, p) + 0.5 * X(2, p))));
      EXPECT_EQ(U(2, p), 0.0);
    }
    fmt::print("{:>8}: max error on a constant {:.1e}, on a linear field {:.1e}\n", to_string(k), e_const, e_lin);
    EXPECT_LT(e_const, 1e-14);
    EXPECT_LT(e_lin, 1e-14);
  }
}

// interpolate_mean(a, b) is J (a + b) / 2 (the IB step's midpoint velocity) to round-off.
TEST(SpreadInterpolate, InterpolateMeanIsTheInterpolatedMean) {
  ThreadPool pool(2);
  const VectorField a = random_field(11), b = random_field(12);
  VectorField mean(grid);
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) mean[d][c] = 0.5 * (a[d][c] + b[d][c]);
  for (KernelType k : all_kernels) {
    const Eigen::Matrix3Xd X = random_points(500, 13);
    DeltaWeights w;
    compute_weights(grid, k, X, pool, w);
    Eigen::Matrix3Xd U_ref, U, Jb_ref, Jb;
    interpolate(w, mean, pool, U_ref);
    interpolate(w, b, pool, Jb_ref);
    interpolate_mean(w, a, b, pool, U, &Jb);
    const double err = (U - U_ref).cwiseAbs().maxCoeff();
    fmt::print("{:>8}: max |J (a+b)/2 - interpolate_mean(a, b)| = {:.1e}\n", to_string(k), err);
    EXPECT_LT(err, 1e-14);
    EXPECT_TRUE(Jb == Jb_ref);  // the same sums in the same order
  }
}

// interpolate_at (weights made on the fly) gives what compute_weights + interpolate give, bit
// for bit, and refuses a non-finite position and a grid too small for the kernel.
TEST(SpreadInterpolate, InterpolateAtMatchesStoredWeights) {
  const VectorField u = random_field(21);
  const ScalarField q = random_field(22)[1];
  for (int threads : {1, 2})
    for (KernelType k : all_kernels) {
      ThreadPool pool(threads);
      const Eigen::Matrix3Xd X = random_points(777, 23);  // not a multiple of the block size
      DeltaWeights w;
      compute_weights(grid, k, X, pool, w);
      Eigen::Matrix3Xd U_ref, U;
      Eigen::VectorXd s_ref, s;
      interpolate(w, u, pool, U_ref);
      interpolate(w, q, pool, s_ref);
      interpolate_at(grid, k, X, u, pool, U);
      interpolate_at(grid, k, X, q, pool, s);
      EXPECT_TRUE(U == U_ref) << to_string(k) << ", " << threads << " threads";
      EXPECT_TRUE(s == s_ref) << to_string(k) << ", " << threads << " threads";
      Eigen::Matrix3Xd bad = X;
      bad(1, 400) = std::nan("");
      EXPECT_THROW(interpolate_at(grid, k, bad, u, pool, U), std::runtime_error);
    }
  ThreadPool pool(1);
  const Grid tiny({1.0, 1.0, 1.0}, {8, 8, 3});
  Eigen::Matrix3Xd U;
  EXPECT_THROW(interpolate_at(tiny, KernelType::ib4, Eigen::Matrix3Xd::Zero(3, 1), VectorField(tiny), pool, U),
               std::invalid_argument);
}

TEST(SpreadInterpolate, PositionsWrapPeriodically) {
  ThreadPool pool(1);
  const VectorField u = random_field(5);
  const Eigen::Matrix3Xd X = random_points(100, 6);
  Eigen::Matrix3Xd shifted = X;
  shifted.row(0).array() -= grid.L[0];
  shifted.row(1).array() += 2.0 * grid.L[1];
  shifted.row(2).array() -= 3.0 * grid.L[2];
  for (KernelType k : all_kernels) {
    DeltaWeights w, ws;
    compute_weights(grid, k, X, pool, w);
    compute_weights(grid, k, shifted, pool, ws);
    Eigen::Matrix3Xd U, Us;
    interpolate(w, u, pool, U);
    interpolate(ws, u, pool, Us);
    const double diff = (U - Us).cwiseAbs().maxCoeff();
    EXPECT_LT(diff, 1e-12) << to_string(k);
    EXPECT_EQ(w.idx, ws.idx) << to_string(k);
  }
}

TEST(SpreadInterpolate, ThreadedStrategiesAgreeWithTheSerialLoop) {
  ThreadPool serial(1), two(2), three(3);
  const Eigen::Matrix3Xd X = random_points(3000, 7);
  const Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Random(3, 3000);
  const VectorField u = random_field(8);
  for (KernelType k : all_kernels) {
    DeltaWeights w1;
    compute_weights(grid, k, X, serial, w1);
    VectorField f1(grid);
    std::vector<VectorField> scratch;
    spread(w1, F, grid, serial, f1, scratch);
    Eigen::Matrix3Xd U1;
    interpolate(w1, u, serial, U1);
    for (ThreadPool* pool : {&two, &three})
      for (SpreadStrategy strategy : {SpreadStrategy::colouring, SpreadStrategy::buffers}) {
        DeltaWeights w;
        compute_weights(grid, k, X, *pool, w, strategy);
        EXPECT_EQ(w.w, w1.w);
        EXPECT_EQ(w.idx, w1.idx);
        VectorField f(grid);
        spread(w, F, grid, *pool, f, scratch);
        double diff = 0.0, norm = 0.0;
        for (int d = 0; d < 3; ++d)
          for (Index c = 0; c < grid.size(); ++c) {
            diff = std::max(diff, std::abs(f[d][c] - f1[d][c]));
            norm = std::max(norm, std::abs(f1[d][c]));
          }
        Eigen::Matrix3Xd U;
        interpolate(w, u, *pool, U);
        EXPECT_EQ(U, U1);  // each point's sum is computed in the same order
        EXPECT_LT(diff, 1e-13 * norm) << to_string(k) << " threads " << pool->size();
        if (k == KernelType::ib4)
          fmt::print("ib4, {} threads, {}: max |f - f_serial| / max |f| = {:.1e}\n", pool->size(),
                     strategy == SpreadStrategy::colouring ? "colouring" : "buffers", diff / norm);
      }
  }
}

TEST(SpreadInterpolate, ColouringSlabsNeverShareANode) {
  ThreadPool two(2);
  for (KernelType k : all_kernels) {
    const Eigen::Matrix3Xd X = random_points(2000, 9);
    DeltaWeights w;
    compute_weights(grid, k, X, two, w);
    const int slabs = int(w.slab_begin.size()) - 1;
    ASSERT_GE(slabs, 2) << to_string(k);
    ASSERT_EQ(slabs % 2, 0);
    // z nodes touched by each slab; slabs of one colour must be disjoint.
    const Index stride_z = Index(grid.n[0]) * grid.n[1];
    std::vector<std::vector<int>> touched(std::size_t(slabs), std::vector<int>(std::size_t(grid.n[2]), 0));
    for (int s = 0; s < slabs; ++s)
      for (Index q = w.slab_begin[std::size_t(s)]; q < w.slab_begin[std::size_t(s) + 1]; ++q)
        for (int c = 0; c < w.support; ++c)
          touched[std::size_t(s)][std::size_t(w.idx[std::size_t(3 * w.support * w.order[std::size_t(q)] + 2 * w.support + c)] / stride_z)] = 1;
    for (int colour = 0; colour < 2; ++colour)
      for (int kz = 0; kz < grid.n[2]; ++kz) {
        int users = 0;
        for (int s = colour; s < slabs; s += 2) users += touched[std::size_t(s)][std::size_t(kz)];
        EXPECT_LE(users, 1) << to_string(k) << " colour " << colour << " node " << kz;
      }
  }
}

TEST(SpreadInterpolate, RejectsNonFinitePositionsAndTooSmallGrids) {
  ThreadPool pool(1);
  Eigen::Matrix3Xd X = random_points(10, 10);
  X(1, 4) = std::numeric_limits<double>::quiet_NaN();
  DeltaWeights w;
  EXPECT_THROW(compute_weights(grid, KernelType::ib4, X, pool, w), std::runtime_error);
  const Grid tiny({1.0, 1.0, 1.0}, {8, 8, 5});
  EXPECT_THROW(compute_weights(tiny, KernelType::ib6, random_points(3, 11), pool, w), std::invalid_argument);
}

}  // namespace
}  // namespace ib
