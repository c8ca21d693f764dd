#pragma once
// A synthetic fibre net for the IB benchmarks: a tube along x (a vessel or valve housing)
// of `rings` circumferential fibres with `per_ring` points each, points numbered in fibre
// order (ring after ring), springs along the rings and between neighbouring rings, rest
// lengths 0.9 of the current lengths (prestressed, so the forces are not zero).

#include "network/network.hpp"

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <vector>

namespace ib::bench {

struct SyntheticNet {
  Eigen::Matrix3Xd X;
  std::vector<fg::Segment> segments;
};

// About `points` points on a tube of radius 0.3 min(Ly, Lz) and length 0.8 Lx centred in the
// box, point spacing equal along and around the tube.
inline SyntheticNet synthetic_tube(long points, double Lx, double Ly, double Lz) {
  const double R = 0.3 * std::min(Ly, Lz), length = 0.8 * Lx;
  const double circumference = 2.0 * std::numbers::pi * R;
  const double spacing = std::sqrt(circumference * length / double(points));
  const int per_ring = std::max(3, int(std::lround(circumference / spacing)));
  const int rings = std::max(2, int(std::lround(double(points) / per_ring)));
  SyntheticNet net;
  net.X.resize(3, long(rings) * per_ring);
  for (int r = 0; r < rings; ++r)
    for (int q = 0; q < per_ring; ++q) {
      const double a = 2.0 * std::numbers::pi * q / per_ring;
      net.X.col(long(r) * per_ring + q) << 0.1 * Lx + length * r / (rings - 1), 0.5 * Ly + R * std::cos(a),
          0.5 * Lz + R * std::sin(a);
    }
  auto add = [&](fg::Index i, fg::Index j) {
    const double len = (net.X.col(j) - net.X.col(i)).norm();
    net.segments.push_back({i, j, 1.0, 0.9 * len});
  };
  for (int r = 0; r < rings; ++r)
    for (int q = 0; q < per_ring; ++q) {
      const fg::Index p = fg::Index(r) * per_ring + q;
      add(p, fg::Index(r) * per_ring + (q + 1) % per_ring);
      if (r + 1 < rings) add(p, p + per_ring);
    }
  return net;
}

}  // namespace ib::bench
