#include "mesh/triangle_split.hpp"

#include <unordered_map>

namespace fg {
namespace {

std::uint64_t edge_key(MeshIndex a, MeshIndex b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

}  // namespace

MeshIndex split_triangles_into_quads(QuadMesh& mesh, const std::vector<Triangle>& triangles) {
  if (triangles.empty()) return 0;
  const MeshIndex n0 = mesh.num_nodes(), q0 = mesh.num_quads();
  const auto nt = static_cast<MeshIndex>(triangles.size());

  // New nodes: one midpoint per distinct triangle edge, one centroid per triangle.
  std::unordered_map<std::uint64_t, MeshIndex> midpoint;
  midpoint.reserve(static_cast<std::size_t>(2 * nt));
  std::vector<Eigen::Vector3d> added;
  auto midpoint_of = [&](MeshIndex a, MeshIndex b) {
    auto [it, inserted] = midpoint.try_emplace(edge_key(a, b), n0 + static_cast<MeshIndex>(added.size()));
    if (inserted) added.push_back((mesh.nodes.col(a) + mesh.nodes.col(b)) / 2);
    return it->second;
  };
  QuadArray quads(4, 3 * nt);
  std::vector<int> surface(static_cast<std::size_t>(3 * nt));
  for (MeshIndex t = 0; t < nt; ++t) {
    const auto& tri = triangles[static_cast<std::size_t>(t)];
    const MeshIndex v0 = tri.nodes[0], v1 = tri.nodes[1], v2 = tri.nodes[2];
    const MeshIndex m01 = midpoint_of(v0, v1), m12 = midpoint_of(v1, v2), m20 = midpoint_of(v2, v0);
    const MeshIndex g = n0 + static_cast<MeshIndex>(added.size());
    added.push_back((mesh.nodes.col(v0) + mesh.nodes.col(v1) + mesh.nodes.col(v2)) / 3);
    quads.col(3 * t) << v0, m01, g, m20;
    quads.col(3 * t + 1) << v1, m12, g, m01;
    quads.col(3 * t + 2) << v2, m20, g, m12;
    for (int k = 0; k < 3; ++k) surface[static_cast<std::size_t>(3 * t + k)] = tri.surface;
  }

  mesh.nodes.conservativeResize(3, n0 + static_cast<MeshIndex>(added.size()));
  for (std::size_t k = 0; k < added.size(); ++k) mesh.nodes.col(n0 + static_cast<MeshIndex>(k)) = added[k];
  mesh.quads.conservativeResize(4, q0 + 3 * nt);
  mesh.quads.rightCols(3 * nt) = quads;
  mesh.quad_surface.insert(mesh.quad_surface.end(), surface.begin(), surface.end());

  // A curve along a split edge now runs through its midpoint.
  for (auto& curve : mesh.curves) {
    std::vector<LineElement> lines;
    lines.reserve(curve.lines.size());
    for (const auto& l : curve.lines) {
      const auto it = midpoint.find(edge_key(l[0], l[1]));
      if (it == midpoint.end()) {
        lines.push_back(l);
      } else {
        lines.push_back({l[0], it->second});
        lines.push_back({it->second, l[1]});
      }
    }
    curve.lines = std::move(lines);
  }
  return nt;
}

}  // namespace fg
