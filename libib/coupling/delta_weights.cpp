#include "coupling/delta_weights.hpp"

#include "coupling/point_weights.hpp"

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
  const Index N = X.cols();
  W.w.resize(std::size_t(3 * S * N));
  W.idx.resize(std::size_t(3 * S * N));
  const detail::AxisMap axes(grid);
  std::atomic<bool> finite{true};
  pool.parallel_for(N, [&](Index begin, Index end, int) {
    for (Index p = begin; p < end; ++p)
      if (!detail::point_weights<Kernel>(axes, X.col(p).data(), W.w.data() + 3 * S * p,
                                         W.idx.data() + 3 * S * p))
        finite.store(false, std::memory_order_relaxed);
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

void detail::check_kernel_fits(const Grid& grid, KernelType kernel, const char* who) {
  const int S = kernel_support(kernel);
  for (int d = 0; d < 3; ++d)
    if (grid.n[std::size_t(d)] < S)
      throw std::invalid_argument(fmt::format("{}: the {} kernel needs >= {} nodes per axis, axis {} has {}",
                                              who, to_string(kernel), S, d, grid.n[std::size_t(d)]));
}

void compute_weights(const Grid& grid, KernelType kernel, const Eigen::Matrix3Xd& X,
                     ThreadPool& pool, DeltaWeights& weights, SpreadStrategy strategy) {
  if (X.cols() > Index(INT32_MAX)) throw std::invalid_argument("compute_weights: too many points");
  const int S = kernel_support(kernel);
  detail::check_kernel_fits(grid, kernel, "compute_weights");
  weights.kernel = kernel;
  weights.support = S;
  weights.num_points = X.cols();
  weights.strategy = strategy;
  with_kernel(kernel, [&](auto k) {
    compute_point_weights<decltype(k)>(grid, X, pool, weights);
  });
  if (pool.size() > 1 && strategy == SpreadStrategy::colouring) {
    build_colouring(grid, S, X.cols(), weights);
  } else {
    weights.order.clear();
    weights.slab_begin.clear();
  }
}

}  // namespace ib
