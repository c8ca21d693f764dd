#pragma once
// A straight circular tube along one coordinate axis of the periodic box, spanning the box
// along that axis: the geometry the forcing zone, the wall penalisation and the section
// probes share.

#include "grid/grid.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <vector>

namespace ib {

struct TubeSection {
  int axis = 2;                                  // 0, 1, 2: x, y, z
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // axis position in the other two coordinates (in increasing axis order) [m]
  double radius = 0.0;                           // R [m]

  // The two in-plane axes, in increasing order (x, y for a z tube).
  std::array<int, 2> plane_axes() const {
    return axis == 0 ? std::array{1, 2} : axis == 1 ? std::array{0, 2} : std::array{0, 1};
  }
  // Distance from the axis of a point [m].
  double radial_distance(const Eigen::Vector3d& x) const {
    const auto [a, b] = plane_axes();
    return std::hypot(x[a] - centre[0], x[b] - centre[1]);
  }
};

// The nodes of one grid plane normal to the tube axis, as linear-index offsets within the
// plane (the node (ia, ib) of the plane axes a, b has offset ia stride_a + ib stride_b).
struct PlaneNodes {
  std::vector<Index> inside;   // nodes with r < R
  std::vector<double> r2;      // r^2 / R^2 of each inside node
  std::vector<Index> outside;  // nodes with r >= R
  Index axial_stride = 0;      // linear-index step between neighbouring planes
  int planes = 0;              // node planes along the axis
};

PlaneNodes plane_nodes(const Grid& grid, const TubeSection& tube);

}  // namespace ib
