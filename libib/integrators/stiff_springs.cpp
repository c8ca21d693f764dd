#include "integrators/stiff_springs.hpp"

#include "coupling/delta_weights.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace ib {

namespace {

using Triplet = Eigen::Triplet<double>;

// Adds the 3x3 block b at block (i, j).
void add_block(Index i, Index j, const Eigen::Matrix3d& b, std::vector<Triplet>& t) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      t.emplace_back(int(3 * i + r), int(3 * j + c), b(r, c));
}

// The positive part of a linear spring's stiffness block dF_i/dX_j (spring_kernel.hpp):
// s [max(0, 1 - L/|d|) I + (L/|d|) d d^T / |d|^2]. The geometric term of a compressed
// spring is negative; left out, the tangent is positive semidefinite and the solve is
// well posed at any dt.
Eigen::Matrix3d positive_spring_block(const Eigen::Vector3d& d, double s, double L) {
  const double len = d.norm();
  if (len == 0.0) return s * Eigen::Matrix3d::Identity();
  const double r = L / len;
  return s * (std::max(0.0, 1.0 - r) * Eigen::Matrix3d::Identity() + (r / (len * len)) * (d * d.transpose()));
}

// (J S)_pq without the 1/(hx hy hz): the product over the axes of sum_a,b phi_p(a) phi_q(b)
// over the nodes a, b that coincide (indices are wrapped, so periodic images count).
double kernel_overlap(const DeltaWeights& w, Index p, Index q) {
  const int S = w.support;
  double prod = 1.0;
  for (int d = 0; d < 3; ++d) {
    const std::size_t bp = std::size_t(3 * S * p + d * S), bq = std::size_t(3 * S * q + d * S);
    double sum = 0.0;
    for (int a = 0; a < S; ++a)
      for (int b = 0; b < S; ++b)
        if (w.idx[bp + std::size_t(a)] == w.idx[bq + std::size_t(b)]) sum += w.w[bp + std::size_t(a)] * w.w[bq + std::size_t(b)];
    if (sum == 0.0) return 0.0;
    prod *= sum;
  }
  return prod;
}

}  // namespace

Eigen::SparseMatrix<double> kernel_overlap_matrix(const Grid& grid, const DeltaWeights& w) {
  const Index n = w.num_points;
  const double inv_volume = 1.0 / grid.cell_volume();
  std::vector<Triplet> t;
  for (Index a = 0; a < n; ++a)
    for (Index b = a; b < n; ++b) {
      const double o = kernel_overlap(w, a, b);
      if (o == 0.0) continue;
      t.emplace_back(int(a), int(b), o * inv_volume);
      if (b != a) t.emplace_back(int(b), int(a), o * inv_volume);
    }
  Eigen::SparseMatrix<double> overlap(static_cast<int>(n), static_cast<int>(n));
  overlap.setFromTriplets(t.begin(), t.end());
  return overlap;
}

struct StiffSpringStep::Impl {
  StiffSprings springs;
  std::vector<Index> points;  // global ids of the stiff points (moving ones), increasing
  std::vector<Index> local;   // global id -> position in points, or -1
  Eigen::Matrix3Xd X_s;
  DeltaWeights w;
  std::vector<Triplet> k_triplets, b_triplets;
  Eigen::SparseMatrix<double> K, B, A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::VectorXd rhs, G, row_sum;
  std::vector<double> node_sum;  // a grid-sized scratch for the row sums, zero between calls

  // r_p = sum_q (J S)_pq over the stiff points: the kernel weights of every stiff point
  // summed on the nodes, read back at each point (only the touched nodes are used and
  // cleared again, so the grid is never swept).
  void row_sums(const Grid& grid) {
    const int S = w.support;
    const Index n = w.num_points;
    node_sum.resize(std::size_t(grid.size()), 0.0);
    const auto for_each_node = [&](Index p, auto&& visit) {
      const std::size_t b = std::size_t(3 * S * p);
      for (int c = 0; c < S; ++c)
        for (int bb = 0; bb < S; ++bb)
          for (int a = 0; a < S; ++a)
            visit(std::size_t(w.idx[b + std::size_t(a)] + w.idx[b + std::size_t(S + bb)] + w.idx[b + std::size_t(2 * S + c)]),
                  w.w[b + std::size_t(a)] * w.w[b + std::size_t(S + bb)] * w.w[b + std::size_t(2 * S + c)]);
    };
    for (Index p = 0; p < n; ++p) for_each_node(p, [&](std::size_t node, double phi) { node_sum[node] += phi; });
    row_sum.resize(n);
    const double inv_volume = 1.0 / grid.cell_volume();
    for (Index p = 0; p < n; ++p) {
      double r = 0.0;
      for_each_node(p, [&](std::size_t node, double phi) { r += phi * node_sum[node]; });
      row_sum[p] = r * inv_volume;
    }
    for (Index p = 0; p < n; ++p) for_each_node(p, [&](std::size_t node, double) { node_sum[node] = 0.0; });
  }

  Index local_of(Index p) const { return local[std::size_t(p)]; }
};

