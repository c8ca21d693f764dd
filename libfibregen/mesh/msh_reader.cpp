#include "mesh/msh_reader.hpp"

#include "mesh/triangle_split.hpp"
#include "network/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

namespace fg {
namespace {

// Whitespace-separated tokens over the whole file; errors name the file and the line.
class Cursor {
 public:
  Cursor(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(pos_), '\n');
    throw InputError(fmt::format("{}: line {}: {}", file_, line, what));
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string_view token() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    if (start == pos_) fail("unexpected end of file");
    return std::string_view(text_).substr(start, pos_ - start);
  }
  template <class T>
  T number() {
    skip_space();
    T value{};
    const char* begin = text_.data() + pos_;
    const auto [end, ec] = std::from_chars(begin, text_.data() + text_.size(), value);
    if (ec != std::errc() || (end < text_.data() + text_.size() && !is_space(*end)))
      fail(fmt::format("expected a number, got '{}'", token()));
    pos_ += static_cast<std::size_t>(end - begin);
    return value;
  }
  // A double-quoted name (may contain spaces).
  std::string quoted() {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != '"') fail("expected a quoted name");
    const std::size_t end = text_.find('"', pos_ + 1);
    if (end == std::string::npos) fail("unterminated name");
    std::string s = text_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    return s;
  }
  void skip_to_end_of(std::string_view section) {
    const std::string end = fmt::format("$End{}", section.substr(1));
    const std::size_t at = text_.find(end, pos_);
    if (at == std::string::npos) fail(fmt::format("no {} for {}", end, section));
    pos_ = at + end.size();
  }
  void expect(std::string_view t) {
    const std::string_view got = token();
    if (got != t) fail(fmt::format("expected {}, got '{}'", t, got));
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }
  std::string text_, file_;
  std::size_t pos_ = 0;
};

const char* element_name(int type) {
  switch (type) {
    case 4: return "Tetrahedron 4";
    case 5: return "Hexahedron 8";
    case 6: return "Prism 6";
    case 7: return "Pyramid 5";
    case 8: return "Line 3";
    case 9: return "Triangle 6";
    case 10: return "Quadrilateral 9";
    case 16: return "Quadrilateral 8";
    case 20: return "Triangle 9";
    case 21: return "Triangle 10";
    default: return "higher-order or unknown element";
  }
}

// The file's contents grouped as the gmsh API presents them: per dimension, blocks of one
// element kind keyed by (entity tag, kind), and per entity its physical tags.
struct Block {
  int type = 0;
  std::vector<MeshIndex> conn;  // node indices, nodes_per_element(type) per element
};

struct MshData {
  std::map<int, std::string> names[4];                  // dim -> physical tag -> name
  std::map<long, std::vector<int>> entity_physical[4];  // dim -> entity tag -> physical tags
  std::map<std::pair<long, int>, Block> blocks[4];      // dim -> (entity, type) -> elements
  Eigen::Matrix3Xd nodes;
  std::vector<MeshIndex> node_index;  // node tag -> index, -1 where absent
};

MeshIndex node_of(const MshData& d, Cursor& c, long tag) {
  if (tag < 0 || static_cast<std::size_t>(tag) >= d.node_index.size() || d.node_index[static_cast<std::size_t>(tag)] < 0)
    c.fail(fmt::format("element refers to node {}, which the mesh does not define", tag));
  return d.node_index[static_cast<std::size_t>(tag)];
}

// Nodes per element for the kinds fibregen reads (points, lines, triangles, quads); -1 else.
int nodes_per_element(int type) {
  switch (type) {
    case 15: return 1;
    case 1: return 2;
    case 2: return 3;
    case 3: return 4;
    default: return -1;
  }
}

// Nodes of the volume kinds, which are read past (volumes carry no fibres); -1 if unknown.
int volume_nodes(int type) {
  switch (type) {
    case 4: return 4;
    case 5: return 8;
    case 6: return 6;
    case 7: return 5;
    case 11: return 10;
    case 12: return 27;
    case 13: return 18;
    case 14: return 14;
    case 17: return 20;
    case 18: return 15;
    case 19: return 13;
    default: return -1;
  }
}

