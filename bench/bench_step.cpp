// Whole IB steps (IbIntegrator::step: forces, 1 weight set, 1 spread, 6 FFTs, convection, the
// midpoint velocity, and with the interpolating predictor one more interpolation at X^n with
// its weights made on the fly) on a synthetic fibre net (bench/synthetic_fibre_net.hpp,
// springs of ib::forces), with the time split into phases, and the step against the sum of
// its floors: the same FFTs, spread, interpolations, weights and forces each timed alone in
// the same run (medians of 15 repetitions). Counters are milliseconds per step.
//
//   build-<you>/bench/bench_step --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "coupling/delta_weights.hpp"
#include "coupling/spread_interpolate.hpp"
#include "fluid/periodic_fft.hpp"
#include "grid/field_ops.hpp"
#include "forces/spring_forces.hpp"
#include "integrators/ib_integrator.hpp"
#include "synthetic_fibre_net.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

namespace {

using namespace ib;

const char* wisdom = "/tmp/ib_bench_step.wisdom";

struct Case {
  Grid grid;
  long points;            // moving points (the tube of springs)
  long fixed_points = 0;  // points of a fixed wall around it (IbParams::fixed_points)
};

Case bench_case(long c) {
  switch (c) {
    case 0: return {Grid({0.064, 0.032, 0.032}, {64, 32, 32}), 5000};
    case 1: return {Grid({0.064, 0.032, 0.032}, {64, 32, 32}), 50000};
    case 3: return {Grid({0.064, 0.032, 0.032}, {64, 32, 32}), 50000, 50000};
    default: return {Grid({0.04, 0.04, 0.04}, {128, 128, 128}), 500000};
  }
}

// A fixed wall of about n points: a synthetic tube 1.25x wider than the moving one (points
// appended after the moving ones), so that the two never share a grid cell's stencil.
Eigen::Matrix3Xd wall_points(long n, const Grid& grid) {
  if (n == 0) return Eigen::Matrix3Xd(3, 0);
  Eigen::Matrix3Xd W = bench::synthetic_tube(n, grid.L[0], grid.L[1], grid.L[2]).X;
  const Eigen::Vector3d centre(0.0, 0.5 * grid.L[1], 0.5 * grid.L[2]);
  for (Eigen::Index p = 0; p < W.cols(); ++p) W.block<2, 1>(1, p) = centre.tail<2>() + 1.25 * (W.block<2, 1>(1, p) - centre.tail<2>());
  return W;
}

double process_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

struct Timing {
  double wall = 0.0, cpu = 0.0;  // medians [ms]; cpu = process CPU time (all threads)
};

double median(std::vector<double> t) {
  std::nth_element(t.begin(), t.begin() + long(t.size() / 2), t.end());
  return t[t.size() / 2];
}

// Median wall and CPU time [ms] of f() over `reps` calls. On a shared machine the CPU time
// of a one-thread run is the figure that does not include the other jobs.
template <class F>
Timing median_ms(int reps, F&& f) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double c0 = process_cpu_ms();
    f();
    cpu.push_back(process_cpu_ms() - c0);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return {median(wall), median(cpu)};
}

