#include "forces/point_hash.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace ib {

void PointHash::build(const Eigen::Matrix3Xd& X, std::span<const std::int64_t> points, double h) {
  h_ = h;
  points_.assign(points.begin(), points.end());
  const std::size_t n = points_.size();
  const std::size_t table = std::bit_ceil(std::max<std::size_t>(2 * n, 16));
  start_.assign(table + 1, 0);
  cell_.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    cell_[a] = cell_of(X.col(points_[a]));
    ++start_[bucket_of(cell_[a]) + 1];
  }
  for (std::size_t b = 0; b < table; ++b) start_[b + 1] += start_[b];
  order_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t a = 0; a < n; ++a) order_[fill[bucket_of(cell_[a])]++] = static_cast<std::uint32_t>(a);
}

}  // namespace ib
