#pragma once
// Small fibre networks built in the tests themselves (Eq. 6, s = 2 E h A_E / l^2, rest l/2),
// independent of fibregen's builder: an nx x ny grid of quads whose nodes are placed by a
// user map (planar, jittered, curved).

#include "element/quad_reconstruction.hpp"
#include "network/network.hpp"

#include <Eigen/Geometry>

#include <functional>

namespace fg::testing {

inline constexpr double E_leaflet = 5.4e6;  // [Pa]
inline constexpr double h_leaflet = 1.0e-4;  // [m]

// Node (i, j), 0 <= i <= nx, 0 <= j <= ny, sits at place(i, j). Element (i, j) has nodes
// N1 = (i, j), N2 = (i+1, j), N3 = (i+1, j+1), N4 = (i, j+1): fibre 1 (a1 -> a3) runs along j,
// fibre 2 (b1 -> b3) along i.
inline Network grid_network(int nx, int ny, const std::function<Eigen::Vector3d(int, int)>& place) {
  Network net;
  net.materials = {{"leaflet", E_leaflet, h_leaflet}};
  net.regions = {{"leaflet", 0}};
  std::vector<Eigen::Vector3d> pts;
  auto node = [&](int i, int j) { return place(i, j); };
  // Edge midpoints: "horizontal" edges (i,j)-(i+1,j), then "vertical" edges (i,j)-(i,j+1).
  auto h_edge = [&](int i, int j) { return static_cast<Index>(j * nx + i); };
  const Index nh = static_cast<Index>(nx) * (ny + 1);
  auto v_edge = [&](int i, int j) { return nh + static_cast<Index>(j * (nx + 1) + i); };
  const Index nv = static_cast<Index>(nx + 1) * ny;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) pts.push_back((node(i, j) + node(i + 1, j)) / 2);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) pts.push_back((node(i, j) + node(i, j + 1)) / 2);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const QuadNodes N = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
      const ElementPoints p = fibre_points_of_quad(N);
      const Index c = nh + nv + static_cast<Index>(j * nx + i);
      pts.push_back(p.c);
      Element e;
      e.region = 0;
      e.points = {h_edge(i, j), h_edge(i, j + 1), v_edge(i, j), v_edge(i + 1, j), c};
      e.area = quad_vector_area(N).norm();
      e.recon = reconstruction_coefficients(N);
      net.elements.push_back(e);
      const double l1 = (p.a3 - p.a1).norm(), l2 = (p.b3 - p.b1).norm();
      const double s1 = 2 * E_leaflet * h_leaflet * e.area / (l1 * l1);
      const double s2 = 2 * E_leaflet * h_leaflet * e.area / (l2 * l2);
      net.segments.push_back({e.points[0], c, s1, l1 / 2});
      net.segments.push_back({c, e.points[1], s1, l1 / 2});
      net.segments.push_back({e.points[2], c, s2, l2 / 2});
      net.segments.push_back({c, e.points[3], s2, l2 / 2});
    }
  net.points.resize(3, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t k = 0; k < pts.size(); ++k) net.points.col(static_cast<Eigen::Index>(k)) = pts[k];
  net.source.generator = "test_networks.hpp";
  return net;
}

// A planar, slightly irregular grid in z = 0 (spacing h [m]).
inline Network planar_network(int nx, int ny, double h = 1e-3) {
  return grid_network(nx, ny, [h](int i, int j) {
    const double jx = 0.15 * std::sin(1.7 * i + 2.3 * j), jy = 0.12 * std::cos(2.9 * i - 1.1 * j);
    return Eigen::Vector3d((i + jx) * h, (j + jy) * h, 0.0);
  });
}

// A doubly curved patch (a piece of a sphere of radius R): non-planar, warped quads.
inline Network curved_network(int nx, int ny, double R = 5e-3) {
  return grid_network(nx, ny, [R](int i, int j) {
    const double th = 0.15 * i - 0.3, ph = 0.12 * j - 0.25;
    return Eigen::Vector3d(R * std::cos(ph) * std::sin(th), R * std::sin(ph),
                           R * std::cos(ph) * std::cos(th));
  });
}

// Applies x -> A x + t to every point.
inline Eigen::Matrix3Xd mapped(const Eigen::Matrix3Xd& X, const Eigen::Matrix3d& A,
                               const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  return (A * X).colwise() + t;
}

}  // namespace fg::testing
