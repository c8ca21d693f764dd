#pragma once
// The quad surface mesh that fibregen turns into a fibre network: plain data, filled by the
// importers (gmsh_import, assimp_import) and repaired/checked by checks/mesh_checks.
//
// Shapes: nodes 3 x #nodes [m, after the config's unit scaling]; quads 4 x #quads of node
// indices, N1..N4 in order around the quad (Eq. 6 takes fibre 1 from edges N1N2/N3N4 and
// fibre 2 from N1N4/N2N3); quad_surface[k] indexes surface_names.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fg {

using MeshIndex = std::int64_t;
using QuadArray = Eigen::Matrix<MeshIndex, 4, Eigen::Dynamic>;
using LineElement = std::array<MeshIndex, 2>;

// A named physical curve: its line elements (node pairs), in file order.
struct CurveGroup {
  std::string name;
  std::vector<LineElement> lines;
};

// A named physical point group: the nodes it holds.
struct PointGroup {
  std::string name;
  std::vector<MeshIndex> nodes;
};

struct QuadMesh {
  Eigen::Matrix3Xd nodes;
  QuadArray quads;
  std::vector<int> quad_surface;          // per quad: index into surface_names
  std::vector<std::string> surface_names;  // "" for a surface with no physical name
  std::vector<CurveGroup> curves;
  std::vector<PointGroup> points;

  MeshIndex num_nodes() const { return nodes.cols(); }
  MeshIndex num_quads() const { return quads.cols(); }
};

// The corners of quad k.
inline std::array<Eigen::Vector3d, 4> quad_corners(const QuadMesh& mesh, MeshIndex k) {
  return {mesh.nodes.col(mesh.quads(0, k)), mesh.nodes.col(mesh.quads(1, k)),
          mesh.nodes.col(mesh.quads(2, k)), mesh.nodes.col(mesh.quads(3, k))};
}

}  // namespace fg
