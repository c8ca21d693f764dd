// Whole IB steps (IbIntegrator::step: 2 weight sets, 2 interpolations, forces, 1 spread,
// 6 FFTs, convection) on a synthetic fibre net (bench/synthetic_fibre_net.hpp, springs of
// ib::forces), with the time split into phases, and the step against the sum of its floors:
// the same FFTs, spread, interpolations, weights and forces each timed alone in the same run
// (medians of 15 repetitions). Counters are milliseconds per step.
//
//   build-<you>/bench/bench_step --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
#include "fluid/periodic_fft.hpp"
#include "forces/spring_forces.hpp"
#include "integrators/ib_integrator.hpp"
#include "synthetic_fibre_net.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace {

using namespace ib;

const char* wisdom = "/tmp/ib_bench_step.wisdom";

struct Case {
  Grid grid;
  long points;
};

Case bench_case(long c) {
  switch (c) {
    case 0: return {Grid({0.064, 0.032, 0.032}, {64, 32, 32}), 5000};
    case 1: return {Grid({0.064, 0.032, 0.032}, {64, 32, 32}), 50000};
    default: return {Grid({0.04, 0.04, 0.04}, {128, 128, 128}), 500000};
  }
}

// Median wall time [ms] of f() over `reps` calls.
template <class F>
double median_ms(int reps, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(t.begin(), t.begin() + reps / 2, t.end());
  return t[std::size_t(reps / 2)];
}

// range(0): case (0: 64x32x32 + 5e3 points, 1: 64x32x32 + 5e4, 2: 128^3 + 5e5),
// range(1): threads, range(2): convection
void BM_step(benchmark::State& state) {
  const Case c = bench_case(state.range(0));
  const Grid& grid = c.grid;
  const int threads = int(state.range(1));
  const auto net = bench::synthetic_tube(c.points, grid.L[0], grid.L[1], grid.L[2]);
  SpringForces springs;
  springs.append(net.segments);
  IbParams params;
  params.convection = state.range(2) != 0;
  params.threads = threads;
  IbIntegrator integrator(grid, params, {&springs}, wisdom);
  IbState s = make_state(grid, net.X);
  const double dt = 1e-6;
  for (int n = 0; n < 2; ++n) integrator.step(s, dt);
  integrator.reset_timings();
  for (auto _ : state) integrator.step(s, dt);

  const PhaseTimes& T = integrator.timings();
  const double per = 1e3 / double(T.steps);
  state.counters["fft"] = T.fft * per;
  state.counters["spread"] = T.spread * per;
  state.counters["interp"] = T.interpolate * per;
  state.counters["weights"] = T.weights * per;
  state.counters["forces"] = T.forces * per;
  state.counters["rest"] = T.rest * per;
  state.counters["points"] = double(net.X.cols());

  // Floors, each phase alone, same machine, same run.
  const int reps = c.points > 100000 ? 5 : 15;
  ThreadPool pool(threads);
  PeriodicFft fft(grid, pool, FftPlanning::measure, wisdom);
  VectorField u(grid, 1e-3), f(grid);
  std::array<ComplexField, 3> spec{fft.make_spectral(), fft.make_spectral(), fft.make_spectral()};
  const double fft_floor = median_ms(reps, [&] {
    fft.forward(u, spec);
    fft.inverse(spec, u, false);
  });
  DeltaWeights w;
  const double weights_floor = 2.0 * median_ms(reps, [&] { compute_weights(grid, params.kernel, s.X, pool, w); });
  Eigen::Matrix3Xd U, F = Eigen::Matrix3Xd::Zero(3, s.X.cols());
  const double interp_floor = 2.0 * median_ms(reps, [&] { interpolate(w, u, pool, U); });
  std::vector<VectorField> scratch;
  const double spread_floor = median_ms(reps, [&] { spread(w, U, grid, pool, f, scratch); });
  const double forces_floor = median_ms(reps, [&] {
    F.setZero();
    springs.add_forces(s.X, 0.0, F);
  });
  const double floors = fft_floor + weights_floor + interp_floor + spread_floor + forces_floor;
  state.counters["floor_fft"] = fft_floor;
  state.counters["floor_spread"] = spread_floor;
  state.counters["floor_interp2"] = interp_floor;
  state.counters["floor_weights2"] = weights_floor;
  state.counters["floor_forces"] = forces_floor;
  state.counters["floor_sum"] = floors;
  state.counters["step_over_floors"] = T.total * per / floors;
}
BENCHMARK(BM_step)
    ->ArgNames({"case", "threads", "convection"})
    ->Args({0, 1, 1})->Args({0, 2, 1})
    ->Args({1, 1, 1})->Args({1, 2, 1})->Args({1, 1, 0})
    ->Args({2, 1, 1})->Args({2, 2, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
