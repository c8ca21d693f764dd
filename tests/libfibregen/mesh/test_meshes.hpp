#pragma once
// Small quad meshes built in code for the fibregen tests, with numbers one can work out by hand.
#include "mesh/quad_mesh.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace fg::test {

// nx x ny quads of size hx x hy in the plane z = 0, surface "leaflet"; curve "bottom" along
// y = 0. Interior nodes moved by up to `jitter` (a fraction of hx, hy) in x and y.
inline QuadMesh grid_mesh(int nx, int ny, double hx, double hy, double jitter = 0.0, unsigned seed = 7) {
  QuadMesh m;
  m.nodes.resize(3, (nx + 1) * (ny + 1));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto id = [&](int i, int j) { return static_cast<MeshIndex>(i + (nx + 1) * j); };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool interior = i > 0 && i < nx && j > 0 && j < ny;
      const double dx = interior ? jitter * hx * u(rng) : 0.0, dy = interior ? jitter * hy * u(rng) : 0.0;
      m.nodes.col(id(i, j)) << i * hx + dx, j * hy + dy, 0.0;
    }
  m.quads.resize(4, nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.quads.col(i + nx * j) << id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1);
  m.quad_surface.assign(static_cast<std::size_t>(nx * ny), 0);
  m.surface_names = {"leaflet"};
  CurveGroup bottom{"bottom", {}};
  for (int i = 0; i < nx; ++i) bottom.lines.push_back({id(i, 0), id(i + 1, 0)});
  m.curves.push_back(bottom);
  return m;
}

// A tube of radius R and length H along z: n quads around, m along; surface "tube",
// curves "inlet" (z = 0) and "outlet" (z = H). Every quad is a planar rectangle
// 2 R sin(pi/n) by H/m.
inline QuadMesh cylinder_mesh(int n, int m, double R, double H) {
  QuadMesh c;
  c.nodes.resize(3, n * (m + 1));
  auto id = [&](int i, int j) { return static_cast<MeshIndex>((i % n) + n * j); };
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) {
      const double t = 2 * std::numbers::pi * i / n;
      c.nodes.col(id(i, j)) << R * std::cos(t), R * std::sin(t), H * j / m;
    }
  c.quads.resize(4, n * m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) c.quads.col(i + n * j) << id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1);
  c.quad_surface.assign(static_cast<std::size_t>(n * m), 0);
  c.surface_names = {"tube"};
  CurveGroup inlet{"inlet", {}}, outlet{"outlet", {}};
  for (int i = 0; i < n; ++i) {
    inlet.lines.push_back({id(i, 0), id(i + 1, 0)});
    outlet.lines.push_back({id(i, m), id(i + 1, m)});
  }
  c.curves = {inlet, outlet};
  return c;
}

}  // namespace fg::test
