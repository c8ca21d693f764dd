#include "post/fold_angle.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fg {
namespace {

// The four edge-midpoint points of an element (a1, a3, b1, b3; c is its own).
constexpr int num_midpoints = 4;

// (X_a3 - X_a1) x (X_b3 - X_b1), not normalised.
Eigen::Vector3d fibre_normal(const Element& e, const Eigen::Matrix3Xd& X) {
  return (X.col(e.points[1]) - X.col(e.points[0])).cross(X.col(e.points[3]) - X.col(e.points[2]));
}

}  // namespace

ElementNeighbours element_neighbours(const Network& net) {
  const auto n = static_cast<Index>(net.elements.size());
  // Elements at each point, compressed-row (only the midpoints count).
  std::vector<Index> start(static_cast<std::size_t>(net.num_points()) + 1, 0);
  for (const Element& e : net.elements)
    for (int i = 0; i < num_midpoints; ++i) ++start[e.points[i] + 1];
  for (std::size_t p = 1; p < start.size(); ++p) start[p] += start[p - 1];
  std::vector<Index> at(start.back());
  std::vector<Index> fill(start.begin(), start.end() - 1);
  for (Index k = 0; k < n; ++k)
    for (int i = 0; i < num_midpoints; ++i) at[fill[net.elements[k].points[i]]++] = k;

  ElementNeighbours nb;
  nb.offset.reserve(n + 1);
  nb.offset.push_back(0);
  std::vector<Index> mine;
  for (Index k = 0; k < n; ++k) {
    const Element& e = net.elements[k];
    mine.clear();
    for (int i = 0; i < num_midpoints; ++i)
      for (Index q = start[e.points[i]]; q < start[e.points[i] + 1]; ++q)
        if (at[q] != k && net.elements[at[q]].region == e.region) mine.push_back(at[q]);
    std::sort(mine.begin(), mine.end());  // two midpoints may be shared (a two-quad ring)
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    nb.adjacent.insert(nb.adjacent.end(), mine.begin(), mine.end());
    nb.offset.push_back(static_cast<Index>(nb.adjacent.size()));
  }
  return nb;
}

void fold_angles_deg(const Network& net, const ElementNeighbours& nb, const Eigen::Matrix3Xd& X,
                     std::vector<Eigen::Vector3d>& normal, std::vector<double>& fold) {
  const std::size_t n = net.elements.size();
  normal.resize(n);
  fold.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d v = fibre_normal(net.elements[k], X);
    const double len = v.norm();
    normal[k] = len > 0 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::Zero();
  }
  // The widest neighbour is picked without an atan2 per pair: with s = |n x m| and c = n . m
  // of unit normals, an angle above 90 degrees (c < 0) beats one at or below; on [0, 90] the
  // larger s is wider, on (90, 180] the smaller. Sines resolve small and near-180 angles
  // where the cosine would round to +-1. One atan2(s, c) per element then gives the angle.
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d& nk = normal[k];
    double s = 0.0, c = 1.0;  // angle 0 (no neighbour, or all parallel)
    for (Index q = nb.offset[k]; q < nb.offset[k + 1]; ++q) {
      const Eigen::Vector3d& m = normal[nb.adjacent[q]];
      const double sq = nk.cross(m).norm(), cq = nk.dot(m);
      const bool wider = (cq < 0) != (c < 0) ? cq < 0 : (cq < 0 ? sq < s : sq > s);
      if (wider) {
        s = sq;
        c = cq;
      }
    }
    fold[k] = std::atan2(s, c) * (180.0 / std::numbers::pi);
  }
}

FoldAngleStats fold_angle_stats(std::vector<double> v) {
  FoldAngleStats s;
  s.count = static_cast<Index>(v.size());
  if (v.empty()) return s;
  double sum = 0.0;
  Index above = 0;
  s.max = v.front();
  for (double x : v) {
    sum += x;
    s.max = std::max(s.max, x);
    above += x > fold_angle_crimp_deg;
  }
  s.mean = sum / static_cast<double>(v.size());
  s.fraction_above = static_cast<double>(above) / static_cast<double>(v.size());

  const double rank = 0.95 * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(rank));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  const double lo = v[i];
  const double hi = i + 1 < v.size() ? *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(i) + 1, v.end()) : lo;
  s.p95 = lo + (rank - static_cast<double>(i)) * (hi - lo);
  return s;
}

}  // namespace fg
