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
// - A script that still asks for algorithm 8 (or another input that crashes gmsh) must not take
//   fibregen down with it: .geo and CAD files are meshed in a forked child process, and a
//   child killed by a signal becomes an InputError (import_in_child, at the end).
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
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>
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
  // errors_to_stderr: gmsh also prints its errors to stderr (the meshing child's, which its
  // parent reads after a crash, when getLastError is gone with the process).
  explicit GmshSession(bool errors_to_stderr) {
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
      if (errors_to_stderr) {
        gmsh::option::setNumber("General.Terminal", 1);
        gmsh::option::setNumber("General.Verbosity", 1);  // errors only
      }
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

// The whole import in this process: open or mesh with gmsh, and copy the mesh out.
QuadMesh import_here(const std::filesystem::path& file, MeshKind kind, const MeshImportOptions& options,
                     std::vector<std::string>& warnings, bool errors_to_stderr) {
  MeshImportOptions gmsh_units = options;  // what gmsh's coordinates are in; mesh_size in them
  if (kind == MeshKind::cad) {
    constexpr double metres_per_occ_unit = 1e-3;  // OpenCASCADE works in mm (see top)
    gmsh_units.mesh_size = options.mesh_size * options.unit_scale / metres_per_occ_unit;
    gmsh_units.unit_scale = metres_per_occ_unit;
  }
  // Every failure leaves here as an InputError naming the file, whatever gmsh throws.
  try {
    GmshSession session(errors_to_stderr);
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

// ---- Meshing in a child process ----------------------------------------------------------
// gmsh 4.8.4 segfaults inside its own meshing code on some inputs (Mesh.Algorithm = 8, full-quad
// recombination of some surfaces; TOOLCHAIN.md), which no try/catch survives. So .geo and CAD
// files are meshed by a forked child running import_here; it streams the finished QuadMesh (or
// its InputError's message) and the warnings back through a pipe, as raw arrays: the parent
// gets exactly the arrays the in-process import made (node order, groups, quad orientation),
// with nothing written to disk. The child's stderr goes to an unlinked temporary file, so that
// after a crash the parent can still quote gmsh's last error.

constexpr char mesh_tag = 'M', error_tag = 'E';

// The child's end of the pipe: small items buffered, large arrays written straight from memory.
class PipeWriter {
 public:
  explicit PipeWriter(int fd) : fd_(fd) { buffer_.reserve(capacity); }
  void put(const void* data, std::size_t bytes) {
    if (buffer_.size() + bytes > capacity) {
      flush();
      if (bytes > capacity) return write_all(static_cast<const char*>(data), bytes);
    }
    buffer_.append(static_cast<const char*>(data), bytes);
  }
  void count(std::size_t n) {
    const std::uint64_t v = n;
    put(&v, sizeof v);
  }
  void string(const std::string& s) {
    count(s.size());
    put(s.data(), s.size());
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    count(v.size());
    put(v.data(), v.size() * sizeof(T));
  }
  void strings(const std::vector<std::string>& v) {
    count(v.size());
    for (const auto& s : v) string(s);
  }
  void flush() {
    write_all(buffer_.data(), buffer_.size());
    buffer_.clear();
  }
  bool ok() const { return ok_; }

 private:
  static constexpr std::size_t capacity = std::size_t{1} << 16;
  void write_all(const char* data, std::size_t bytes) {
    while (ok_ && bytes > 0) {
      const ssize_t n = ::write(fd_, data, bytes);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ok_ = false;  // the parent is gone
      if (n > 0) data += n, bytes -= static_cast<std::size_t>(n);
    }
  }
  int fd_;
  std::string buffer_;
  bool ok_ = true;
};

// The parent's end: reads the items back in the same order, large arrays straight into place.
// Ending early (a child that died while writing) throws.
class PipeReader {
 public:
  explicit PipeReader(int fd) : fd_(fd), buffer_(std::size_t{1} << 16) {}
  void get(void* data, std::size_t bytes) {
    char* out = static_cast<char*>(data);
    while (bytes > 0) {
      if (pos_ == end_) {
        if (bytes >= buffer_.size()) {  // straight into place
          const std::size_t n = read_some(out, bytes);
          if (n == 0) throw std::runtime_error("its answer was cut short");
          out += n, bytes -= n;
          continue;
        }
        pos_ = 0;
        end_ = read_some(buffer_.data(), buffer_.size());
        if (end_ == 0) throw std::runtime_error("its answer was cut short");
      }
      const std::size_t n = std::min(bytes, end_ - pos_);
      std::copy_n(buffer_.data() + pos_, n, out);
      pos_ += n, out += n, bytes -= n;
    }
  }
  // A count of items of item_bytes each; one that cannot be (a garbled answer) throws before
  // anything is allocated.
  std::size_t count(std::size_t item_bytes) {
    std::uint64_t n = 0;
    get(&n, sizeof n);
    if (n > (std::uint64_t{1} << 40) / std::max<std::size_t>(item_bytes, 1))
      throw std::runtime_error("its answer was garbled");
    return static_cast<std::size_t>(n);
  }
  std::string string() {
    std::string s(count(1), '\0');
    get(s.data(), s.size());
    return s;
  }
  template <class T>
  std::vector<T> vector() {
    std::vector<T> v(count(sizeof(T)));
    get(v.data(), v.size() * sizeof(T));
    return v;
  }
  std::vector<std::string> strings() {
    std::vector<std::string> v(count(sizeof(std::uint64_t)));
    for (auto& s : v) s = string();
    return v;
  }
  // Reads to the end, so that a child still writing is never left blocked; false if there was more.
  bool drain() {
    bool extra = pos_ < end_;
    pos_ = end_ = 0;
    while (!eof_) extra = read_some(buffer_.data(), buffer_.size()) > 0 || extra;
    return !extra;
  }

 private:
  std::size_t read_some(char* out, std::size_t bytes) {
    for (;;) {
      const ssize_t n = ::read(fd_, out, bytes);
      if (n >= 0) {
        eof_ = eof_ || n == 0;
        return static_cast<std::size_t>(n);
      }
      if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "reading the gmsh child's answer");
    }
  }
  int fd_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
};

void send_mesh(PipeWriter& out, const QuadMesh& mesh) {
  out.count(static_cast<std::size_t>(mesh.nodes.cols()));
  out.put(mesh.nodes.data(), static_cast<std::size_t>(mesh.nodes.size()) * sizeof(double));
  out.count(static_cast<std::size_t>(mesh.quads.cols()));
  out.put(mesh.quads.data(), static_cast<std::size_t>(mesh.quads.size()) * sizeof(MeshIndex));
  out.vector(mesh.quad_surface);
  out.strings(mesh.surface_names);
  out.count(mesh.curves.size());
  for (const auto& c : mesh.curves) {
    out.string(c.name);
    out.vector(c.lines);
  }
  out.count(mesh.points.size());
  for (const auto& p : mesh.points) {
    out.string(p.name);
    out.vector(p.nodes);
  }
}

QuadMesh receive_mesh(PipeReader& in) {
  QuadMesh mesh;
  mesh.nodes.resize(3, static_cast<Eigen::Index>(in.count(3 * sizeof(double))));
  in.get(mesh.nodes.data(), static_cast<std::size_t>(mesh.nodes.size()) * sizeof(double));
  mesh.quads.resize(4, static_cast<Eigen::Index>(in.count(4 * sizeof(MeshIndex))));
  in.get(mesh.quads.data(), static_cast<std::size_t>(mesh.quads.size()) * sizeof(MeshIndex));
  mesh.quad_surface = in.vector<int>();
  mesh.surface_names = in.strings();
  mesh.curves.resize(in.count(2 * sizeof(std::uint64_t)));
  for (auto& c : mesh.curves) {
    c.name = in.string();
    c.lines = in.vector<LineElement>();
  }
  mesh.points.resize(in.count(2 * sizeof(std::uint64_t)));
  for (auto& p : mesh.points) {
    p.name = in.string();
    p.nodes = in.vector<MeshIndex>();
  }
  return mesh;
}

// The child: no core file (a crash is reported, not dumped into the user's directory), stderr
// into the log, the import, and its answer on the pipe: the tag, the mesh or the error message,
// then the warnings. _exit: the parent's atexit handlers and stdio buffers are the parent's.
[[noreturn]] void run_child(pid_t parent, int answer_fd, int log_fd, const std::filesystem::path& file,
                            MeshKind kind, const MeshImportOptions& options) {
  // A parent killed meanwhile takes the child with it, rather than leave it meshing for nobody.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0);
  if (::getppid() != parent) ::_exit(4);  // it died before the line above
  const struct rlimit no_core = {0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  ::prctl(PR_SET_DUMPABLE, 0, 0, 0, 0);  // nor to a core_pattern pipe (systemd-coredump, apport)
  if (log_fd >= 0) ::dup2(log_fd, STDERR_FILENO);
  std::vector<std::string> warnings;
  PipeWriter out(answer_fd);
  int code = 0;
  try {
    const QuadMesh mesh = import_here(file, kind, options, warnings, /*errors_to_stderr=*/log_fd >= 0);
    out.put(&mesh_tag, 1);
    send_mesh(out, mesh);
  } catch (...) {  // import_here throws InputError only (so nothing of the mesh was sent)
    std::string error = fmt::format("{}: gmsh failed (an exception of unknown type)", file.string());
    try {
      throw;
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {
    }
    out.put(&error_tag, 1);
    out.string(error);
    code = 1;
  }
  out.strings(warnings);
  out.flush();
  ::_exit(out.ok() ? code : 3);
}

// gmsh's own error lines from the child's stderr ("Error   : ..."), the last three; else the
// last line there (e.g. glibc's "double free or corruption" before an abort); "" if none.
std::string last_gmsh_errors(const std::string& log) {
  std::vector<std::string> errors;
  std::string last;
  std::size_t start = 0;
  while (start < log.size()) {
    std::size_t end = log.find('\n', start);
    if (end == std::string::npos) end = log.size();
    std::string line = log.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (line.empty()) continue;
    last = line;
    for (const char* prefix : {"Error", "Fatal"}) {
      if (line.rfind(prefix, 0) != 0) continue;
      const std::size_t colon = line.find(':');
      errors.push_back(colon == std::string::npos ? line : line.substr(line.find_first_not_of(' ', colon + 1)));
    }
  }
  if (errors.size() > 3) errors.erase(errors.begin(), errors.end() - 3);
  std::string text;
  for (const auto& e : errors) text += (text.empty() ? "" : "; ") + e;
  if (text.empty()) text = last.substr(0, 300);
  return text;
}

// The last 64 kB of the child's stderr log ("" without one).
std::string log_tail(int fd) {
  std::string text;
  if (fd < 0) return text;
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size < 0 || ::lseek(fd, std::max<off_t>(0, size - (off_t{1} << 16)), SEEK_SET) < 0) return text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

// Kills and reaps the child if the parent leaves early (an exception while reading its answer).
class Child {
 public:
  explicit Child(pid_t pid) : pid_(pid) {}
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  int wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0)
      if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "waiting for the gmsh child");
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_;
};

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

QuadMesh import_in_child(const std::filesystem::path& file, MeshKind kind, const MeshImportOptions& options,
                         std::vector<std::string>& warnings) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw std::system_error(errno, std::generic_category(), "making a pipe for the gmsh child");
  Fd answer_in(pipe_fds[0]), answer_out(pipe_fds[1]);
  // The child's stderr: a file unlinked as it is made, so nothing is left behind in any case.
  // Without one (no usable temporary directory) the child runs without it and gmsh's messages.
  std::error_code no_tmp;
  std::filesystem::path tmp = std::filesystem::temp_directory_path(no_tmp);
  if (no_tmp) tmp = "/tmp";
  Fd log(::open(tmp.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600));
  std::fflush(nullptr);  // else the child's first fflush would print the parent's buffered output again
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "starting the gmsh child process");
  if (pid == 0) {
    answer_in.reset();
    run_child(parent, answer_out.get(), log.get(), file, kind, options);
  }
  Child child(pid);
  answer_out.reset();  // so that reading ends when the child ends

  // Read the whole answer first; what it means depends on how the child ended.
  PipeReader in(answer_in.get());
  char tag = 0;
  std::optional<QuadMesh> mesh;
  std::string error, broken;  // the child's InputError; what was wrong with its answer
  std::vector<std::string> child_warnings;
  try {
    in.get(&tag, 1);
    if (tag == mesh_tag) mesh = receive_mesh(in);
    else if (tag == error_tag) error = in.string();
    else throw std::runtime_error("its answer was garbled");
    child_warnings = in.strings();
  } catch (const std::runtime_error& e) {  // incl. system_error
    broken = e.what();
  }
  if (!in.drain() && broken.empty()) broken = "its answer was garbled";
  const int status = child.wait();
  warnings.insert(warnings.end(), std::make_move_iterator(child_warnings.begin()),
                  std::make_move_iterator(child_warnings.end()));

  const std::string gmsh_said = last_gmsh_errors(log_tail(log.get()));
  const std::string last_words = gmsh_said.empty() ? "" : fmt::format("; gmsh's last message: {}", gmsh_said);
  const char* doing = kind == MeshKind::cad ? "importing or meshing it" : "running or meshing the script";

  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::string what = ::strsignal(sig) != nullptr ? ::strsignal(sig) : "unknown signal";
    if (!what.empty()) what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
    if (sig == SIGKILL || sig == SIGTERM || sig == SIGINT || sig == SIGHUP)  // from outside: the OOM killer, a user
      throw InputError(fmt::format("{}: the gmsh process meshing it was stopped from outside (signal {}, {}; "
                                   "SIGKILL: perhaps out of memory) while {}{}",
                                   file.string(), sig, what, doing, last_words));
    throw InputError(fmt::format("{}: gmsh crashed (signal {}, {}) while {}; Debian's gmsh 4.8.4 crashes in some "
                                 "quad meshing algorithms (Mesh.Algorithm = 8 among them): see docs/fibregen.md, "
                                 "\"Known limits\"{}",
                                 file.string(), sig, what, doing, last_words));
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (broken.empty() && tag == error_tag) throw InputError(error);
  if (broken.empty() && mesh && code == 0) return std::move(*mesh);
  // gmsh called exit() (its Fatal errors do), or the answer was cut short.
  throw InputError(fmt::format("{}: gmsh ended the meshing process with exit status {} while {} ({}){}", file.string(),
                               code, doing, broken.empty() ? "no mesh came back" : broken, last_words));
}

}  // namespace

// .geo and CAD files are meshed in a child process (above); .msh files only go to gmsh's
// reader here (binary or other versions: read_mesh reads ASCII 2.2/4.1 itself), in-process.
QuadMesh read_gmsh_mesh(const std::filesystem::path& file, MeshKind kind, const MeshImportOptions& options,
                        std::vector<std::string>& warnings) {
  if (kind == MeshKind::gmsh_geometry || kind == MeshKind::cad) return import_in_child(file, kind, options, warnings);
  return import_here(file, kind, options, warnings, /*errors_to_stderr=*/false);
}

}  // namespace fg
