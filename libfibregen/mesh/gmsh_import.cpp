// The gmsh backend of read_mesh: .msh files (2.2 and 4.1), .geo scripts and STEP/IGES CAD,
// all through gmsh's C++ API. This is the only translation unit that includes gmsh.h.
//
// gmsh 4.8.4 pitfalls handled here (docs/fibregen.md, TOOLCHAIN.md):
// - The API throws std::string, and not always where it can be caught: an error raised inside
//   gmsh's parallel meshing loop (Blossom recombination of a periodic OCC surface, as for
//   geometry/ellipsoid.geo) ended in std::terminate. So gmsh runs with General.AbortOnError = 0,
//   which makes it log errors and return, and every step checks gmsh's last error; anything it
//   still throws, of whatever type, becomes an InputError naming the file.
// - Mesh.Algorithm = 8 segfaults: quads come from Frontal-Delaunay (6) with Blossom full-quad
//   recombination (3). For a .geo these are defaults set before the script runs, so a
//   script's own meshing options win (ellipsoid.geo: simple recombination + subdivision).
// - A .geo computes its transfinite counts from `mesh_size` while it is parsed, so the config's
//   mesh_size goes in before gmsh::open, as Mesh.MeshSizeMin/Max and as the ONELAB number
//   Parameters/mesh_size (geometry/README.md: scripts default mesh_size to Mesh.MeshSizeMax).
// - IGES faces arrive unsewn: CAD shapes are healed and sewn after the import (healShapes),
//   not by the Geometry.OCCFix* import options, whose small-face fix segfaults on the empty
//   shape of an unreadable IGES file.
// - OpenCASCADE returns CAD coordinates in millimetres whatever the file's unit (it converts
//   from the unit in the IGES global section or the STEP length unit); Geometry.OCCTargetUnit
//   cannot change that for IGES in 4.8 (it is applied before the first IGES reader exists and
//   fails). So CAD nodes are scaled from millimetres, and mesh_size is converted to them.
#include "mesh/read_mesh.hpp"
#include "mesh/triangle_split.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <set>
#include <unordered_map>

