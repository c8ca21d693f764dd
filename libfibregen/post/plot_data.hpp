#pragma once
// Data handed to tools/ibplot.py: NumPy .npy files (float64, C order) and the trace of the
// rebuilt valve in a grid plane.

#include "element/quad_reconstruction.hpp"

#include <array>
#include <filesystem>
#include <vector>

namespace fg {

// A .npy file (format 1.0) holding `data` with the given shape.
void write_npy(const std::filesystem::path& file, const double* data,
               const std::vector<std::size_t>& shape);

// The intersection of the quads (each split into triangles N1N2N3, N1N3N4) with the plane
// x[normal_axis] = at, as segments in the plane's (u, v) coordinates (the other two axes in
// increasing order): one entry {u_a, v_a, u_b, v_b} per segment [m].
std::vector<std::array<double, 4>> plane_trace(const std::vector<QuadNodes>& quads,
                                               int normal_axis, double at);

}  // namespace fg
