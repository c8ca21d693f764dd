#pragma once
// Triangles become quads: each triangle (v0, v1, v2) is split into three quads through its
// centroid g and edge midpoints m01, m12, m20,
//   (v0, m01, g, m20), (v1, m12, g, m01), (v2, m20, g, m12),
// which keeps the triangle's orientation. Midpoints are shared between neighbouring
// triangles, and every curve line element along a split edge is split in two, so chords and
// tethers stay on element edges.

#include "mesh/quad_mesh.hpp"

#include <vector>

namespace fg {

struct Triangle {
  std::array<MeshIndex, 3> nodes;
  int surface = 0;  // index into QuadMesh::surface_names
};

// Appends the quads of `triangles` to `mesh` (nodes and curve lines updated in place).
// Returns the number of triangles split.
MeshIndex split_triangles_into_quads(QuadMesh& mesh, const std::vector<Triangle>& triangles);

}  // namespace fg
