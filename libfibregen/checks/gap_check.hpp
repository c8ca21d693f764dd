#pragma once
// Gaps between regions: the paper's leaflets stick when their gap is below the fluid grid
// resolution (the delta kernels of two surfaces overlap and they move as one), so fibregen
// reports how close regions come. Implemented with CGAL's kd-tree in gap_check.cpp, the
// only translation unit that includes CGAL.

#include "network/network.hpp"

#include <vector>

namespace fg {

struct RegionGap {
  Index region_a = 0, region_b = 0;  // region_a < region_b
  Index point_a = 0, point_b = 0;    // the closest pair, point_a in region_a
  double distance = 0.0;             // [m]
};

// For every pair of regions that share no point, the closest pair of their element points,
// sorted by distance (smallest first). Regions that share points (joined along an edge)
// are skipped: near the join their distance is zero by construction.
std::vector<RegionGap> region_gaps(const Network& network);

}  // namespace fg
