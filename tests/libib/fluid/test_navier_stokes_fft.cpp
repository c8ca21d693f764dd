// The FFT fluid solver on its own: FFT round trip, projection (checked with an independent
// finite-difference divergence), energy neutrality of the skew-symmetric convection.

#include "fluid/navier_stokes_fft.hpp"
#include "fluid/taylor_green.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ib {
namespace {

const Grid grid({1.0, 0.8, 0.6}, {24, 20, 16});

VectorField random_field(const Grid& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorField f(g);
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < g.size(); ++c) f[d][c] = u(rng);
  return f;
}

// Central-difference divergence written out node by node (independent of the solver).
ScalarField fd_divergence(const Grid& g, const VectorField& u) {
  ScalarField div(g);
  const auto [nx, ny, nz] = g.n;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        div(i, j, k) = (u[0]((i + 1) % nx, j, k) - u[0]((i + nx - 1) % nx, j, k)) / (2 * g.h(0)) +
                       (u[1](i, (j + 1) % ny, k) - u[1](i, (j + ny - 1) % ny, k)) / (2 * g.h(1)) +
                       (u[2](i, j, (k + 1) % nz) - u[2](i, j, (k + nz - 1) % nz)) / (2 * g.h(2));
  return div;
}

double max_abs(const ScalarField& f) {
  double m = 0.0;
  for (Index c = 0; c < f.size(); ++c) m = std::max(m, std::abs(f[c]));
  return m;
}

double max_diff(const VectorField& a, const VectorField& b) {
  double m = 0.0;
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < a.size(); ++c) m = std::max(m, std::abs(a[d][c] - b[d][c]));
  return m;
}

TEST(PeriodicFft, RoundTripIsTheIdentity) {
  ThreadPool pool(2);
  PeriodicFft fft(grid, pool, FftPlanning::estimate);
  const VectorField u = random_field(grid, 1);
  std::array<ComplexField, 3> spec{fft.make_spectral(), fft.make_spectral(), fft.make_spectral()};
  VectorField back(grid);
  fft.forward(u, spec);
  fft.inverse(spec, back);
  const double err = max_diff(u, back);
  fmt::print("FFT round trip on 24x20x16: max error {:.1e}\n", err);
  EXPECT_LT(err, 1e-14);
  EXPECT_GT(fft.seconds(), 0.0);
}

TEST(NavierStokesFft, ProjectionIsDivergenceFreeIdempotentAndRemovesGradients) {
  ThreadPool pool(1);
  NavierStokesFft ns(grid, {}, pool, FftPlanning::estimate);
  VectorField u = random_field(grid, 2);
  const double div_before = max_abs(fd_divergence(grid, u));
  ns.project(u);
  const double div_after = max_abs(fd_divergence(grid, u));
  VectorField again = u;
  ns.project(again);
  const double idem = max_diff(u, again);
  // A discrete gradient G phi (central differences) is removed entirely.
  ScalarField phi(grid);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  for (Index c = 0; c < grid.size(); ++c) phi[c] = r(rng);
  VectorField grad(grid);
  const auto [nx, ny, nz] = grid.n;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        grad[0](i, j, k) = (phi((i + 1) % nx, j, k) - phi((i + nx - 1) % nx, j, k)) / (2 * grid.h(0));
        grad[1](i, j, k) = (phi(i, (j + 1) % ny, k) - phi(i, (j + ny - 1) % ny, k)) / (2 * grid.h(1));
        grad[2](i, j, k) = (phi(i, j, (k + 1) % nz) - phi(i, j, (k + nz - 1) % nz)) / (2 * grid.h(2));
      }
  VectorField shifted = u;
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) shifted[d][c] += grad[d][c];
  ns.project(shifted);
  const double grad_left = max_diff(shifted, u);
  fmt::print("projection: max |D u| before {:.2e}, after {:.2e}; |P P u - P u| {:.1e}; |P (u + G phi) - P u| {:.1e}\n",
             div_before, div_after, idem, grad_left);
  EXPECT_LT(div_after, 1e-12 * div_before);
  EXPECT_LT(idem, 1e-14);
  EXPECT_LT(grad_left, 1e-12);
}

TEST(NavierStokesFft, AdvanceKeepsTheMeanFlowAndIsDivergenceFree) {
  ThreadPool pool(1);
  NavierStokesFft ns(grid, {1000.0, 1e-3, true}, pool, FftPlanning::estimate);
  VectorField u = random_field(grid, 4), g = random_field(grid, 5), next;
  ns.project(u);
  double mean_u[3] = {0, 0, 0}, mean_g[3] = {0, 0, 0}, mean_next[3] = {0, 0, 0};
  const double dt = 1e-3;
  ns.advance(u, g, dt, next);
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) {
      mean_u[d] += u[d][c] / grid.size();
      mean_g[d] += g[d][c] / grid.size();
      mean_next[d] += next[d][c] / grid.size();
    }
  double err = 0.0;
  for (int d = 0; d < 3; ++d) err = std::max(err, std::abs(mean_next[d] - mean_u[d] - dt * mean_g[d]));
  const double div = max_abs(fd_divergence(grid, next));
  fmt::print("advance: mean-flow error {:.1e}, max |D u^(n+1)| {:.1e}\n", err, div);
  EXPECT_LT(err, 1e-15);
  EXPECT_LT(div, 1e-11);
}