std::string group_label(const MshData& d, int dim, long entity) {
  const auto it = d.entity_physical[dim].find(entity);
  if (it == d.entity_physical[dim].end() || it->second.empty()) return "";
  const int tag = it->second.front();
  const auto name = d.names[dim].find(tag);
  return fmt::format(" of physical group '{}'", name != d.names[dim].end() ? name->second : std::to_string(tag));
}

[[noreturn]] void unsupported(const MshData& d, Cursor& c, int dim, long entity, int type, long tag) {
  c.fail(fmt::format("element {}{} has kind '{}' (gmsh element type {}); only 4-node quadrangles, 3-node "
                     "triangles, 2-node lines and points are supported", tag, group_label(d, dim, entity),
                     element_name(type), type));
}

// Reads one element's nodes; volume elements are read past and dropped.
void read_element(MshData& d, Cursor& c, int dim, long entity, int type, long tag) {
  if (dim == 3) {
    const int n = volume_nodes(type);
    if (n < 0) unsupported(d, c, dim, entity, type, tag);
    for (int k = 0; k < n; ++k) c.number<long>();
    return;
  }
  const int n = nodes_per_element(type);
  if (n < 0) unsupported(d, c, dim, entity, type, tag);
  Block& b = d.blocks[dim][{entity, type}];
  b.type = type;
  for (int k = 0; k < n; ++k) b.conn.push_back(node_of(d, c, c.number<long>()));
}

void read_entities_41(MshData& d, Cursor& c) {
  long count[4];
  for (auto& n : count) n = c.number<long>();
  for (int dim = 0; dim < 4; ++dim)
    for (long k = 0; k < count[dim]; ++k) {
      const long tag = c.number<long>();
      for (int a = 0; a < (dim == 0 ? 3 : 6); ++a) c.number<double>();
      const long nphys = c.number<long>();
      std::vector<int> phys;
      for (long p = 0; p < nphys; ++p) phys.push_back(std::abs(c.number<int>()));
      if (dim > 0) {
        const long nb = c.number<long>();
        for (long p = 0; p < nb; ++p) c.number<long>();
      }
      d.entity_physical[dim][tag] = phys;
    }
  c.expect("$EndEntities");
}

void read_nodes_41(MshData& d, Cursor& c, double scale) {
  const long blocks = c.number<long>(), count = c.number<long>();
  c.number<long>();
  const long max_tag = c.number<long>();
  d.nodes.resize(3, count);
  d.node_index.assign(static_cast<std::size_t>(max_tag + 1), -1);
  std::vector<long> tags;
  MeshIndex next = 0;
  for (long b = 0; b < blocks; ++b) {
    const int entity_dim = c.number<int>();
    c.number<long>();
    const int parametric = c.number<int>() != 0 ? entity_dim : 0;  // u (curves), u v (surfaces)
    const long n = c.number<long>();
    tags.resize(static_cast<std::size_t>(n));
    for (auto& t : tags) t = c.number<long>();
    for (long k = 0; k < n; ++k) {
      const long t = tags[static_cast<std::size_t>(k)];
      if (t < 0 || t > max_tag || next >= count) c.fail(fmt::format("node tag {} out of the header's range", t));
      d.node_index[static_cast<std::size_t>(t)] = next;
      for (int a = 0; a < 3; ++a) d.nodes(a, next) = scale * c.number<double>();
      for (int a = 0; a < parametric; ++a) c.number<double>();
      ++next;
    }
  }
  c.expect("$EndNodes");
}

void read_elements_41(MshData& d, Cursor& c) {
  const long blocks = c.number<long>();
  c.number<long>();
  c.number<long>();
  c.number<long>();
  for (long b = 0; b < blocks; ++b) {
    const int dim = c.number<int>();
    const long entity = c.number<long>();
    const int type = c.number<int>();
    const long n = c.number<long>();
    if (dim < 0 || dim > 3) c.fail(fmt::format("element block of dimension {}", dim));
    for (long k = 0; k < n; ++k) {
      const long tag = c.number<long>();
      read_element(d, c, dim, entity, type, tag);
    }
  }
  c.expect("$EndElements");
}

