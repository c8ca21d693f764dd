#pragma once
// ParaView files written with VTK's own XML writers (docs/ibpost.md). Raw appended binary,
// uncompressed or LZ4 (VTK's default zlib is several times slower). VTK stays inside
// vtk_output.cpp; this header needs none of it.

#include "post/element_fields.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace fg {

enum class VtkCompression { none, lz4 };

// Values are written as float32 (7 significant digits: the files are for looking at;
// elements.csv and summary.json keep full double precision), indices as int32.
//
// The rebuilt quads as polygons, 4 points per element (neighbours are rebuilt independently
// and share no nodes): every surface_fields() quantity, normal, principal_direction,
// green_strain (6 components xx yy zz xy yz xz), reference_fold_angle_deg (at the network's
// points, fold_angle.hpp), region and element id as cell data;
// displacement as point data. Written atomically.
void write_surface_vtp(const std::filesystem::path& file, const PostModel& model,
                       const ElementFields& fields, VtkCompression compression);

// Every segment of the network as a line between the current points X: stretch, force,
// stress (chords; 0 for leaflet segments) and chord index (-1 for a leaflet segment) as cell
// data; displacement X - model.origin as point data. Written atomically.
void write_fibres_vtp(const std::filesystem::path& file, const PostModel& model,
                      const Eigen::Matrix3Xd& X, const SegmentFields& fields,
                      VtkCompression compression);

// Writes the two files of each frame of a series, keeping the VTK datasets (topology built
// once, value arrays refilled) from frame to frame: at 1e6 elements, allocating ~400 MB of
// fresh arrays per frame costs as much in page faults as the writing itself.
class VtpSeriesWriter {
 public:
  VtpSeriesWriter(const PostModel& model, VtkCompression compression);
  ~VtpSeriesWriter();
  VtpSeriesWriter(const VtpSeriesWriter&) = delete;
  VtpSeriesWriter& operator=(const VtpSeriesWriter&) = delete;

  void write_surface(const std::filesystem::path& file, const ElementFields& fields);
  void write_fibres(const std::filesystem::path& file, const Eigen::Matrix3Xd& X,
                    const SegmentFields& fields);

 private:
  struct Impl;  // VTK objects, inside vtk_output.cpp
  std::unique_ptr<Impl> impl_;
};

// The speed |u| of a fluid snapshot (.vti from ibsolve, array "velocity", point or cell
// data) on the grid plane normal to axis `normal_axis` (0 x, 1 y, 2 z) nearest to the
// coordinate `at`. speed is row-major: speed[iv * nu + iu] with u, v the other two axes in
// increasing order; u0..u1, v0..v1 the coordinates of the first and last samples.
struct FluidSlice {
  int normal_axis = 1, u_axis = 0, v_axis = 2;
  double at = 0.0;  // the plane's actual coordinate [m]
  int nu = 0, nv = 0;
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // [m]
  std::vector<double> speed;               // [m/s]
  bool cell_data = false;
};

// Throws InputError naming the file when it cannot be read or has no 3-component
// "velocity" array. `at` defaults to the grid's middle when not finite.
FluidSlice read_fluid_slice(const std::filesystem::path& vti, int normal_axis, double at);

}  // namespace fg