TEST(NavierStokesFft, SkewSymmetricConvectionIsEnergyNeutral) {
  ThreadPool pool(2);
  NavierStokesFft ns(grid, {}, pool, FftPlanning::estimate);
  VectorField u = random_field(grid, 6), N;  // not even divergence-free
  ns.convection(u, N);
  double work = 0.0, scale = 0.0;
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) {
      work += u[d][c] * N[d][c];
      scale += std::abs(u[d][c] * N[d][c]);
    }
  fmt::print("skew-symmetric convection: sum u.N(u) = {:.1e} (sum |u.N| = {:.1e})\n", work, scale);
  EXPECT_LT(std::abs(work), 1e-13 * scale);
  // A uniform flow has no convective term.
  VectorField uniform(grid, 0.3);
  ns.convection(uniform, N);
  double m = 0.0;
  for (int d = 0; d < 3; ++d) m = std::max(m, max_abs(N[d]));
  EXPECT_EQ(m, 0.0);
}

// The convective term against the formula written node by node with periodic indices: the
// skew-symmetric N_a = sum_d [u_d (a_{+d} - a_{-d}) + (u_d a)_{+d} - (u_d a)_{-d}] / (4 h_d).
TEST(NavierStokesFft, ConvectionMatchesTheNodeFormula) {
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    NavierStokesFft ns(grid, {}, pool, FftPlanning::estimate);
    const VectorField u = random_field(grid, 16);
    VectorField N;
    ns.convection(u, N);
    const auto& n = grid.n;
    double err = 0.0, scale = 0.0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const int at[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            double sum = 0.0;
            for (int d = 0; d < 3; ++d) {
              int p[3] = {i, j, k}, m[3] = {i, j, k};
              p[d] = (at[d] + 1) % n[std::size_t(d)];
              m[d] = (at[d] + n[std::size_t(d)] - 1) % n[std::size_t(d)];
              const double ud = u[d](i, j, k), udp = u[d](p[0], p[1], p[2]), udm = u[d](m[0], m[1], m[2]);
              const double ap = u[a](p[0], p[1], p[2]), am = u[a](m[0], m[1], m[2]);
              sum += (ud * (ap - am) + udp * ap - udm * am) / (4.0 * grid.h(d));
            }
            err = std::max(err, std::abs(N[a](i, j, k) - sum));
            scale = std::max(scale, std::abs(sum));
          }
        }
    fmt::print("convection, {} thread(s): max |N - node formula| = {:.1e} (max |N| {:.1e})\n", threads, err, scale);
    EXPECT_LT(err, 1e-14 * scale);
  }
}

// One step's inputs for comparing ways of taking it: a projected random u, a force g, an
// earlier convective term N_prev.
class StepInputs : public ::testing::Test {
 protected:
  void SetUp() override { ns.project(u); }
  ThreadPool pool{2};
  NavierStokesFft ns{grid, {1000.0, 1e-3, true}, pool, FftPlanning::estimate};
  VectorField u = random_field(grid, 7), g = random_field(grid, 8), N_prev = random_field(grid, 9);
  const double dt = 1e-3;
};

double relative_max_diff(const VectorField& a, const VectorField& ref) {
  double scale = 0.0;
  for (int d = 0; d < 3; ++d) scale = std::max(scale, max_abs(ref[d]));
  return max_diff(a, ref) / scale;
}

// The fused step (AB2 convection folded into the right-hand side, N computed on the way)
// must equal the unfused sequence: N = N(u), g' = g - 3/2 N + 1/2 N_prev, advance(u, g').
TEST_F(StepInputs, FusedConvectionStepEqualsConvectionThenAdvance) {
  for (bool first : {false, true}) {
    const VectorField none;
    const VectorField& prev = first ? none : N_prev;
    VectorField N_ref, g_ref(grid), next_ref, N, next;
    ns.convection(u, N_ref);
    const VectorField& Nm = first ? N_ref : N_prev;
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < grid.size(); ++c) g_ref[d][c] = g[d][c] - (1.5 * N_ref[d][c] - 0.5 * Nm[d][c]);
    ns.advance(u, g_ref, dt, next_ref);
    ns.advance(u, g, prev, N, dt, next);
    const double e_next = relative_max_diff(next, next_ref), e_N = max_diff(N, N_ref);
    fmt::print("fused AB2 step ({} step): max |u - u_ref| / max |u_ref| = {:.1e}, max |N - N_ref| = {:.1e}\n",
               first ? "first" : "later", e_next, e_N);
    EXPECT_EQ(e_N, 0.0);  // the same arithmetic, row by row
    EXPECT_LT(e_next, 1e-14);
  }
}

// begin_step + (the caller adds dt g into the right-hand side) + finish_step is advance().
TEST_F(StepInputs, SplitStepEqualsAdvance) {
  VectorField N_ref, next_ref, N, next;
  ns.advance(u, g, N_prev, N_ref, dt, next_ref);
  VectorField& rhs = ns.begin_step(u, &N_prev, &N, dt);
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < grid.size(); ++c) rhs[d][c] += dt * g[d][c];
  ns.finish_step(dt, next);
  const double err = relative_max_diff(next, next_ref);
  fmt::print("split step: max |u - u_advance| / max |u_advance| = {:.1e}, max |N - N_advance| = {:.1e}\n", err,
             max_diff(N, N_ref));
  EXPECT_EQ(max_diff(N, N_ref), 0.0);
  EXPECT_LT(err, 1e-14);
}

}  // namespace
}  // namespace ib