namespace fg {
namespace {

// gmsh's last error, as an InputError: with General.AbortOnError = 0 gmsh logs an error and
// carries on, so each step looks whether it failed.
void check_gmsh(const char* step) {
  std::string error;
  gmsh::logger::getLastError(error);
  if (!error.empty()) throw InputError(fmt::format("gmsh could not {}: {}", step, error));
}

// One gmsh session per import: nothing of gmsh's global state outlives the call. OpenCASCADE's
// IGES/STEP readers print to stdout whatever gmsh's verbosity, so stdout points to /dev/null
// for the session (fibregen logs to stderr).
class GmshSession {
 public:
  GmshSession() {
    std::fflush(stdout);
    saved_stdout_ = ::dup(STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_stdout_ >= 0 && null >= 0) ::dup2(null, STDOUT_FILENO);
    if (null >= 0) ::close(null);
    try {
      gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
      initialized_ = true;
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::option::setNumber("General.Verbosity", 0);
      gmsh::option::setNumber("General.AbortOnError", 0);  // log and return, never throw (see top)
      // Nothing of an earlier session reaches this one: gmsh keeps its last error across
      // finalize/initialize (gmsh::clear resets it), and ONELAB its parameters.
      gmsh::clear();
      gmsh::onelab::clear();
    } catch (...) {
      close();  // a constructor that throws gets no destructor call
      throw;
    }
  }
  ~GmshSession() { close(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  void close() noexcept {
    if (initialized_) {
      try {
        gmsh::finalize();
      } catch (...) {  // nothing to report: the import's own result or error stands
      }
      initialized_ = false;
    }
    std::cout.flush();
    std::fflush(stdout);
    if (saved_stdout_ >= 0) {
      ::dup2(saved_stdout_, STDOUT_FILENO);
      ::close(saved_stdout_);
      saved_stdout_ = -1;
    }
  }

  int saved_stdout_ = -1;
  bool initialized_ = false;
};

// gmsh node tags -> dense indices into QuadMesh::nodes.
class NodeTable {
 public:
  explicit NodeTable(double unit_scale) {
    std::vector<std::size_t> tags;
    std::vector<double> coord, parametric;
    gmsh::model::mesh::getNodes(tags, coord, parametric, -1, -1, false, false);
    nodes.resize(3, static_cast<Eigen::Index>(tags.size()));
    const std::size_t max_tag = tags.empty() ? 0 : *std::max_element(tags.begin(), tags.end());
    index_.assign(max_tag + 1, -1);
    for (std::size_t k = 0; k < tags.size(); ++k) {
      index_[tags[k]] = static_cast<MeshIndex>(k);
      for (int d = 0; d < 3; ++d) nodes(d, static_cast<Eigen::Index>(k)) = unit_scale * coord[3 * k + d];
    }
  }
  MeshIndex operator()(std::size_t tag) const {
    if (tag >= index_.size() || index_[tag] < 0)
      throw InputError(fmt::format("element refers to node {}, which the mesh does not define", tag));
    return index_[tag];
  }
  Eigen::Matrix3Xd nodes;

 private:
  std::vector<MeshIndex> index_;
};

std::string element_kind(int type) {
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, num_primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, num_primary);
  return fmt::format("'{}' (gmsh element type {})", name, type);
}

std::string group_name(int dim, int tag) {
  std::string name;
  gmsh::model::getPhysicalName(dim, tag, name);
  return name.empty() ? std::to_string(tag) : name;  // unnamed physical group: its number
}

struct Group {
  std::string name;
  std::vector<int> entities;
};

// Physical groups of dimension dim; for surfaces without any physical group, every surface
// entity forms one unnamed surface "".
std::vector<Group> groups_of_dim(int dim) {
  gmsh::vectorpair physical;
  gmsh::model::getPhysicalGroups(physical, dim);
  std::vector<Group> groups;
  for (const auto& [d, tag] : physical) {
    Group g{group_name(d, tag), {}};
    gmsh::model::getEntitiesForPhysicalGroup(d, tag, g.entities);
    groups.push_back(std::move(g));
  }
  if (groups.empty() && dim == 2) {
    gmsh::vectorpair entities;
    gmsh::model::getEntities(entities, 2);
    Group g{"", {}};
    for (const auto& e : entities) g.entities.push_back(e.second);
    groups.push_back(std::move(g));
  }
  return groups;
}

// Quad meshing defaults and the target size [in the units gmsh meshes in]. Set before the
// file is opened: a .geo reads mesh_size while it is parsed, and may override any of these.
void set_quad_meshing_defaults(double mesh_size) {
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // 8 segfaults in gmsh 4.8.4
  gmsh::option::setNumber("Mesh.RecombineAll", 1);
  gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 3);  // blossom full-quad
  if (mesh_size > 0) {
    gmsh::option::setNumber("Mesh.MeshSizeMin", mesh_size);
    gmsh::option::setNumber("Mesh.MeshSizeMax", mesh_size);
    gmsh::onelab::setNumber("Parameters/mesh_size", {mesh_size});
  }
  check_gmsh("set the meshing options");
}

void load_model(const std::filesystem::path& file, MeshKind kind, double mesh_size) {
  switch (kind) {
    case MeshKind::gmsh_mesh:
      gmsh::open(file.string());
      check_gmsh("read it");
      break;
    case MeshKind::gmsh_geometry:
      set_quad_meshing_defaults(mesh_size);
      gmsh::open(file.string());
      check_gmsh("run the script");
      gmsh::model::mesh::generate(2);
      check_gmsh("mesh it");
      break;
    case MeshKind::cad: {
      if (mesh_size <= 0) throw InputError("a CAD file is meshed here and needs \"mesh_size\" in the config");
      set_quad_meshing_defaults(mesh_size);
      gmsh::vectorpair shapes, healed;
      gmsh::model::occ::importShapes(file.string(), shapes, false);
      check_gmsh("import it");
      if (shapes.empty()) throw InputError("gmsh could not import it: OpenCASCADE found no shapes in it");
      // Healing after the import, not during it (Geometry.OCCFix* options): OpenCASCADE's
      // small-face fix segfaults on the null shape of an unreadable IGES file. Sewing joins the
      // faces that IGES delivers unsewn; no solids are made (only surfaces are meshed).
      gmsh::model::occ::healShapes(healed, {}, 1e-8, /*fixDegenerated=*/true, /*fixSmallEdges=*/true,
                                   /*fixSmallFaces=*/true, /*sewFaces=*/true, /*makeSolids=*/false);
      check_gmsh("repair it");
      gmsh::model::occ::synchronize();
      check_gmsh("import it");
      gmsh::model::mesh::generate(2);
      check_gmsh("mesh it");
      break;
    }
    case MeshKind::assimp:
      break;
  }
}

QuadMesh extract_mesh(const MeshImportOptions& options, std::vector<std::string>& warnings) {
  NodeTable node(options.unit_scale);
  QuadMesh mesh;
  mesh.nodes = std::move(node.nodes);

  std::vector<std::array<MeshIndex, 4>> quads;
  std::vector<Triangle> triangles;
  std::set<int> taken;  // an entity in two physical surfaces is imported once
  for (const Group& group : groups_of_dim(2)) {
    const int surface = static_cast<int>(mesh.surface_names.size());
    mesh.surface_names.push_back(group.name);
    for (int entity : group.entities) {
      if (!taken.insert(entity).second) {
        warnings.push_back(fmt::format(
            "surface entity {} is in more than one physical surface; kept in the first, not in '{}'",
            entity, group.name));
        continue;
      }
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> tags, conn;
      gmsh::model::mesh::getElements(types, tags, conn, 2, entity);
      for (std::size_t t = 0; t < types.size(); ++t) {
        const auto& c = conn[t];
        if (types[t] == 3) {
          for (std::size_t k = 0; k < c.size(); k += 4) {
            quads.push_back({node(c[k]), node(c[k + 1]), node(c[k + 2]), node(c[k + 3])});
            mesh.quad_surface.push_back(surface);
          }
        } else if (types[t] == 2) {
          for (std::size_t k = 0; k < c.size(); k += 3)
            triangles.push_back({{node(c[k]), node(c[k + 1]), node(c[k + 2])}, surface});
        } else {
          throw InputError(fmt::format("surface '{}' (element {}) has elements of kind {}; only 4-node "
                                       "quadrangles and 3-node triangles are supported",
                                       group.name, tags[t].front(), element_kind(types[t])));
        }
      }
    }
  }
  mesh.quads.resize(4, static_cast<Eigen::Index>(quads.size()));
  for (std::size_t k = 0; k < quads.size(); ++k)
    for (int a = 0; a < 4; ++a) mesh.quads(a, static_cast<Eigen::Index>(k)) = quads[k][static_cast<std::size_t>(a)];

  for (const Group& group : groups_of_dim(1)) {
    CurveGroup curve{group.name, {}};
    for (int entity : group.entities) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> tags, conn;
      gmsh::model::mesh::getElements(types, tags, conn, 1, entity);
      for (std::size_t t = 0; t < types.size(); ++t) {
        if (types[t] != 1)
          throw InputError(fmt::format("curve '{}' (element {}) has elements of kind {}; only 2-node lines "
                                       "are supported", group.name, tags[t].front(), element_kind(types[t])));
        for (std::size_t k = 0; k < conn[t].size(); k += 2)
          curve.lines.push_back({node(conn[t][k]), node(conn[t][k + 1])});
      }
    }
    mesh.curves.push_back(std::move(curve));
  }
  for (const Group& group : groups_of_dim(0)) {
    PointGroup points{group.name, {}};
    for (int entity : group.entities) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> tags, conn;
      gmsh::model::mesh::getElements(types, tags, conn, 0, entity);
      for (const auto& c : conn)
        for (std::size_t tag : c) points.nodes.push_back(node(tag));
    }
    mesh.points.push_back(std::move(points));
  }

