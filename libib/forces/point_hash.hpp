#pragma once
// A uniform-grid spatial hash of points for neighbour search within a distance h: cells of
// size h hashed into a table of buckets (counting sort, no allocation per point), so each
// query visits the 27 cells around a point. Rebuilt whenever the points move.

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace ib {

class PointHash {
 public:
  // Hashes the columns `points` of X with cell size h > 0.
  void build(const Eigen::Matrix3Xd& X, std::span<const std::int64_t> points, double h);

  // Calls visit(a, b) once for every pair of list positions a < b (into `points`) whose
  // points are closer than h.
  template <class Visit>
  void for_each_pair(const Eigen::Matrix3Xd& X, Visit&& visit) const;

  // Calls visit(b) for every list position b whose point is closer than h to x (a point of
  // another set: the query side of a search between two sets).
  template <class Visit>
  void for_each_near(const Eigen::Matrix3Xd& X, const Eigen::Vector3d& x, Visit&& visit) const;

 private:
  std::size_t bucket_of(const std::array<std::int64_t, 3>& c) const;
  std::array<std::int64_t, 3> cell_of(const Eigen::Vector3d& x) const {
    return {static_cast<std::int64_t>(std::floor(x.x() / h_)), static_cast<std::int64_t>(std::floor(x.y() / h_)),
            static_cast<std::int64_t>(std::floor(x.z() / h_))};
  }

  double h_ = 1.0;
  std::vector<std::int64_t> points_;
  std::vector<std::array<std::int64_t, 3>> cell_;  // cell of each list position
  std::vector<std::uint32_t> start_;               // bucket b holds order_[start_[b] .. start_[b+1])
  std::vector<std::uint32_t> order_;
};

inline std::size_t PointHash::bucket_of(const std::array<std::int64_t, 3>& c) const {
  const auto h = static_cast<std::uint64_t>(c[0]) * 73856093ULL ^
                 static_cast<std::uint64_t>(c[1]) * 19349663ULL ^
                 static_cast<std::uint64_t>(c[2]) * 83492791ULL;
  return static_cast<std::size_t>(h & (start_.size() - 2));  // table size is a power of two
}

template <class Visit>
void PointHash::for_each_pair(const Eigen::Matrix3Xd& X, Visit&& visit) const {
  for (std::size_t a = 0; a < points_.size(); ++a)  // b > a counts each pair once
    for_each_near(X, X.col(points_[a]), [&](std::size_t b) {
      if (b > a) visit(a, b);
    });
}

template <class Visit>
void PointHash::for_each_near(const Eigen::Matrix3Xd& X, const Eigen::Vector3d& x, Visit&& visit) const {
  const double h2 = h_ * h_;
  const std::array<std::int64_t, 3> cx = cell_of(x);
  for (std::int64_t dz = -1; dz <= 1; ++dz)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::array<std::int64_t, 3> c{cx[0] + dx, cx[1] + dy, cx[2] + dz};
        const std::size_t bucket = bucket_of(c);
        for (std::uint32_t k = start_[bucket]; k < start_[bucket + 1]; ++k) {
          const std::uint32_t b = order_[k];
          if (cell_[b] != c) continue;  // another cell in the same bucket
          if ((X.col(points_[b]) - x).squaredNorm() < h2) visit(b);
        }
      }
}

}  // namespace ib