StiffSpringStep::StiffSpringStep(const StiffSprings& springs, const std::vector<char>& fixed)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.springs = springs;
  const Index n = Index(fixed.size());
  m.local.assign(fixed.size(), -1);
  const auto mark = [&](Index p) {
    if (p < 0 || p >= n) throw std::invalid_argument(fmt::format("StiffSprings: point {} out of range [0, {})", p, n));
    if (!fixed[std::size_t(p)]) m.local[std::size_t(p)] = 0;
  };
  if (springs.segment_j.size() != springs.segment_i.size() || springs.segment_stiffness.size() != springs.segment_i.size() ||
      springs.segment_rest.size() != springs.segment_i.size() || springs.tether_stiffness.size() != springs.tether_point.size())
    throw std::invalid_argument("StiffSprings: arrays of different lengths");
  if (!(springs.theta >= 0.5 && springs.theta <= 1.0))
    throw std::invalid_argument(fmt::format("StiffSprings: theta must be in [0.5, 1], got {}", springs.theta));
  for (std::size_t k = 0; k < springs.segment_i.size(); ++k) {
    mark(springs.segment_i[k]);
    mark(springs.segment_j[k]);
  }
  for (Index p : springs.tether_point) mark(p);
  for (Index p = 0; p < n; ++p)
    if (m.local[std::size_t(p)] == 0) {
      m.local[std::size_t(p)] = Index(m.points.size());
      m.points.push_back(p);
    }
}

StiffSpringStep::~StiffSpringStep() = default;

const std::vector<Index>& StiffSpringStep::points() const { return impl_->points; }

void StiffSpringStep::apply(const Grid& grid, KernelType kernel, ThreadPool& pool, const Eigen::Matrix3Xd& X,
                            double dt, double density, Eigen::Matrix3Xd& F) {
  Impl& m = *impl_;
  const Index n = Index(m.points.size());
  if (n == 0) return;
  const double c = m.springs.theta * dt;

  // K: the stiff springs' tangent over the stiff points (3n x 3n).
  m.k_triplets.clear();
  for (std::size_t k = 0; k < m.springs.segment_i.size(); ++k) {
    const Index a = m.local_of(m.springs.segment_i[k]), b = m.local_of(m.springs.segment_j[k]);
    const Eigen::Matrix3d kb = positive_spring_block(X.col(m.springs.segment_j[k]) - X.col(m.springs.segment_i[k]),
                                                     m.springs.segment_stiffness[k], m.springs.segment_rest[k]);
    if (a >= 0) add_block(a, a, kb, m.k_triplets);
    if (b >= 0) add_block(b, b, kb, m.k_triplets);
    if (a >= 0 && b >= 0) {
      add_block(a, b, -kb, m.k_triplets);
      add_block(b, a, -kb, m.k_triplets);
    }
  }
  for (std::size_t k = 0; k < m.springs.tether_point.size(); ++k) {
    const Index a = m.local_of(m.springs.tether_point[k]);
    if (a >= 0) add_block(a, a, m.springs.tether_stiffness[k] * Eigen::Matrix3d::Identity(), m.k_triplets);
  }
  m.K.resize(int(3 * n), int(3 * n));
  m.K.setFromTriplets(m.k_triplets.begin(), m.k_triplets.end());

  m.X_s.resize(3, n);
  for (Index a = 0; a < n; ++a) m.X_s.col(a) = X.col(m.points[std::size_t(a)]);
  compute_weights(grid, kernel, m.X_s, pool, m.w);
  const double scale = dt / (2.0 * density);  // B = dt/(2 rho) J S
  m.rhs.resize(3 * n);
  for (Index a = 0; a < n; ++a) m.rhs.segment<3>(3 * a) = F.col(m.points[std::size_t(a)]);

  if (m.springs.model == StiffModel::row_sum) {
    // (I + c K R) G = F  <=>  (I + c R^{1/2} K R^{1/2}) y = R^{1/2} F,  G = R^{-1/2} y.
    m.row_sums(grid);
    Eigen::VectorXd root(3 * n);
    for (Index a = 0; a < n; ++a) root.segment<3>(3 * a).setConstant(std::sqrt(scale * m.row_sum[a]));
    root *= std::sqrt(c);
    m.A = root.asDiagonal() * m.K * root.asDiagonal();
    for (int i = 0; i < int(3 * n); ++i) m.A.coeffRef(i, i) += 1.0;
    m.A.makeCompressed();
    m.ldlt.compute(m.A);
    if (m.ldlt.info() != Eigen::Success)
      throw std::runtime_error("semi-implicit stiff springs: I + theta dt R^1/2 K R^1/2 is not positive definite");
    m.G = m.ldlt.solve(root.cwiseProduct(m.rhs));
    m.G.array() /= root.array();
  } else {
    // B = dt/(2 rho) J S over the stiff points, times I3; (I + c K B) G = F.
    const Eigen::SparseMatrix<double> overlap = kernel_overlap_matrix(grid, m.w);
    m.b_triplets.clear();
    for (int k = 0; k < overlap.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(overlap, k); it; ++it)
        for (int d = 0; d < 3; ++d) m.b_triplets.emplace_back(int(3 * it.row() + d), int(3 * it.col() + d), scale * it.value());
    m.B.resize(int(3 * n), int(3 * n));
    m.B.setFromTriplets(m.b_triplets.begin(), m.b_triplets.end());
    m.A = c * (m.K * m.B);
    for (int i = 0; i < int(3 * n); ++i) m.A.coeffRef(i, i) += 1.0;
    m.A.makeCompressed();
    m.lu.analyzePattern(m.A);
    m.lu.factorize(m.A);
    if (m.lu.info() != Eigen::Success)
      throw std::runtime_error("semi-implicit stiff springs: the system (I + theta dt K B) G = F is singular");
    m.G = m.lu.solve(m.rhs);
  }
  for (Index a = 0; a < n; ++a) F.col(m.points[std::size_t(a)]) = m.G.segment<3>(3 * a);
}

}  // namespace ib
