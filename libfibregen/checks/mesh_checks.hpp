#pragma once
// Checks of a quad mesh before it becomes a fibre network, repairing what is safe to repair:
//  1. duplicate nodes (closer than 1e-9 of the bounding-box diagonal): merged, with a warning
//     and a count (STL and per-object meshes repeat every shared vertex);
//  2. degenerate elements: a node repeated in a quad, or area A_E < 1e-8 l_max^2 (l_max the
//     longest edge): an error naming the element, its nodes and coordinates;
//  3. non-manifold edges (an edge of three or more quads): an error naming the edge;
//  4. orientation within each surface: neighbouring quads must run their shared edge in
//     opposite directions; where they do not, quads are flipped (N1 N4 N3 N2) to agree with
//     the majority of their connected patch, with a warning and a count. A surface that
//     cannot be oriented (a Moebius strip) is an error.
// Errors are InputError; messages start with `where` (the mesh file name).

#include "mesh/quad_mesh.hpp"

#include <string>
#include <vector>

namespace fg {

struct MeshRepairCounts {
  MeshIndex merged_nodes = 0;
  MeshIndex flipped_quads = 0;
};

MeshRepairCounts check_and_repair_mesh(QuadMesh& mesh, const std::string& where, std::vector<std::string>& warnings);

}  // namespace fg
