#include "probes/orifice_area.hpp"

#include "element/quad_reconstruction.hpp"

#include <algorithm>
#include <cmath>

namespace ib {
namespace {

// The raster: cell (i, j) has its centre at centre - R + (i + 1/2, j + 1/2) d, d = 2R/n.
struct Raster {
  Eigen::Vector2d origin;
  double d = 0.0;
  int n = 0;
  Eigen::Vector2d centre_of(int i, int j) const { return origin + d * Eigen::Vector2d(i + 0.5, j + 0.5); }
};

Raster raster_of(const TubeSection& tube, int n) {
  return {tube.centre - Eigen::Vector2d::Constant(tube.radius), 2.0 * tube.radius / n, n};
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a[0] * b[1] - a[1] * b[0]; }

// Marks the raster cells whose centre lies in triangle (p, q, r) (either orientation,
// edges included).
void cover_triangle(const Raster& R, Eigen::Vector2d p, Eigen::Vector2d q, Eigen::Vector2d r,
                    std::vector<char>& covered) {
  if (cross(q - p, r - p) < 0.0) std::swap(q, r);
  const double area2 = cross(q - p, r - p);
  if (!(area2 > 0.0)) return;  // degenerate (edge-on) projection covers nothing
  const Eigen::Vector2d lo = p.cwiseMin(q).cwiseMin(r), hi = p.cwiseMax(q).cwiseMax(r);
  const auto cell = [&](double x, double o) { return (x - o) / R.d - 0.5; };
  const int i0 = std::max(0, int(std::ceil(cell(lo[0], R.origin[0])))), i1 = std::min(R.n - 1, int(std::floor(cell(hi[0], R.origin[0]))));
  const int j0 = std::max(0, int(std::ceil(cell(lo[1], R.origin[1])))), j1 = std::min(R.n - 1, int(std::floor(cell(hi[1], R.origin[1]))));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector2d x = R.centre_of(i, j);
      if (cross(q - p, x - p) >= 0.0 && cross(r - q, x - q) >= 0.0 && cross(p - r, x - r) >= 0.0)
        covered[std::size_t(i + R.n * j)] = 1;
    }
}

}  // namespace

double raster_disc_area(const TubeSection& tube, int resolution) {
  return orifice_area(tube, {}, Eigen::Matrix3Xd(3, 0), resolution);
}

double orifice_area(const TubeSection& tube, const std::vector<ValveQuad>& quads,
                    const Eigen::Matrix3Xd& X, int resolution) {
  const Raster R = raster_of(tube, resolution);
  std::vector<char> covered(std::size_t(R.n) * std::size_t(R.n), 0);
  const auto [a, b] = tube.plane_axes();
  const auto project = [&, a = a, b = b](const Eigen::Vector3d& x) { return Eigen::Vector2d(x[a], x[b]); };
  for (const auto& e : quads) {
    const fg::ElementPoints p{X.col(e.points[0]), X.col(e.points[1]), X.col(e.points[2]),
                              X.col(e.points[3]), X.col(e.points[4])};
    const fg::QuadNodes N = fg::reconstruct_quad(p, e.recon);
    const std::array<Eigen::Vector2d, 4> P = {project(N[0]), project(N[1]), project(N[2]), project(N[3])};
    cover_triangle(R, P[0], P[1], P[2], covered);
    cover_triangle(R, P[0], P[2], P[3], covered);
  }
  const double R2 = tube.radius * tube.radius;
  std::int64_t open = 0;
  for (int j = 0; j < R.n; ++j)
    for (int i = 0; i < R.n; ++i)
      if (!covered[std::size_t(i + R.n * j)] && (R.centre_of(i, j) - tube.centre).squaredNorm() < R2) ++open;
  return double(open) * R.d * R.d;
}

}  // namespace ib
