// The assimp backend of read_mesh: STL, OBJ, PLY, glTF/GLB, OFF and the other surface formats
// assimp reads. The only translation unit that includes assimp. Each assimp mesh becomes a
// surface group named after the mesh (or, if unnamed, the scene node that holds it); quads
// stay quads (no aiProcess_Triangulate), triangles are split into quads, polylines become
// curve groups of the same name. Positions are taken with the node transformations applied.
#include "mesh/read_mesh.hpp"
#include "mesh/triangle_split.hpp"

#include "network/input_error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <map>

namespace fg {
namespace {

struct Instance {
  unsigned mesh;
  aiMatrix4x4 transform;
  std::string node_name;
};

void collect_instances(const aiNode* node, const aiMatrix4x4& parent, std::vector<Instance>& out) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k)
    out.push_back({node->mMeshes[k], transform, node->mName.C_Str()});
  for (unsigned k = 0; k < node->mNumChildren; ++k) collect_instances(node->mChildren[k], transform, out);
}

}  // namespace

QuadMesh read_assimp_mesh(const std::filesystem::path& file, const MeshImportOptions& options,
                          std::vector<std::string>& warnings) {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {  // assimp reports failures by a null scene, but its readers may still throw: same error
    scene = importer.ReadFile(file.string(), aiProcess_JoinIdenticalVertices);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: assimp could not read it: {}", file.string(), e.what()));
  } catch (...) {
    throw InputError(fmt::format("{}: assimp could not read it (an exception of unknown type)", file.string()));
  }
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(fmt::format("{}: assimp could not read it: {}", file.string(), importer.GetErrorString()));

  std::vector<Instance> instances;
  collect_instances(scene->mRootNode, aiMatrix4x4(), instances);

  QuadMesh mesh;
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<MeshIndex, 4>> quads;
  std::vector<Triangle> triangles;
  std::map<std::string, int> surface_of_name;
  std::map<std::string, std::size_t> curve_of_name;
  for (const Instance& instance : instances) {
    const aiMesh* m = scene->mMeshes[instance.mesh];
    const std::string name = m->mName.length > 0 ? m->mName.C_Str() : instance.node_name;
    const auto base = static_cast<MeshIndex>(nodes.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D p = instance.transform * m->mVertices[v];
      nodes.emplace_back(options.unit_scale * p.x, options.unit_scale * p.y, options.unit_scale * p.z);
    }
    auto surface = [&] {
      auto [it, inserted] = surface_of_name.try_emplace(name, static_cast<int>(mesh.surface_names.size()));
      if (inserted) mesh.surface_names.push_back(name);
      return it->second;
    };
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      const unsigned* idx = face.mIndices;
      switch (face.mNumIndices) {
        case 4:
          quads.push_back({base + idx[0], base + idx[1], base + idx[2], base + idx[3]});
          mesh.quad_surface.push_back(surface());
          break;
        case 3:
          triangles.push_back({{base + idx[0], base + idx[1], base + idx[2]}, surface()});
          break;
        case 2: {
          auto [it, inserted] = curve_of_name.try_emplace(name, mesh.curves.size());
          if (inserted) mesh.curves.push_back({name, {}});
          mesh.curves[it->second].lines.push_back({base + idx[0], base + idx[1]});
          break;
        }
        default:
          throw InputError(fmt::format("{}: mesh '{}' face {} is a {}-vertex {}; only quads and triangles "
                                       "(and lines) are supported",
                                       file.string(), name, f, face.mNumIndices,
                                       face.mNumIndices == 1 ? "point" : "polygon"));
      }
    }
  }
  mesh.nodes.resize(3, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k) mesh.nodes.col(static_cast<Eigen::Index>(k)) = nodes[k];
  mesh.quads.resize(4, static_cast<Eigen::Index>(quads.size()));
  for (std::size_t k = 0; k < quads.size(); ++k)
    for (int a = 0; a < 4; ++a) mesh.quads(a, static_cast<Eigen::Index>(k)) = quads[k][static_cast<std::size_t>(a)];

  const MeshIndex split = split_triangles_into_quads(mesh, triangles);
  if (split > 0)
    warnings.push_back(fmt::format("{} triangles split into three quads each ({} quads)", split, 3 * split));
  return mesh;
}

}  // namespace fg
