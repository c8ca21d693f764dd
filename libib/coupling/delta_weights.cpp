#include "coupling/delta_weights.hpp"

#include "kernels/delta_kernels.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

namespace ib {

namespace {

// Kernel weights phi(s - node) and wrapped node offsets of every point, per axis.
template <class Kernel>
void compute_point_weights(const Grid& grid, const Eigen::Matrix3Xd& X, ThreadPool& pool,
                           DeltaWeights& W) {
  constexpr int S = Kernel::support;
  constexpr int offset = kernel_offset<Kernel>();
  const Index N = X.cols();
  W.w.resize(std::size_t(3 * S * N));
  W.idx.resize(std::size_t(3 * S * N));
  const double inv_h[3] = {1.0 / grid.h(0), 1.0 / grid.h(1), 1.0 / grid.h(2)};
  const std::int32_t stride[3] = {1, grid.n[0], grid.n[0] * grid.n[1]};
  std::atomic<bool> finite{true};
  pool.parallel_for(N, [&](Index begin, Index end, int) {
    for (Index p = begin; p < end; ++p) {
      double* w = W.w.data() + 3 * S * p;
      std::int32_t* idx = W.idx.data() + 3 * S * p;
      for (int d = 0; d < 3; ++d) {
        const double s = X(d, p) * inv_h[d];  // position in grid units
        if (!(std::abs(s) < 1.0e9)) {  // also catches NaN
          finite.store(false, std::memory_order_relaxed);
          continue;
        }
        const int first = Kernel::first_node(s);
        Kernel::weights(s - first - offset, w + S * d);
        const int n = grid.n[std::size_t(d)];
        int i = first;  // wrapped into [0, n); the division only for points outside the box
        if (i < 0 || i >= n) {
          i %= n;
          if (i < 0) i += n;
        }
        for (int a = 0; a < S; ++a, i = (i + 1 == n) ? 0 : i + 1) idx[S * d + a] = i * stride[d];
      }
    }
  });
  if (!finite.load())
    throw std::runtime_error("compute_weights: a point position is not finite (or absurdly far away)");
}

// Bins the points into an even number of z-slabs, each at least support-1 nodes thick,
// so that the points of two even (or two odd) slabs never touch the same node.
void build_colouring(const Grid& grid, int S, Index N, DeltaWeights& W) {
  const int nz = grid.n[2];
  const int slabs = 2 * (nz / (2 * (S - 1)));
  W.order.clear();
  W.slab_begin.clear();
  if (slabs < 2) return;  // too few z nodes to colour: spread() goes serial
  std::vector<int> slab_of(static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k) slab_of[std::size_t(k)] = int(Index(k) * slabs / nz);
  const Index stride_z = Index(grid.n[0]) * grid.n[1];
  std::vector<int> slab(static_cast<std::size_t>(N));
  std::vector<Index> count(std::size_t(slabs) + 1, 0);
  for (Index p = 0; p < N; ++p) {
    const int k = int(W.idx[std::size_t(3 * S * p + 2 * S)] / stride_z);  // first z node
    slab[std::size_t(p)] = slab_of[std::size_t(k)];
    ++count[std::size_t(slab[std::size_t(p)]) + 1];
  }
  W.slab_begin.assign(std::size_t(slabs) + 1, 0);
  for (int s = 0; s < slabs; ++s) W.slab_begin[std::size_t(s) + 1] = W.slab_begin[std::size_t(s)] + count[std::size_t(s) + 1];
  std::vector<Index> fill(W.slab_begin.begin(), W.slab_begin.end() - 1);
  W.order.resize(std::size_t(N));
  for (Index p = 0; p < N; ++p) W.order[std::size_t(fill[std::size_t(slab[std::size_t(p)])]++)] = std::int32_t(p);
}

}  // namespace

void compute_weights(const Grid& grid, KernelType kernel, const Eigen::Matrix3Xd& X,
                     ThreadPool& pool, DeltaWeights& weights, SpreadStrategy strategy, bool for_spreading) {
  if (X.cols() > Index(INT32_MAX)) throw std::invalid_argument("compute_weights: too many points");
  const int S = kernel_support(kernel);
  for (int d = 0; d < 3; ++d)
    if (grid.n[std::size_t(d)] < S)
      throw std::invalid_argument(fmt::format(
          "compute_weights: the {} kernel needs >= {} nodes per axis, axis {} has {}",
          to_string(kernel), S, d, grid.n[std::size_t(d)]));
  weights.kernel = kernel;
  weights.support = S;
  weights.num_points = X.cols();
  weights.strategy = strategy;
  with_kernel(kernel, [&](auto k) {
    compute_point_weights<decltype(k)>(grid, X, pool, weights);
  });
  if (pool.size() > 1 && strategy == SpreadStrategy::colouring && for_spreading) {
    build_colouring(grid, S, X.cols(), weights);
  } else {
    weights.order.clear();
    weights.slab_begin.clear();
  }
}

}  // namespace ib
