// Spreading, interpolation and weight computation per point, for each kernel, 1 and 2
// threads, at 64^3 with 5e4 points of a synthetic fibre net in fibre order
// (bench/synthetic_fibre_net.hpp). Counter "per_point" is wall time per point.
//
//   build-<you>/bench/bench_coupling --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
#include "grid/field_ops.hpp"
#include "synthetic_fibre_net.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace ib;

const Grid grid({0.04, 0.04, 0.04}, {64, 64, 64});
constexpr long points = 50000;

const bench::SyntheticNet& net() {
  static const bench::SyntheticNet n = bench::synthetic_tube(points, 0.04, 0.04, 0.04);
  return n;
}

void per_point(benchmark::State& state) {
  state.counters["per_point"] = benchmark::Counter(double(net().X.cols()),
                                                   benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
}

// range(0): kernel, range(1): threads, range(2): spread strategy (0 colouring, 1 buffers)
void BM_weights(benchmark::State& state) {
  ThreadPool pool(int(state.range(1)));
  DeltaWeights w;
  for (auto _ : state) {
    compute_weights(grid, KernelType(state.range(0)), net().X, pool, w, SpreadStrategy(state.range(2)));
    benchmark::DoNotOptimize(w.w.data());
  }
  per_point(state);
}

void BM_spread(benchmark::State& state) {
  ThreadPool pool(int(state.range(1)));
  DeltaWeights w;
  compute_weights(grid, KernelType(state.range(0)), net().X, pool, w, SpreadStrategy(state.range(2)));
  const Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Random(3, net().X.cols());
  VectorField f(grid);
  std::vector<VectorField> scratch;
  for (auto _ : state) {
    spread(w, F, grid, pool, f, scratch);
    benchmark::DoNotOptimize(f[0].data());
  }
  per_point(state);
}

void BM_interpolate(benchmark::State& state) {
  ThreadPool pool(int(state.range(1)));
  DeltaWeights w;
  compute_weights(grid, KernelType(state.range(0)), net().X, pool, w);
  const VectorField u(grid, 1.0);
  Eigen::Matrix3Xd U;
  for (auto _ : state) {
    interpolate(w, u, pool, U);
    benchmark::DoNotOptimize(U.data());
  }
  per_point(state);
}

// The fused J(X) u of the integrator's X^n (interpolate_at: weights made and used at once),
// against compute_weights + interpolate above.
void BM_interpolate_at(benchmark::State& state) {
  ThreadPool pool(int(state.range(1)));
  const VectorField u(grid, 1.0);
  Eigen::Matrix3Xd U;
  for (auto _ : state) {
    interpolate_at(grid, KernelType(state.range(0)), net().X, u, pool, U);
    benchmark::DoNotOptimize(U.data());
  }
  per_point(state);
}

// The midpoint velocity J (a + b) / 2 at 64x32x32 (the paper's grid), two ways, against the
// number of points: range(0) 0 interpolate_mean (both fields interpolated), 1 the mean
// formed on the grid (average_in_place) and interpolated once; range(1) points, range(2)
// threads. The crossover sets IbIntegrator's choice (mean_on_grid_points_per_node in ib_integrator.cpp).
void BM_midpoint_velocity(benchmark::State& state) {
  const Grid g({0.064, 0.032, 0.032}, {64, 32, 32});
  ThreadPool pool(int(state.range(2)));
  const auto tube = bench::synthetic_tube(state.range(1), g.L[0], g.L[1], g.L[2]);
  DeltaWeights w;
  compute_weights(g, KernelType::ib4, tube.X, pool, w);
  VectorField a(g, 1.0);
  const VectorField b(g, 2.0);
  Eigen::Matrix3Xd U;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      interpolate_mean(w, a, b, pool, U);
    } else {
      average_in_place(a, b, pool);
      interpolate(w, a, pool, U);
    }
    benchmark::DoNotOptimize(U.data());
  }
  state.counters["points_per_node"] = double(tube.X.cols()) / double(g.size());
}

void kernel_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"kernel", "threads", "buffers"});  // kernel: 0 ib4, 1 ib3, 2 ib6, 3 bspline4
  for (int k = 0; k < 4; ++k) {
    b->Args({k, 1, 0});
    b->Args({k, 2, 0});
  }
  b->Args({0, 2, 1});  // ib4, two threads, per-thread buffers
  b->Unit(benchmark::kMicrosecond)->UseRealTime();
}

BENCHMARK(BM_weights)->Apply(kernel_args);
BENCHMARK(BM_spread)->Apply(kernel_args);
BENCHMARK(BM_interpolate)->Apply(kernel_args);
BENCHMARK(BM_interpolate_at)->Apply(kernel_args);
BENCHMARK(BM_midpoint_velocity)
    ->ArgNames({"grid_mean", "points", "threads"})
    ->ArgsProduct({{0, 1}, {500, 2000, 5000, 10000, 20000, 50000}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
