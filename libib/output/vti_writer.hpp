#pragma once
// Fluid snapshots as VTK XML image data (.vti) for ParaView, uncompressed raw binary
// (zlib is slow for no gain here). VTK stays inside vti_writer.cpp.

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace ib {

// Point data on a uniform grid of dims[0] x dims[1] x dims[2] points, point (i, j, k) at
// origin + (hx i, hy j, hz k). data holds components values per point, x index fastest:
// data[components * (i + dims[0] (j + dims[1] k)) + c].
struct VtiField {
  std::string name;
  int components = 1;
  std::vector<double> data;
};

struct VtiGrid {
  std::array<int, 3> dims{};
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d spacing = Eigen::Vector3d::Zero(); // (hx, hy, hz) [m]
};

// Writes atomically (temporary file + rename). Throws std::runtime_error on failure.
void write_vti(const std::filesystem::path& file, const VtiGrid& grid,
               const std::vector<VtiField>& fields);

}  // namespace ib