// range(0): case (0: 64x32x32 + 5e3 points, 1: 64x32x32 + 5e4, 2: 128^3 + 5e5, 3: case 1
// and a fixed wall of 5e4 points, whose weights are computed once, not every step),
// range(1): threads, range(2): convection, range(3): predictor (0 interpolate, 1 extrapolate,
// 2 previous_weights)
void BM_step(benchmark::State& state) {
  const Case c = bench_case(state.range(0));
  const Grid& grid = c.grid;
  const int threads = int(state.range(1));
  const auto net = bench::synthetic_tube(c.points, grid.L[0], grid.L[1], grid.L[2]);
  SpringForces springs;
  springs.append(net.segments);
  const Eigen::Matrix3Xd wall = wall_points(c.fixed_points, grid);
  Eigen::Matrix3Xd X0(3, net.X.cols() + wall.cols());
  X0 << net.X, wall;
  IbParams params;
  for (Eigen::Index p = net.X.cols(); p < X0.cols(); ++p) params.fixed_points.push_back(p);
  params.convection = state.range(2) != 0;
  params.threads = threads;
  params.predictor = Predictor(state.range(3));
  const int interpolations = params.predictor == Predictor::interpolate ? 2 : 1;
  IbIntegrator integrator(grid, params, {&springs}, wisdom);
  IbState s = make_state(grid, X0);
  const double dt = 1e-6;
  for (int n = 0; n < 2; ++n) integrator.step(s, dt);
  integrator.reset_timings();
  const double cpu0 = process_cpu_ms();
  for (auto _ : state) integrator.step(s, dt);
  const double step_cpu = (process_cpu_ms() - cpu0) / double(state.iterations());

  const PhaseTimes& T = integrator.timings();
  const double per = 1e3 / double(T.steps);
  state.counters["fft"] = T.fft * per;
  state.counters["spread"] = T.spread * per;
  state.counters["interp"] = T.interpolate * per;
  state.counters["weights"] = T.weights * per;
  state.counters["forces"] = T.forces * per;
  state.counters["rest"] = T.rest * per;
  state.counters["points"] = double(net.X.cols());
  state.counters["fixed_points"] = double(wall.cols());
  state.counters["step_cpu"] = step_cpu;

  // Floors, each phase alone, same machine, same run.
  const int reps = c.points > 100000 ? 5 : 15;
  ThreadPool pool(threads);
  PeriodicFft fft(grid, pool, FftPlanning::measure, wisdom);
  VectorField u(grid, 1e-3), f(grid);
  std::array<ComplexField, 3> spec{fft.make_spectral(), fft.make_spectral(), fft.make_spectral()};
  const Timing fft_floor = median_ms(reps, [&] {
    fft.forward(u, spec);
    fft.inverse(spec, u, false);
  });
  // The moving points' weights, interpolation and spread, and the fixed points' spread
  // (their weights once, outside the floor).
  const Eigen::Matrix3Xd X_moving = s.X.leftCols(net.X.cols());
  DeltaWeights w, w_fixed;
  compute_weights(grid, params.kernel, wall, pool, w_fixed);
  const Timing weights_floor = median_ms(reps, [&] { compute_weights(grid, params.kernel, X_moving, pool, w); });
  Eigen::Matrix3Xd U, F = Eigen::Matrix3Xd::Zero(3, s.X.cols());
  const Eigen::Matrix3Xd F_fixed = Eigen::Matrix3Xd::Zero(3, wall.cols());
  // The step's interpolations: at X^n with the weights made on the fly (interpolating
  // predictor), and the midpoint velocity J (u^n + u^{n+1}) / 2 at X^{n+1/2}: with J u^{n+1}
  // as well (previous-weights predictor), or else the cheaper of the two ways the integrator
  // chooses between (both fields interpolated, or the mean formed on the grid).
  VectorField v(grid, 2e-3);
  Eigen::Matrix3Xd Ub;
  const Timing interp_at_floor = median_ms(reps, [&] { interpolate_at(grid, params.kernel, X_moving, u, pool, U); });
  const Timing mean_points = median_ms(reps, [&] {
    interpolate_mean(w, u, v, pool, U, params.predictor == Predictor::previous_weights ? &Ub : nullptr);
  });
  const Timing mean_grid = median_ms(reps, [&] {
    average_in_place(v, u, pool);
    interpolate(w, v, pool, U);
  });
  const Timing interp_floor =
      params.predictor == Predictor::previous_weights || mean_points.wall < mean_grid.wall ? mean_points : mean_grid;
  std::vector<VectorField> scratch;
  const Timing spread_floor = median_ms(reps, [&] {
    spread(w, U, grid, pool, f, scratch);
    if (wall.cols() > 0) spread(w_fixed, F_fixed, grid, pool, f, scratch);
  });
  const Timing forces_floor = median_ms(reps, [&] {
    F.setZero();
    springs.add_forces(s.X, 0.0, F);
  });
  // The step does 1 weight set (at X^{n+1/2}), the midpoint velocity with it, 1 spread, 3+3
  // FFTs, the forces once, and with the interpolating predictor 1 interpolate_at (at X^n).
  auto sum = [&](double Timing::*m) {
    return fft_floor.*m + weights_floor.*m + interp_floor.*m + (interpolations - 1) * interp_at_floor.*m +
           spread_floor.*m + forces_floor.*m;
  };
  state.counters["floor_fft"] = fft_floor.wall;
  state.counters["floor_spread"] = spread_floor.wall;
  state.counters["floor_interp"] = interp_floor.wall;
  state.counters["floor_weights"] = weights_floor.wall;
  state.counters["floor_interp_at"] = interp_at_floor.wall;
  state.counters["floor_forces"] = forces_floor.wall;
  state.counters["floor_sum"] = sum(&Timing::wall);
  state.counters["floor_sum_cpu"] = sum(&Timing::cpu);
  state.counters["step_over_floors"] = T.total * per / sum(&Timing::wall);
  state.counters["cpu_step_over_floors"] = step_cpu / sum(&Timing::cpu);
  state.counters["cpu_floor_fft"] = fft_floor.cpu;
  state.counters["cpu_floor_spread"] = spread_floor.cpu;
  state.counters["cpu_floor_interp"] = interp_floor.cpu;
  state.counters["cpu_floor_weights"] = weights_floor.cpu;
  state.counters["cpu_floor_interp_at"] = interp_at_floor.cpu;
  state.counters["cpu_floor_forces"] = forces_floor.cpu;
}
BENCHMARK(BM_step)
    ->ArgNames({"case", "threads", "convection", "predictor"})
    ->Args({0, 1, 1, 0})->Args({0, 2, 1, 0})->Args({0, 1, 1, 2})->Args({0, 2, 1, 2})
    ->Args({1, 1, 1, 0})->Args({1, 2, 1, 0})->Args({1, 1, 0, 0})->Args({1, 1, 1, 1})->Args({1, 2, 1, 1})
    ->Args({1, 1, 1, 2})->Args({1, 2, 1, 2})->Args({1, 1, 0, 2})
    ->Args({3, 1, 1, 0})
    ->Args({2, 1, 1, 0})->Args({2, 2, 1, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
