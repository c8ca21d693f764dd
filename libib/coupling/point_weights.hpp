#pragma once
// The delta weights of one point, per axis (internal to libib/coupling): shared by
// compute_weights, which stores them for every point, and interpolate_at, which uses them
// at once and stores nothing.

#include "grid/grid.hpp"
#include "kernels/delta_kernels.hpp"
#include "kernels/kernel_type.hpp"

#include <cmath>
#include <cstdint>

namespace ib::detail {

// Throws std::invalid_argument naming `who` when an axis has fewer nodes than the kernel's
// support (its stencil would wrap onto itself).
void check_kernel_fits(const Grid& grid, KernelType kernel, const char* who);

// What the weights of a point need of the grid, computed once per call.
struct AxisMap {
  double inv_h[3];
  std::int32_t stride[3];  // linear-index strides: 1, nx, nx ny
  int n[3];

  explicit AxisMap(const Grid& grid)
      : inv_h{1.0 / grid.h(0), 1.0 / grid.h(1), 1.0 / grid.h(2)},
        stride{1, grid.n[0], grid.n[0] * grid.n[1]},
        n{grid.n[0], grid.n[1], grid.n[2]} {}
};

// phi along each axis into w (3 S values: x, then y, then z) and the wrapped node offsets
// into idx (see DeltaWeights). False when a coordinate is not finite (or absurdly far away);
// w and idx are then not all set.
template <class Kernel>
bool point_weights(const AxisMap& m, const double* x, double* w, std::int32_t* idx) {
  constexpr int S = Kernel::support;
  constexpr int offset = kernel_offset<Kernel>();
  for (int d = 0; d < 3; ++d) {
    const double s = x[d] * m.inv_h[d];  // position in grid units
    if (!(std::abs(s) < 1.0e9)) return false;  // also catches NaN
    const int first = Kernel::first_node(s);
    Kernel::weights(s - first - offset, w + S * d);
    const int n = m.n[d];
    int i = first;  // wrapped into [0, n); the division only for points outside the box
    if (i < 0 || i >= n) {
      i %= n;
      if (i < 0) i += n;
    }
    for (int a = 0; a < S; ++a, i = (i + 1 == n) ? 0 : i + 1) idx[S * d + a] = i * m.stride[d];
  }
  return true;
}

}  // namespace ib::detail