void read_nodes_22(MshData& d, Cursor& c, double scale) {
  const long count = c.number<long>();
  std::vector<long> tags(static_cast<std::size_t>(count));
  d.nodes.resize(3, count);
  long max_tag = 0;
  for (long k = 0; k < count; ++k) {
    tags[static_cast<std::size_t>(k)] = c.number<long>();
    if (tags[static_cast<std::size_t>(k)] < 0) c.fail("negative node tag");
    max_tag = std::max(max_tag, tags[static_cast<std::size_t>(k)]);
    for (int a = 0; a < 3; ++a) d.nodes(a, k) = scale * c.number<double>();
  }
  d.node_index.assign(static_cast<std::size_t>(max_tag + 1), -1);
  for (long k = 0; k < count; ++k) d.node_index[static_cast<std::size_t>(tags[static_cast<std::size_t>(k)])] = k;
  c.expect("$EndNodes");
}

int dim_of_type(int type) {
  if (type == 15) return 0;
  if (type == 1 || type == 8 || type == 26 || type == 27 || type == 28) return 1;
  if (volume_nodes(type) >= 0) return 3;
  return 2;
}

// 2.2 gives each element its physical and elementary tags; an (elementary, physical) pair
// becomes one entity holding that one physical group, so the grouping below is shared.
void read_elements_22(MshData& d, Cursor& c) {
  const long count = c.number<long>();
  for (long k = 0; k < count; ++k) {
    const long tag = c.number<long>();
    const int type = c.number<int>(), ntags = c.number<int>();
    long physical = 0, elementary = 0;
    for (int t = 0; t < ntags; ++t) {
      const long v = c.number<long>();
      if (t == 0) physical = v;
      if (t == 1) elementary = v;
    }
    const int dim = dim_of_type(type);
    const long entity = elementary * (1L << 24) + physical;  // distinct per (elementary, physical)
    if (physical > 0 && dim < 3) d.entity_physical[dim][entity] = {static_cast<int>(physical)};
    read_element(d, c, dim, entity, type, tag);
  }
  c.expect("$EndElements");
}

struct Group {
  std::string name;
  std::vector<const Block*> blocks;
};

// Physical groups in tag order, each with its entities' blocks in entity order (as the gmsh
// API lists them); without physical surfaces, every surface block in one unnamed surface.
std::vector<Group> groups_of_dim(const MshData& d, int dim) {
  std::map<int, Group> by_tag;
  for (const auto& [key, block] : d.blocks[dim]) {
    const auto it = d.entity_physical[dim].find(key.first);
    if (it == d.entity_physical[dim].end()) continue;
    for (int p : it->second) by_tag[p].blocks.push_back(&block);
  }
  std::vector<Group> groups;
  for (auto& [tag, g] : by_tag) {
    const auto it = d.names[dim].find(tag);
    g.name = it != d.names[dim].end() ? it->second : std::to_string(tag);
    groups.push_back(std::move(g));
  }
  if (groups.empty() && dim == 2) {
    Group all{"", {}};
    for (const auto& [key, block] : d.blocks[2]) all.blocks.push_back(&block);
    groups.push_back(std::move(all));
  }
  return groups;
}

