// Spreading, interpolation and weight computation per point, for each kernel, 1 and 2
// threads, at 64^3 with 5e4 points of a synthetic fibre net in fibre order
// (bench/synthetic_fibre_net.hpp). Counter "per_point" is wall time per point.
//
//   build-<you>/bench/bench_coupling --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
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

}  // namespace

BENCHMARK_MAIN();