  const MeshIndex split = split_triangles_into_quads(mesh, triangles);
  if (split > 0)
    warnings.push_back(fmt::format("{} triangles split into three quads each ({} quads)", split, 3 * split));
  return mesh;
}

}  // namespace

QuadMesh read_gmsh_mesh(const std::filesystem::path& file, MeshKind kind, const MeshImportOptions& options,
                        std::vector<std::string>& warnings) {
  MeshImportOptions gmsh_units = options;  // what gmsh's coordinates are in; mesh_size in them
  if (kind == MeshKind::cad) {
    constexpr double metres_per_occ_unit = 1e-3;  // OpenCASCADE works in mm (see top)
    gmsh_units.mesh_size = options.mesh_size * options.unit_scale / metres_per_occ_unit;
    gmsh_units.unit_scale = metres_per_occ_unit;
  }
  // Every failure leaves here as an InputError naming the file, whatever gmsh throws.
  try {
    GmshSession session;
    load_model(file, kind, gmsh_units.mesh_size);
    return extract_mesh(gmsh_units, warnings);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", file.string(), e.what()));
  } catch (const std::string& gmsh_error) {  // gmsh 4.8 throws its last error message
    throw InputError(fmt::format("{}: gmsh: {}", file.string(), gmsh_error.empty() ? "could not read the file" : gmsh_error));
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: gmsh: {}", file.string(), e.what()));
  } catch (...) {
    throw InputError(fmt::format("{}: gmsh failed (an exception of unknown type)", file.string()));
  }
}

}  // namespace fg