QuadMesh assemble(MshData& d, std::vector<std::string>& warnings) {
  QuadMesh mesh;
  mesh.nodes = std::move(d.nodes);
  std::vector<Triangle> triangles;
  std::set<const Block*> taken;
  std::vector<MeshIndex> quads;
  for (const Group& g : groups_of_dim(d, 2)) {
    const int surface = static_cast<int>(mesh.surface_names.size());
    mesh.surface_names.push_back(g.name);
    for (const Block* b : g.blocks) {
      if (!taken.insert(b).second) {
        warnings.push_back(fmt::format("a surface entity is in more than one physical surface; kept in the first, "
                                       "not in '{}'", g.name));
        continue;
      }
      if (b->type == 3) {
        quads.insert(quads.end(), b->conn.begin(), b->conn.end());
        mesh.quad_surface.insert(mesh.quad_surface.end(), b->conn.size() / 4, surface);
      } else if (b->type == 2) {
        for (std::size_t k = 0; k < b->conn.size(); k += 3)
          triangles.push_back({{b->conn[k], b->conn[k + 1], b->conn[k + 2]}, surface});
      }
    }
  }
  mesh.quads = Eigen::Map<const QuadArray>(quads.data(), 4, static_cast<Eigen::Index>(quads.size() / 4));
  for (const Group& g : groups_of_dim(d, 1)) {
    CurveGroup curve{g.name, {}};
    for (const Block* b : g.blocks)
      for (std::size_t k = 0; k + 1 < b->conn.size(); k += 2) curve.lines.push_back({b->conn[k], b->conn[k + 1]});
    mesh.curves.push_back(std::move(curve));
  }
  for (const Group& g : groups_of_dim(d, 0)) {
    PointGroup points{g.name, {}};
    for (const Block* b : g.blocks) points.nodes.insert(points.nodes.end(), b->conn.begin(), b->conn.end());
    mesh.points.push_back(std::move(points));
  }
  const MeshIndex split = split_triangles_into_quads(mesh, triangles);
  if (split > 0)
    warnings.push_back(fmt::format("{} triangles split into three quads each ({} quads)", split, 3 * split));
  return mesh;
}

}  // namespace

std::optional<QuadMesh> read_msh_ascii(const std::filesystem::path& file, const MeshImportOptions& options,
                                       std::vector<std::string>& warnings) {
  std::string text;
  {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(fmt::format("{}: cannot open it", file.string()));
    std::fseek(f.get(), 0, SEEK_END);
    text.resize(static_cast<std::size_t>(std::ftell(f.get())));
    std::fseek(f.get(), 0, SEEK_SET);
    if (std::fread(text.data(), 1, text.size(), f.get()) != text.size())
      throw InputError(fmt::format("{}: cannot read it", file.string()));
  }
  // Only ASCII 2.2 and 4.1: anything else goes to gmsh.
  if (text.rfind("$MeshFormat", 0) != 0) return std::nullopt;
  Cursor c(std::move(text), file.string());
  c.expect("$MeshFormat");
  const std::string version(c.token());
  const int binary = c.number<int>();
  c.number<int>();
  if ((version != "2.2" && version != "4.1") || binary != 0) return std::nullopt;
  c.expect("$EndMeshFormat");

  MshData d;
  bool have_nodes = false;
  while (!c.at_end()) {
    const std::string section(c.token());
    if (section == "$PhysicalNames") {
      const long n = c.number<long>();
      for (long k = 0; k < n; ++k) {
        const int dim = c.number<int>(), tag = c.number<int>();
        if (dim < 0 || dim > 3) c.fail(fmt::format("physical name of dimension {}", dim));
        d.names[dim][tag] = c.quoted();
      }
      c.expect("$EndPhysicalNames");
    } else if (section == "$Entities" && version == "4.1") {
      read_entities_41(d, c);
    } else if (section == "$Nodes") {
      version == "4.1" ? read_nodes_41(d, c, options.unit_scale) : read_nodes_22(d, c, options.unit_scale);
      have_nodes = true;
    } else if (section == "$Elements") {
      if (!have_nodes) c.fail("$Elements before $Nodes");
      version == "4.1" ? read_elements_41(d, c) : read_elements_22(d, c);
    } else if (section.rfind("$", 0) == 0) {
      c.skip_to_end_of(section);  // $Periodic, $NodeData, $PartitionedEntities, ... are not needed
    } else {
      c.fail(fmt::format("expected a section ($Nodes, $Elements, ...), got '{}'", section));
    }
  }
  return assemble(d, warnings);
}

}  // namespace fg
