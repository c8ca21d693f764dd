#include "coupling/spread_interpolate.hpp"

#include "kernels/delta_kernels.hpp"

#include <array>
#include <stdexcept>

namespace ib {

namespace {

// Most points' x-stencils do not wrap around the periodic seam: their `support` nodes along
// x are contiguous in memory, and the x-loop becomes a fixed-length contiguous loop that the
// compiler unrolls and vectorises (bench_coupling measures the difference).
template <int S>
bool contiguous_x(const std::int32_t* idx) {
  return idx[S - 1] == idx[0] + (S - 1);
}

// out[NC p + m] = sum_{a,b,c} w_x[a] w_y[b] w_z[c] q_m(node) for the points [begin, end).
template <class Kernel, int NC>
void interpolate_points(const DeltaWeights& W, const std::array<const double*, NC>& q,
                        Index begin, Index end, double* out) {
  constexpr int S = Kernel::support;
  for (Index p = begin; p < end; ++p) {
    const double* w = W.w.data() + 3 * S * p;
    const std::int32_t* idx = W.idx.data() + 3 * S * p;
    const bool contiguous = contiguous_x<S>(idx);
    std::array<double, NC> acc{};
    for (int c = 0; c < S; ++c) {
      for (int b = 0; b < S; ++b) {
        const double wyz = w[S + b] * w[2 * S + c];
        const std::int32_t off = idx[S + b] + idx[2 * S + c];
        std::array<double, NC> line{};
        if (contiguous) {
          for (int m = 0; m < NC; ++m) {
            const double* row = q[std::size_t(m)] + off + idx[0];
            for (int a = 0; a < S; ++a) line[std::size_t(m)] += w[a] * row[a];
          }
        } else {
          for (int m = 0; m < NC; ++m)
            for (int a = 0; a < S; ++a) line[std::size_t(m)] += w[a] * q[std::size_t(m)][off + idx[a]];
        }
        for (int m = 0; m < NC; ++m) acc[std::size_t(m)] += wyz * line[std::size_t(m)];
      }
    }
    for (int m = 0; m < NC; ++m) out[NC * p + m] = acc[std::size_t(m)];
  }
}

// f_m(node) += scale w_x[a] w_y[b] w_z[c] F_m for the points order[q] (or q when order is
// null), q in [begin, end): the adjoint of interpolate_points (scale = 1 / (hx hy hz)).
template <class Kernel>
void spread_points(const DeltaWeights& W, const double* F, const std::int32_t* order, Index begin,
                   Index end, double scale, const std::array<double*, 3>& f) {
  constexpr int S = Kernel::support;
  double* __restrict f0 = f[0];
  double* __restrict f1 = f[1];
  double* __restrict f2 = f[2];
  for (Index q = begin; q < end; ++q) {
    const Index p = order ? order[q] : q;
    const double* w = W.w.data() + 3 * S * p;
    const std::int32_t* idx = W.idx.data() + 3 * S * p;
    // x-weights times the force, per component
    double gx[S], gy[S], gz[S];
    for (int a = 0; a < S; ++a) {
      gx[a] = scale * F[3 * p] * w[a];
      gy[a] = scale * F[3 * p + 1] * w[a];
      gz[a] = scale * F[3 * p + 2] * w[a];
    }
    const bool contiguous = contiguous_x<S>(idx);
    for (int c = 0; c < S; ++c) {
      for (int b = 0; b < S; ++b) {
        const double wyz = w[S + b] * w[2 * S + c];
        const std::int32_t off = idx[S + b] + idx[2 * S + c];
        if (contiguous) {
          double* __restrict r0 = f0 + off + idx[0];
          double* __restrict r1 = f1 + off + idx[0];
          double* __restrict r2 = f2 + off + idx[0];
          for (int a = 0; a < S; ++a) {
            r0[a] += wyz * gx[a];
            r1[a] += wyz * gy[a];
            r2[a] += wyz * gz[a];
          }
        } else {
          for (int a = 0; a < S; ++a) {
            const std::int32_t node = off + idx[a];
            f0[node] += wyz * gx[a];
            f1[node] += wyz * gy[a];
            f2[node] += wyz * gz[a];
          }
        }
      }
    }
  }
}

template <class Kernel, int NC>
void interpolate_all(const DeltaWeights& W, const std::array<const double*, NC>& q,
                     ThreadPool& pool, double* out) {
  pool.parallel_for(W.num_points, [&](Index begin, Index end, int) {
    interpolate_points<Kernel, NC>(W, q, begin, end, out);
  });
}

template <class Kernel>
void spread_all(const DeltaWeights& W, const double* F, const Grid& grid, ThreadPool& pool,
                VectorField& f, std::vector<VectorField>& scratch) {
  const double scale = 1.0 / grid.cell_volume();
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

void interpolate(const DeltaWeights& weights, const ScalarField& q, ThreadPool& pool,
                 Eigen::VectorXd& s) {
  s.resize(weights.num_points);
  with_kernel(weights.kernel, [&](auto k) {
    interpolate_all<decltype(k), 1>(weights, {q.data()}, pool, s.data());
  });
}

void spread(const DeltaWeights& weights, const Eigen::Matrix3Xd& F, const Grid& grid,
            ThreadPool& pool, VectorField& f, std::vector<VectorField>& scratch) {
  if (F.cols() != weights.num_points || f.size() != grid.size())
    throw std::invalid_argument("spread: F has a column per point and f the grid's size");
  with_kernel(weights.kernel, [&](auto k) {
    spread_all<decltype(k)>(weights, F.data(), grid, pool, f, scratch);
  });
}

}  // namespace ib
