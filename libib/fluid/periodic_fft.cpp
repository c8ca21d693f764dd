#include "fluid/periodic_fft.hpp"

#include <fftw3.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <mutex>
#include <stdexcept>

namespace ib {

namespace {

// FFTW's planner and its wisdom are process-wide and not thread-safe: every planning call in
// this process goes through this lock.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

unsigned planner_flag(FftPlanning p) {
  switch (p) {
    case FftPlanning::estimate: return FFTW_ESTIMATE;
    case FftPlanning::patient: return FFTW_PATIENT;
    case FftPlanning::measure: break;
  }
  return FFTW_MEASURE;
}

fftw_complex* as_fftw(Complex* p) { return reinterpret_cast<fftw_complex*>(p); }

class Stopwatch {
 public:
  explicit Stopwatch(double& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& sink_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

PeriodicFft::PeriodicFft(const Grid& grid, ThreadPool& pool, FftPlanning planning,
                         const std::string& wisdom_path, FftThreading threading)
    : grid_(grid), pool_(pool) {
  const int nx = grid.n[0], ny = grid.n[1], nz = grid.n[2];
  const bool big = grid.size() >= Index(128) * 128 * 128;
  fftw_threads_ = pool.size() > 1 && (threading == FftThreading::fftw ||
                                      (threading == FftThreading::automatic && big));
  std::lock_guard lock(planner_mutex());
  static const bool threads_ready = fftw_init_threads() != 0;
  if (!threads_ready) throw std::runtime_error("FFTW: fftw_init_threads failed");
  fftw_plan_with_nthreads(fftw_threads_ ? pool.size() : 1);
  if (!wisdom_path.empty() && fftw_import_wisdom_from_filename(wisdom_path.c_str()) == 0)
    spdlog::debug("FFTW wisdom file {} absent or unreadable; planning from scratch", wisdom_path);
  // Plans are made on scratch arrays of the fields' alignment (AlignedAllocator: 64 bytes)
  // and then executed on the fields with the new-array interface.
  ScalarField real(grid);
  ComplexField spectral(std::size_t(grid.spectral_size()));
  const unsigned flags = planner_flag(planning);
  forward_plan_ = fftw_plan_dft_r2c_3d(nz, ny, nx, real.data(), as_fftw(spectral.data()), flags);
  inverse_plan_ = fftw_plan_dft_c2r_3d(nz, ny, nx, as_fftw(spectral.data()), real.data(),
                                       flags | FFTW_DESTROY_INPUT);
  fftw_plan_with_nthreads(1);
  if (!forward_plan_ || !inverse_plan_) throw std::runtime_error("FFTW: planning failed");
  if (!wisdom_path.empty() && fftw_export_wisdom_to_filename(wisdom_path.c_str()) == 0)
    spdlog::warn("could not write FFTW wisdom to {}", wisdom_path);
}

PeriodicFft::~PeriodicFft() {
  std::lock_guard lock(planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(forward_plan_));
  fftw_destroy_plan(static_cast<fftw_plan>(inverse_plan_));
}

SpectralRange PeriodicFft::spectral_range() const {
  SpectralRange r;
  r.end = {grid_.n[0] / 2 + 1, grid_.n[1], grid_.n[2]};
  r.n = r.end;
  return r;
}

void PeriodicFft::forward(const ScalarField& in, ComplexField& out) {
  Stopwatch sw(seconds_);
  fftw_execute_dft_r2c(static_cast<fftw_plan>(forward_plan_), const_cast<double*>(in.data()),
                       as_fftw(out.data()));
}

void PeriodicFft::inverse(ComplexField& in, ScalarField& out, bool normalise) {
  Stopwatch sw(seconds_);
  fftw_execute_dft_c2r(static_cast<fftw_plan>(inverse_plan_), as_fftw(in.data()), out.data());
  if (!normalise) return;
  const double scale = 1.0 / double(grid_.size());
  double* o = out.data();
  for (Index c = 0, n = out.size(); c < n; ++c) o[c] *= scale;
}

void PeriodicFft::forward(const VectorField& in, std::array<ComplexField, 3>& out) {
  Stopwatch sw(seconds_);
  auto one = [&](int d) {
    fftw_execute_dft_r2c(static_cast<fftw_plan>(forward_plan_), const_cast<double*>(in[d].data()),
                         as_fftw(out[std::size_t(d)].data()));
  };
  if (fftw_threads_) {
    for (int d = 0; d < 3; ++d) one(d);
  } else {
    pool_.run_tasks(3, one);
  }
}

void PeriodicFft::inverse(std::array<ComplexField, 3>& in, VectorField& out, bool normalise) {
  Stopwatch sw(seconds_);
  const double scale = 1.0 / double(grid_.size());
  auto one = [&](int d) {
    fftw_execute_dft_c2r(static_cast<fftw_plan>(inverse_plan_), as_fftw(in[std::size_t(d)].data()),
                         out[d].data());
    if (!normalise) return;
    double* o = out[d].data();
    for (Index c = 0, n = out[d].size(); c < n; ++c) o[c] *= scale;
  };
  if (fftw_threads_) {
    for (int d = 0; d < 3; ++d) one(d);
  } else {
    pool_.run_tasks(3, one);
  }
}

}  // namespace ib
