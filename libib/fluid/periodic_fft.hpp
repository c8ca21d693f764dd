#pragma once
// The grid + FFT layer: real-to-complex transforms of grid fields on the periodic box,
// with FFTW plans made once (RAII, non-copyable) and wisdom cached in a file.
//
// This class is the one place that knows how the data is distributed. Everything above it
// (NavierStokesFft) touches spectral data only through SpectralRange: the local block of
// wavenumbers (kx, ky, kz index ranges). For an MPI slab decomposition this class would
// become the fftw_mpi version: each rank holds a z-slab of the real field (local nz, from
// fftw_mpi_local_size_3d_transposed) and, with FFTW_MPI_TRANSPOSED_OUT, a y-slab of the
// spectral field; spectral_range() then returns that rank's ky range (and the axis order
// of the transposed layout), and the Navier-Stokes solver, which loops over the range,
// needs no change. The physical-space stencils would need one halo plane per side.
//
// Layout: real arrays as in grid.hpp (x fastest); spectral arrays (nx/2+1) x ny x nz,
// kx fastest. forward() is unnormalised; inverse() divides by nx ny nz unless told not to.

#include "fluid/fft_planning.hpp"
#include "grid/field.hpp"
#include "grid/thread_pool.hpp"

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace ib {

using Complex = std::complex<double>;
using ComplexField = std::vector<Complex, AlignedAllocator<Complex>>;

// How a VectorField's transforms use more than one thread.
enum class FftThreading {
  automatic,       // components below 128^3 nodes, fftw from 128^3 on (docs/benchmarks.md)
  components,      // the three components concurrently, each on a one-thread plan
  fftw,            // one component after the other, each with FFTW's own threads
};

struct SpectralRange {
  std::array<int, 3> begin{};  // first (kx, ky, kz) index held locally
  std::array<int, 3> end{};    // one past the last
  std::array<int, 3> n{};      // local extents (end - begin), kx fastest in memory
};

class PeriodicFft {
 public:
  // threads > 1 with a grid of >= 128^3 nodes: each transform uses FFTW's own threads;
  // smaller grids: one-thread plans, and the three components of a VectorField are
  // transformed concurrently on the pool (FFTW's threads gain nothing there, TOOLCHAIN.md).
  PeriodicFft(const Grid& grid, ThreadPool& pool, FftPlanning planning,
              const std::string& wisdom_path = "",
              FftThreading threading = FftThreading::automatic);
  ~PeriodicFft();
  PeriodicFft(const PeriodicFft&) = delete;
  PeriodicFft& operator=(const PeriodicFft&) = delete;

  const Grid& grid() const { return grid_; }
  SpectralRange spectral_range() const;
  ComplexField make_spectral() const { return ComplexField(std::size_t(grid_.spectral_size())); }

  void forward(const ScalarField& in, ComplexField& out);
  // inverse() destroys `in`; normalise = false skips the division by nx ny nz (for callers
  // that fold it into their own spectral factor).
  void inverse(ComplexField& in, ScalarField& out, bool normalise = true);
  void forward(const VectorField& in, std::array<ComplexField, 3>& out);
  void inverse(std::array<ComplexField, 3>& in, VectorField& out, bool normalise = true);

  double seconds() const { return seconds_; }  // wall time spent in transforms
  void reset_seconds() { seconds_ = 0.0; }

 private:
  Grid grid_;
  ThreadPool& pool_;
  bool fftw_threads_ = false;
  void* forward_plan_ = nullptr;  // fftw_plan
  void* inverse_plan_ = nullptr;
  double seconds_ = 0.0;
};

}  // namespace ib
