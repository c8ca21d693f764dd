// FFT round trips (r2c + c2r) of the fluid solver's grid + FFT layer: one scalar field, and a
// velocity field (three components; concurrently on one-thread plans below 128^3, FFTW's
// threads from 128^3 on), with 1 and 2 threads. Plans: FFTW_MEASURE, wisdom cached in
// /tmp/ib_bench_fft.wisdom; BM_fft_planning compares FFTW_MEASURE with FFTW_PATIENT plans
// (`--fft-planning`) on one thread, each with its own wisdom file.
//
//   build-<you>/bench/bench_fft --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "fluid/periodic_fft.hpp"

#include <benchmark/benchmark.h>

#include <array>

namespace {

using namespace ib;

const char* wisdom = "/tmp/ib_bench_fft.wisdom";

Grid bench_grid(int nx, int ny, int nz) { return Grid({nx * 1e-3, ny * 1e-3, nz * 1e-3}, {nx, ny, nz}); }

void BM_fft_scalar_round_trip(benchmark::State& state) {
  const Grid g = bench_grid(int(state.range(0)), int(state.range(1)), int(state.range(2)));
  ThreadPool pool(1);
  PeriodicFft fft(g, pool, FftPlanning::measure, wisdom);
  ScalarField f(g, 1.0);
  ComplexField spec = fft.make_spectral();
  for (auto _ : state) {
    fft.forward(f, spec);
    fft.inverse(spec, f, false);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_fft_scalar_round_trip)->Args({64, 32, 32})->Args({64, 64, 64})->Args({128, 128, 128})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// The timing loop of a velocity (three-component) round trip.
void time_velocity_round_trip(benchmark::State& state, const Grid& g, PeriodicFft& fft) {
  VectorField u(g, 1.0);
  std::array<ComplexField, 3> spec{fft.make_spectral(), fft.make_spectral(), fft.make_spectral()};
  for (auto _ : state) {
    fft.forward(u, spec);
    fft.inverse(spec, u, false);
    benchmark::DoNotOptimize(u[0].data());
  }
}

void BM_fft_vector_round_trip(benchmark::State& state) {
  const Grid g = bench_grid(int(state.range(0)), int(state.range(1)), int(state.range(2)));
  ThreadPool pool(int(state.range(3)));
  PeriodicFft fft(g, pool, FftPlanning::measure, wisdom, FftThreading(state.range(4)));
  time_velocity_round_trip(state, g, fft);
}
BENCHMARK(BM_fft_vector_round_trip)
    ->ArgNames({"nx", "ny", "nz", "threads", "mode"})  // mode 1: components concurrent, 2: FFTW threads
    ->Args({64, 32, 32, 1, 1})->Args({64, 32, 32, 2, 1})->Args({64, 32, 32, 2, 2})
    ->Args({64, 64, 64, 1, 1})->Args({64, 64, 64, 2, 1})->Args({64, 64, 64, 2, 2})
    ->Args({128, 128, 128, 1, 1})->Args({128, 128, 128, 2, 1})->Args({128, 128, 128, 2, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// The velocity round trip with plans made by FFTW_MEASURE (planning 1) or FFTW_PATIENT (2).
void BM_fft_planning(benchmark::State& state) {
  const Grid g = bench_grid(int(state.range(0)), int(state.range(1)), int(state.range(2)));
  const bool patient = state.range(3) == 2;
  ThreadPool pool(1);
  PeriodicFft fft(g, pool, patient ? FftPlanning::patient : FftPlanning::measure,
                  patient ? "/tmp/ib_bench_fft_patient.wisdom" : wisdom);
  time_velocity_round_trip(state, g, fft);
}
BENCHMARK(BM_fft_planning)
    ->ArgNames({"nx", "ny", "nz", "planning"})
    ->Args({64, 32, 32, 1})->Args({64, 32, 32, 2})->Args({32, 32, 64, 1})->Args({32, 32, 64, 2})
    ->Args({72, 72, 144, 1})->Args({72, 72, 144, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
