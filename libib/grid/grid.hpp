#pragma once
// The periodic Eulerian grid of the fluid solver.
//
// The box is [0, Lx) x [0, Ly) x [0, Lz), periodic in all three directions. The grid is
// NODE-BASED and collocated: node (i, j, k) sits at x = (i hx, j hy, k hz), i = 0..nx-1,
// with hx = Lx / nx (and likewise for y, z); every velocity component, the pressure and the
// force density live on the same nodes. Cell counts need not be equal (the paper's grid is
// 64 x 32 x 32) and spacings may differ per axis.
//
// Memory layout of every field: x fastest, then y, then z:
//   linear index = i + nx * (j + ny * k).
// FFTW sees the array as row-major (nz, ny, nx), so its r2c halving is along x: the
// Fourier array holds (nx/2 + 1) x ny x nz complex values, again x fastest.

#include <Eigen/Core>

#include <array>
#include <cstdint>

namespace ib {

using Index = std::int64_t;

struct Grid {
  std::array<int, 3> n{};       // nodes per axis (nx, ny, nz), each >= 2
  std::array<double, 3> L{};    // box lengths (Lx, Ly, Lz) [m]

  // Throws std::invalid_argument unless every n >= 2 and every L > 0.
  Grid(std::array<double, 3> box, std::array<int, 3> nodes);
  Grid() = default;

  double h(int axis) const { return L[axis] / n[axis]; }
  Eigen::Vector3d spacing() const { return {h(0), h(1), h(2)}; }
  double cell_volume() const { return h(0) * h(1) * h(2); }  // hx hy hz [m^3]
  Index size() const { return Index(n[0]) * n[1] * n[2]; }
  Index index(int i, int j, int k) const { return i + Index(n[0]) * (j + Index(n[1]) * k); }
  Eigen::Vector3d node(int i, int j, int k) const { return {i * h(0), j * h(1), k * h(2)}; }

  // Number of complex values of the r2c transform: (nx/2+1) ny nz.
  Index spectral_size() const { return Index(n[0] / 2 + 1) * n[1] * n[2]; }

  friend bool operator==(const Grid&, const Grid&) = default;
};

}  // namespace ib
