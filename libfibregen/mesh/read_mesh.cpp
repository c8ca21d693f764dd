#include "mesh/read_mesh.hpp"

#include "mesh/msh_reader.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>
#include <fmt/std.h>

#include <algorithm>
#include <cctype>

namespace fg {

MeshKind mesh_kind_of(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".msh") return MeshKind::gmsh_mesh;
  if (ext == ".geo") return MeshKind::gmsh_geometry;
  if (ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs") return MeshKind::cad;
  return MeshKind::assimp;
}

QuadMesh read_mesh(const std::filesystem::path& file, const MeshImportOptions& options,
                   std::vector<std::string>& warnings) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(fmt::format("{}: no such mesh file", file.string()));
  const MeshKind kind = mesh_kind_of(file);
  std::optional<QuadMesh> read;
  if (kind == MeshKind::gmsh_mesh && !options.gmsh_msh_reader) read = read_msh_ascii(file, options, warnings);
  QuadMesh mesh = read                       ? std::move(*read)
                  : kind == MeshKind::assimp ? read_assimp_mesh(file, options, warnings)
                                             : read_gmsh_mesh(file, kind, options, warnings);
  if (mesh.num_quads() == 0)
    throw InputError(fmt::format("{}: the mesh has no surface elements (quads or triangles)", file.string()));
  return mesh;
}

}  // namespace fg
