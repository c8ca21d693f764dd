#include "flow/tube_section.hpp"

namespace ib {

PlaneNodes plane_nodes(const Grid& grid, const TubeSection& tube) {
  const std::array<Index, 3> stride = {1, grid.n[0], Index(grid.n[0]) * grid.n[1]};
  const auto [a, b] = tube.plane_axes();
  PlaneNodes p;
  p.axial_stride = stride[std::size_t(tube.axis)];
  p.planes = grid.n[std::size_t(tube.axis)];
  const double R2 = tube.radius * tube.radius;
  for (int jb = 0; jb < grid.n[std::size_t(b)]; ++jb)
    for (int ja = 0; ja < grid.n[std::size_t(a)]; ++ja) {
      const double da = ja * grid.h(a) - tube.centre[0], db = jb * grid.h(b) - tube.centre[1];
      const Index offset = ja * stride[std::size_t(a)] + jb * stride[std::size_t(b)];
      const double r2 = da * da + db * db;
      if (r2 < R2) {
        p.inside.push_back(offset);
        p.r2.push_back(r2 / R2);
      } else {
        p.outside.push_back(offset);
      }
    }
  return p;
}

}  // namespace ib
