#pragma once
// Reading a surface mesh into a QuadMesh, whatever its kind (chosen by file extension):
//   .msh ASCII 2.2 / 4.1 -> read_msh_ascii (msh_reader.cpp, faster than gmsh's reader)
//   other .msh, .geo (meshed here), .step/.stp/.iges/.igs (CAD, meshed here)
//     -> read_gmsh_mesh (gmsh_import.cpp; .geo and CAD are meshed in a child process, so
//        that a gmsh crash becomes an InputError)
//   anything else assimp reads (.stl, .obj, .ply, .gltf/.glb, .off, ...)
//     -> read_assimp_mesh (assimp_import.cpp)
// Triangles are split into quads (triangle_split.hpp) with a warning; any other element
// kind is an InputError naming it.

#include "mesh/quad_mesh.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace fg {

struct MeshImportOptions {
  double unit_scale = 1.0;  // metres per mesh unit (mm: 1e-3); applied to the nodes
  double mesh_size = 0.0;   // target element size for .geo and CAD, in mesh units; 0: unset
  bool gmsh_msh_reader = false;  // read ASCII .msh through gmsh's API, not msh_reader (tests compare them)
};

enum class MeshKind { gmsh_mesh, gmsh_geometry, cad, assimp };

// The importer a file goes to, from its extension (case-insensitive).
MeshKind mesh_kind_of(const std::filesystem::path& file);

// Throws InputError (naming the file) on unreadable files and unsupported elements.
// Warnings (e.g. triangles split) are appended to `warnings`.
QuadMesh read_mesh(const std::filesystem::path& file, const MeshImportOptions& options,
                   std::vector<std::string>& warnings);

// The two backends; read_mesh dispatches to them.
QuadMesh read_gmsh_mesh(const std::filesystem::path& file, MeshKind kind,
                        const MeshImportOptions& options, std::vector<std::string>& warnings);
QuadMesh read_assimp_mesh(const std::filesystem::path& file, const MeshImportOptions& options,
                          std::vector<std::string>& warnings);

}  // namespace fg
