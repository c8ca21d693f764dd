#include "grid/grid.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ib {

Grid::Grid(std::array<double, 3> box, std::array<int, 3> nodes) : n(nodes), L(box) {
  for (int d = 0; d < 3; ++d) {
    if (!(nodes[std::size_t(d)] >= 2))
      throw std::invalid_argument(fmt::format("grid: axis {} needs >= 2 nodes, got {}", d, nodes[std::size_t(d)]));
    if (!(box[std::size_t(d)] > 0.0))
      throw std::invalid_argument(fmt::format("grid: box length {} must be > 0, got {}", d, box[std::size_t(d)]));
  }
}

}  // namespace ib
