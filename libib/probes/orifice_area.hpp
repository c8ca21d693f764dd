#pragma once
// The valve's open (orifice) area: the area of the tube section r < R not covered by the
// valve's quads projected along the tube axis. The quads are rebuilt from their current
// fibre points (Eqs. 7-8), split into two triangles each, and rasterised on a Cartesian
// grid of the section's bounding square (resolution cells across the diameter): a raster
// cell counts as open when its centre lies in the disc and in no projected triangle.
// Resolution n gives the disc area to about 2 pi R (2R/n) / n^{1/2} (staircase error, well
// under 0.1 % at n = 400); the covered area is resolved to one raster cell (2R/n) along the
// free edges.

#include "flow/tube_section.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace ib {

// One element of a valve: its five fibre points (global indices, fg::Element order) and its
// reconstruction coefficients (Eq. 7).
struct ValveQuad {
  std::array<std::int64_t, 5> points{};
  Eigen::Vector3d recon = Eigen::Vector3d::Zero();
};

// Open area [m^2] at positions X (3 x #points) of the quads.
double orifice_area(const TubeSection& tube, const std::vector<ValveQuad>& quads,
                    const Eigen::Matrix3Xd& X, int resolution);

// The raster's own area of the disc r < R [m^2] (the orifice area with no valve).
double raster_disc_area(const TubeSection& tube, int resolution);

}  // namespace ib
