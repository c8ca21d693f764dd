#pragma once
// Precomputed delta-kernel weights of a set of Lagrangian points: the tensor-product
// factors phi((x_d - X_d)/h_d) and the (periodically wrapped) node offsets per axis, i.e.
// for the 4-point kernel 12 weights and 12 indices per point. Spreading and interpolation
// then cost support^3 multiply-adds per point and no kernel evaluation.
//
// Points that do not move (e.g. fixed walls) keep one DeltaWeights for the whole run:
// compute it once and pass it to spread() / interpolate() every step.

#include "grid/grid.hpp"
#include "grid/thread_pool.hpp"
#include "kernels/kernel_type.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace ib {

// How a multithreaded spread avoids write races (docs/numerics.md has the measurement):
//   colouring: points are binned by z-slab (slabs >= support-1 nodes thick, an even number
//              of them); even slabs are spread concurrently, then odd slabs.
//   buffers:   each thread spreads its share of the points into its own grid, then the
//              grids are summed.
enum class SpreadStrategy { colouring, buffers };

struct DeltaWeights {
  KernelType kernel = KernelType::ib4;
  int support = 4;
  Index num_points = 0;
  // Per point p, 3*support entries starting at 3*support*p: phi along x (support values),
  // then y, then z. The 3-D weight of node (a, b, c) is w[a] * w[S+b] * w[2S+c].
  std::vector<double> w;
  // Matching node offsets: i (x), j*nx (y), k*nx*ny (z), so that the node's linear index is
  // idx[a] + idx[S+b] + idx[2S+c].
  std::vector<std::int32_t> idx;

  // Spreading schedule for SpreadStrategy::colouring with more than one thread: the points
  // of slab s are order[slab_begin[s] .. slab_begin[s+1]) (fibre order kept inside a slab).
  // Empty when spreading is serial or uses buffers.
  std::vector<std::int32_t> order;
  std::vector<Index> slab_begin;
  SpreadStrategy strategy = SpreadStrategy::colouring;
};

// Weights of the points X (3 x #points, [m], anywhere: positions are wrapped into the box)
// for the given kernel. The colouring schedule is built only when pool.size() > 1. Weights
// that are only interpolated with once need not be stored at all: interpolate_at in
// spread_interpolate.hpp (what the integrator does at X^n).
void compute_weights(const Grid& grid, KernelType kernel, const Eigen::Matrix3Xd& X,
                     ThreadPool& pool, DeltaWeights& weights,
                     SpreadStrategy strategy = SpreadStrategy::colouring);

}  // namespace ib
