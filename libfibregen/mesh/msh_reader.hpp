#pragma once
// A hand-written reader for ASCII gmsh .msh files, formats 2.2 and 4.1 (the ones gmsh writes
// by default). Why not gmsh's own reader: on a 1e6-quad file (53 MB) gmsh::open builds its
// whole model before the API copies the arrays out, 1.7 s of CPU against 0.7 s here (0.12 s
// with huge pages; docs/benchmarks.md, "## fibregen (issue 3)"). It gives the same QuadMesh
// as the gmsh path (same group order: physical tag, entity tag, file order), which
// tests/libfibregen/mesh checks. Binary files and other versions return std::nullopt so that
// read_mesh falls back to gmsh.

#include "mesh/read_mesh.hpp"

#include <optional>

namespace fg {

std::optional<QuadMesh> read_msh_ascii(const std::filesystem::path& file, const MeshImportOptions& options,
                                       std::vector<std::string>& warnings);

}  // namespace fg
