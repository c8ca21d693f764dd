#include "coupling/spread_interpolate.hpp"

#include "kernels/delta_kernels.hpp"

#include <array>
#include <stdexcept>

namespace ib {

namespace {

// out[NC p + c] = sum_{a,b,c} w_x[a] w_y[b] w_z[c] q_c(node) for the points [begin, end).
// The inner loop runs along x over `support` nodes (contiguous unless wrapped).
template <class Kernel, int NC>
void interpolate_points(const DeltaWeights& W, const std::array<const double*, NC>& q,
                        Index begin, Index end, double* out) {
  constexpr int S = Kernel::support;
  for (Index p = begin; p < end; ++p) {
    const double* w = W.w.data() + 3 * S * p;
    const std::int32_t* idx = W.idx.data() + 3 * S * p;
    std::array<double, NC> acc{};
    for (int c = 0; c < S; ++c) {
      for (int b = 0; b < S; ++b) {
        const double wyz = w[S + b] * w[2 * S + c];
        const std::int32_t off = idx[S + b] + idx[2 * S + c];
        std::array<double, NC> line{};
        for (int a = 0; a < S; ++a)
          for (int m = 0; m < NC; ++m) line[std::size_t(m)] += w[a] * q[std::size_t(m)][off + idx[a]];
        for (int m = 0; m < NC; ++m) acc[std::size_t(m)] += wyz * line[std::size_t(m)];
      }
    }
    for (int m = 0; m < NC; ++m) out[NC * p + m] = acc[std::size_t(m)];
  }
}

// f_c(node) += scale w_x[a] w_y[b] w_z[c] F_c for the points order[q] (or q when order is
// null), q in [begin, end). The adjoint of interpolate_points with scale = 1 / (hx hy hz).
template <class Kernel>
void spread_points(const DeltaWeights& W, const double* F, const std::int32_t* order, Index begin,
                   Index end, double scale, const std::array<double*, 3>& f) {
  constexpr int S = Kernel::support;
  for (Index q = begin; q < end; ++q) {
    const Index p = order ? order[q] : q;
    const double* w = W.w.data() + 3 * S * p;
    const std::int32_t* idx = W.idx.data() + 3 * S * p;
    const double Fx = scale * F[3 * p], Fy = scale * F[3 * p + 1], Fz = scale * F[3 * p + 2];
    for (int c = 0; c < S; ++c) {
      for (int b = 0; b < S; ++b) {
        const double wyz = w[S + b] * w[2 * S + c];
        const std::int32_t off = idx[S + b] + idx[2 * S + c];
        const double gx = wyz * Fx, gy = wyz * Fy, gz = wyz * Fz;
        for (int a = 0; a < S; ++a) {
          const std::int32_t node = off + idx[a];
          f[0][node] += w[a] * gx;
          f[1][node] += w[a] * gy;
          f[2][node] += w[a] * gz;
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
