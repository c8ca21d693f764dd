#include "coupling/spread_interpolate.hpp"

#include "coupling/point_weights.hpp"
#include "kernels/delta_kernels.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <stdexcept>

namespace ib {

namespace {

// Most points' x-stencils do not wrap around the periodic seam: their `support` nodes along
// x are contiguous in memory, and each (y, z) row of the stencil becomes one fixed-size
// Eigen array operation, which Eigen vectorises explicitly (GCC does not SLP-vectorise the
// scalar loop). The test for contiguity is made once per point and selects one of two
// instantiations (a test inside the row loop, or std::array accumulators, cost 2x:
// docs/benchmarks.md). Wrapped points take the indexed scalar path.
template <int S>
using Row = Eigen::Array<double, S, 1>;

template <int S>
bool contiguous_x(const std::int32_t* idx) {
  return idx[S - 1] == idx[0] + (S - 1);
}

// out[m] = sum_{a,b,c} w_x[a] w_y[b] w_z[c] q_m(node(a, b, c)), summed as
// sum_a w_x[a] (sum_{b,c} w_y[b] w_z[c] q_m(a, b, c)).
template <int S, int NC, bool Contiguous>
void interpolate_point(const double* w, const std::int32_t* idx, const std::array<const double*, NC>& q,
                       double* out) {
  Row<S> acc[NC];
  for (int m = 0; m < NC; ++m) acc[m].setZero();
  for (int c = 0; c < S; ++c) {
    const double wz = w[2 * S + c];
    const std::int32_t oz = idx[2 * S + c] + (Contiguous ? idx[0] : 0);
    for (int b = 0; b < S; ++b) {
      const double wyz = w[S + b] * wz;
      const std::int32_t off = idx[S + b] + oz;
      for (int m = 0; m < NC; ++m) {
        if constexpr (Contiguous) {
          acc[m] += wyz * Eigen::Map<const Row<S>>(q[std::size_t(m)] + off);
        } else {
          for (int a = 0; a < S; ++a) acc[m][a] += wyz * q[std::size_t(m)][off + idx[a]];
        }
      }
    }
  }
  const Eigen::Map<const Row<S>> wx(w);
  for (int m = 0; m < NC; ++m) out[m] = (wx * acc[m]).sum();
}

// interpolate_point with the instantiation the point's x-stencil needs.
template <int S, int NC>
void interpolate_one(const double* w, const std::int32_t* idx, const std::array<const double*, NC>& q, double* out) {
  if (contiguous_x<S>(idx)) interpolate_point<S, NC, true>(w, idx, q, out);
  else interpolate_point<S, NC, false>(w, idx, q, out);
}

// f_m(node(a, b, c)) += w_x[a] w_y[b] w_z[c] F_m: the adjoint of interpolate_point.
template <int S, bool Contiguous>
void spread_point(const double* w, const std::int32_t* idx, const double (&F)[3],
                  const std::array<double*, 3>& f) {
  const Eigen::Map<const Row<S>> wx(w);
  const Row<S> g[3] = {F[0] * wx, F[1] * wx, F[2] * wx};  // x-weights times the force
  for (int c = 0; c < S; ++c) {
    const double wz = w[2 * S + c];
    const std::int32_t oz = idx[2 * S + c] + (Contiguous ? idx[0] : 0);
    for (int b = 0; b < S; ++b) {
      const double wyz = w[S + b] * wz;
      const std::int32_t off = idx[S + b] + oz;
      for (int m = 0; m < 3; ++m) {
        if constexpr (Contiguous) {
          Eigen::Map<Row<S>>(f[std::size_t(m)] + off) += wyz * g[m];
        } else {
          for (int a = 0; a < S; ++a) f[std::size_t(m)][off + idx[a]] += wyz * g[m][a];
        }
      }
    }
  }
}

// Interpolation at the points [begin, end): out is NC x #points, or with Mean (q holds two
// fields of NC/2 components each) NC/2 x #points of the mean of the two fields, and then,
// when out_second is not null, the second field alone into it (NC/2 x #points).
template <class Kernel, int NC, bool Mean = false>
void interpolate_points(const DeltaWeights& W, const std::array<const double*, NC>& q,
                        Index begin, Index end, double* out, double* out_second = nullptr) {
  constexpr int S = Kernel::support;
  constexpr int NO = Mean ? NC / 2 : NC;
  for (Index p = begin; p < end; ++p) {
    const double* w = W.w.data() + 3 * S * p;
    const std::int32_t* idx = W.idx.data() + 3 * S * p;
    double value[NC];
    interpolate_one<S, NC>(w, idx, q, value);
    for (int m = 0; m < NO; ++m) out[NO * p + m] = Mean ? 0.5 * (value[m] + value[m + NO]) : value[m];
    if constexpr (Mean)
      if (out_second)
        for (int m = 0; m < NO; ++m) out_second[NO * p + m] = value[m + NO];
  }
}

// Spreading of the points order[q] (or q when order is null), q in [begin, end), with the
// forces F (3 x #points) times scale (the caller's factor / (hx hy hz)).
template <class Kernel>
void spread_points(const DeltaWeights& W, const double* F, const std::int32_t* order, Index begin,
                   Index end, double scale, const std::array<double*, 3>& f) {
  constexpr int S = Kernel::support;
  for (Index q = begin; q < end; ++q) {
    const Index p = order ? order[q] : q;
    const double* w = W.w.data() + 3 * S * p;
    const std::int32_t* idx = W.idx.data() + 3 * S * p;
    const double Fp[3] = {scale * F[3 * p], scale * F[3 * p + 1], scale * F[3 * p + 2]};
    if (contiguous_x<S>(idx)) spread_point<S, true>(w, idx, Fp, f);
    else spread_point<S, false>(w, idx, Fp, f);
  }
}

template <class Kernel, int NC, bool Mean = false>
void interpolate_all(const DeltaWeights& W, const std::array<const double*, NC>& q,
                     ThreadPool& pool, double* out, double* out_second = nullptr) {
  pool.parallel_for(W.num_points, [&](Index begin, Index end, int) {
    interpolate_points<Kernel, NC, Mean>(W, q, begin, end, out, out_second);
  });
}

// Interpolation at the points X with the weights made for a block of points at a time in
// a small buffer that stays in L1 and used at once: what a DeltaWeights would store (3 S
// weights and offsets per point) never goes out to memory. Blocks rather than one point at
// a time: with the weights of each point made just before its loads, the loads wait for
// the kernel arithmetic and the step is slower than the two passes (42 vs 33 ns per point,
// docs/benchmarks.md).
template <class Kernel, int NC>
void interpolate_at_all(const Grid& grid, const Eigen::Matrix3Xd& X, const std::array<const double*, NC>& q,
                        ThreadPool& pool, double* out) {
  constexpr int S = Kernel::support;
  constexpr Index block = 64;
  const detail::AxisMap axes(grid);
  std::atomic<bool> finite{true};
  pool.parallel_for(X.cols(), [&](Index begin, Index end, int) {
    double w[block * 3 * S];
    std::int32_t idx[block * 3 * S];
    for (Index b0 = begin; b0 < end; b0 += block) {
      const Index n = std::min(block, end - b0);
      bool ok = true;
      for (Index p = 0; p < n; ++p)
        ok &= detail::point_weights<Kernel>(axes, X.col(b0 + p).data(), w + 3 * S * p, idx + 3 * S * p);
      if (!ok) {
        finite.store(false, std::memory_order_relaxed);
        continue;
      }
      for (Index p = 0; p < n; ++p) interpolate_one<S, NC>(w + 3 * S * p, idx + 3 * S * p, q, out + NC * (b0 + p));
    }
  });
  if (!finite.load())
    throw std::runtime_error("interpolate_at: a point position is not finite (or absurdly far away)");
}

template <class Kernel>
void spread_all(const DeltaWeights& W, const double* F, const Grid& grid, ThreadPool& pool,
                VectorField& f, std::vector<VectorField>& scratch, double factor) {
  const double scale = factor / grid.cell_volume();
  const std::array<double*, 3> out{f[0].data(), f[1].data(), f[2].data()};
  const Index N = W.num_points;
  if (pool.size() == 1 || N == 0) {
    spread_points<Kernel>(W, F, nullptr, 0, N, scale, out);
  } else if (W.strategy == SpreadStrategy::colouring) {
    const int slabs = int(W.slab_begin.size()) - 1;
    if (slabs < 2) {
      spread_points<Kernel>(W, F, nullptr, 0, N, scale, out);
      return;
    }
    for (int colour = 0; colour < 2; ++colour) {
      pool.run_tasks(slabs / 2, [&](int task) {
        const int s = 2 * task + colour;
        spread_points<Kernel>(W, F, W.order.data(), W.slab_begin[std::size_t(s)],
                              W.slab_begin[std::size_t(s) + 1], scale, out);
      });
    }
  } else {  // per-thread buffers, then a parallel sum over the nodes
    const int T = pool.size();
    scratch.resize(std::size_t(T - 1));
    pool.parallel_for(N, [&](Index begin, Index end, int chunk) {
      std::array<double*, 3> target = out;
      if (chunk > 0) {
        VectorField& buffer = scratch[std::size_t(chunk - 1)];
        if (buffer.size() != grid.size()) buffer = VectorField(grid);
        else buffer.fill(0.0);
        target = {buffer[0].data(), buffer[1].data(), buffer[2].data()};
      }
      spread_points<Kernel>(W, F, nullptr, begin, end, scale, target);
    });
    pool.parallel_for(grid.size(), [&](Index begin, Index end, int) {
      for (int d = 0; d < 3; ++d)
        for (int t = 0; t < T - 1; ++t) {
          const double* s = scratch[std::size_t(t)][d].data();
          double* o = out[std::size_t(d)];
          for (Index c = begin; c < end; ++c) o[c] += s[c];
        }
    });
  }
}

}  // namespace

void interpolate(const DeltaWeights& weights, const VectorField& u, ThreadPool& pool,
                 Eigen::Matrix3Xd& U) {
  U.resize(3, weights.num_points);
  with_kernel(weights.kernel, [&](auto k) {
    interpolate_all<decltype(k), 3>(weights, {u[0].data(), u[1].data(), u[2].data()}, pool, U.data());
  });
}

void interpolate_mean(const DeltaWeights& weights, const VectorField& a, const VectorField& b,
                      ThreadPool& pool, Eigen::Matrix3Xd& U, Eigen::Matrix3Xd* Ub) {
  U.resize(3, weights.num_points);
  if (Ub) Ub->resize(3, weights.num_points);
  with_kernel(weights.kernel, [&](auto k) {
    interpolate_all<decltype(k), 6, true>(
        weights, {a[0].data(), a[1].data(), a[2].data(), b[0].data(), b[1].data(), b[2].data()}, pool,
        U.data(), Ub ? Ub->data() : nullptr);
  });
}

void interpolate(const DeltaWeights& weights, const ScalarField& q, ThreadPool& pool,
                 Eigen::VectorXd& s) {
  s.resize(weights.num_points);
  with_kernel(weights.kernel, [&](auto k) {
    interpolate_all<decltype(k), 1>(weights, {q.data()}, pool, s.data());
  });
}

void interpolate_at(const Grid& grid, KernelType kernel, const Eigen::Matrix3Xd& X, const VectorField& u,
                    ThreadPool& pool, Eigen::Matrix3Xd& U) {
  detail::check_kernel_fits(grid, kernel, "interpolate_at");
  U.resize(3, X.cols());
  with_kernel(kernel, [&](auto k) {
    interpolate_at_all<decltype(k), 3>(grid, X, {u[0].data(), u[1].data(), u[2].data()}, pool, U.data());
  });
}

void interpolate_at(const Grid& grid, KernelType kernel, const Eigen::Matrix3Xd& X, const ScalarField& q,
                    ThreadPool& pool, Eigen::VectorXd& s) {
  detail::check_kernel_fits(grid, kernel, "interpolate_at");
  s.resize(X.cols());
  with_kernel(kernel, [&](auto k) {
    interpolate_at_all<decltype(k), 1>(grid, X, {q.data()}, pool, s.data());
  });
}

void spread(const DeltaWeights& weights, const Eigen::Matrix3Xd& F, const Grid& grid,
            ThreadPool& pool, VectorField& f, std::vector<VectorField>& scratch, double scale) {
  if (F.cols() != weights.num_points || f.size() != grid.size())
    throw std::invalid_argument("spread: F has a column per point and f the grid's size");
  with_kernel(weights.kernel, [&](auto k) {
    spread_all<decltype(k)>(weights, F.data(), grid, pool, f, scratch, scale);
  });
}

}  // namespace ib
