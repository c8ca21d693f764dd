#include "post/plot_data.hpp"

#include "network/atomic_file.hpp"

#include <fmt/format.h>

#include <cstring>
#include <string>

namespace fg {

void write_npy(const std::filesystem::path& file, const double* data,
               const std::vector<std::size_t>& shape) {
  std::string dims;
  std::size_t count = 1;
  for (std::size_t d : shape) {
    dims += fmt::format("{},", d);
    count *= d;
  }
  if (shape.size() > 1) dims.pop_back();  // "(3,)" but "(3, 4)"
  std::string header =
      fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}), }}", dims);
  // Magic (6) + version (2) + length (2) + header, padded with spaces to a multiple of 64.
  const std::size_t total = (10 + header.size() + 1 + 63) / 64 * 64;
  header.append(total - 10 - header.size() - 1, ' ');
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += '\x01';
  bytes += '\x00';
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  const auto at = bytes.size();
  bytes.resize(at + count * sizeof(double));
  if (count > 0) std::memcpy(bytes.data() + at, data, count * sizeof(double));
  write_file_atomically(file, bytes);
}

std::vector<std::array<double, 4>> plane_trace(const std::vector<QuadNodes>& quads,
                                               int normal_axis, double at) {
  const int u = normal_axis == 0 ? 1 : 0;
  const int v = normal_axis == 2 ? 1 : 2;
  std::vector<std::array<double, 4>> out;
  for (const QuadNodes& q : quads)
    for (const std::array<int, 3> tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      std::array<Eigen::Vector3d, 2> hit;
      int hits = 0;
      for (int e = 0; e < 3 && hits < 2; ++e) {
        const Eigen::Vector3d& p = q[tri[e]];
        const Eigen::Vector3d& r = q[tri[(e + 1) % 3]];
        const double dp = p[normal_axis] - at, dr = r[normal_axis] - at;
        if ((dp < 0) == (dr < 0)) continue;  // both on one side (or the edge misses)
        hit[hits++] = p + dp / (dp - dr) * (r - p);
      }
      if (hits == 2) out.push_back({hit[0][u], hit[0][v], hit[1][u], hit[1][v]});
    }
  return out;
}

}  // namespace fg
