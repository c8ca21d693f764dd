#include "construct/build_network.hpp"

#include "construct/network_builder.hpp"
#include "construct/sha256.hpp"
#include "element/quad_reconstruction.hpp"
#include "network/input_error.hpp"

#include <fmt/format.h>
#include <ibvalve/version.hpp>

namespace fg {

std::vector<int> match_rules(const std::vector<std::string>& patterns, const std::vector<std::string>& names,
                             const std::string& section, const std::string& kind_of_group,
                             const std::string& config_file, std::vector<std::string>& warnings) {
  std::vector<int> rule(names.size(), -1);
  for (std::size_t r = 0; r < patterns.size(); ++r) {
    if (is_glob(patterns[r])) continue;
    bool found = false;
    for (std::size_t g = 0; g < names.size(); ++g) {
      if (names[g] != patterns[r]) continue;
      found = true;
      if (rule[g] < 0) rule[g] = static_cast<int>(r);
    }
    if (!found) {
      std::string list;
      for (const auto& n : names) list += fmt::format("{}'{}'", list.empty() ? "" : ", ", n);
      throw InputError(fmt::format("{}: {}.\"{}\": the mesh has no {} named '{}' ({}s in the mesh: {})",
                                   config_file, section, patterns[r], kind_of_group, patterns[r],
                                   kind_of_group, list.empty() ? "none" : list));
    }
  }
  for (std::size_t r = 0; r < patterns.size(); ++r) {
    if (!is_glob(patterns[r])) continue;
    bool found = false;
    for (std::size_t g = 0; g < names.size(); ++g) {
      if (!glob_match(patterns[r], names[g])) continue;
      found = true;
      if (rule[g] < 0) rule[g] = static_cast<int>(r);
    }
    if (!found)
      warnings.push_back(fmt::format("{}: {}.\"{}\" matches no {} in the mesh", config_file, section,
                                     patterns[r], kind_of_group));
  }
  return rule;
}

// Eq. 6 on every quad: shared edge midpoints, one centre, four segments, one element.
void add_surface_network(NetworkBuilder& b) {
  const QuadMesh& mesh = b.mesh;
  std::vector<std::string> patterns;
  for (const auto& s : b.config.surfaces) patterns.push_back(s.pattern);
  std::vector<char> has_quads(mesh.surface_names.size(), 0);
  for (int s : mesh.quad_surface) has_quads[static_cast<std::size_t>(s)] = 1;
  std::vector<std::string> names;
  std::vector<std::size_t> surface_of_name;
  for (std::size_t s = 0; s < mesh.surface_names.size(); ++s)
    if (has_quads[s]) {
      names.push_back(mesh.surface_names[s]);
      surface_of_name.push_back(s);
    }
  const std::vector<int> rule =
      match_rules(patterns, names, "surfaces", "surface", b.config.file, b.warnings);

  // Materials: one per config rule in use, in config order; regions: one per mesh surface.
  std::vector<Index> material_of_rule(b.config.surfaces.size(), -1);
  b.region_of_surface.assign(mesh.surface_names.size(), -1);
  for (std::size_t g = 0; g < names.size(); ++g) {
    if (rule[g] < 0)
      throw InputError(fmt::format("{}: surfaces: no material for surface '{}' of the mesh (add \"{}\" or "
                                   "\"*\" to \"surfaces\")", b.config.file, names[g], names[g]));
    const auto r = static_cast<std::size_t>(rule[g]);
    if (material_of_rule[r] < 0) {
      const SurfaceRule& s = b.config.surfaces[r];
      material_of_rule[r] = static_cast<Index>(b.network.materials.size());
      b.network.materials.push_back({s.material, s.E, s.thickness});
    }
    b.region_of_surface[surface_of_name[g]] = static_cast<Index>(b.network.regions.size());
    b.network.regions.push_back({names[g], material_of_rule[r]});
    b.rule_of_region.push_back(r);
  }

  const MeshIndex nq = mesh.num_quads();
  b.points.reserve(static_cast<std::size_t>(3 * nq + 64));
  b.network.segments.reserve(static_cast<std::size_t>(4 * nq + 64));
  b.network.elements.reserve(static_cast<std::size_t>(nq));
  b.node_on_surface.assign(static_cast<std::size_t>(mesh.num_nodes()), 0);
  auto midpoint = [&](MeshIndex n1, MeshIndex n2) {
    const auto [id, inserted] = b.edge_point.try_emplace(n1, n2, static_cast<Index>(b.points.size()));
    if (inserted) b.points.push_back((mesh.nodes.col(n1) + mesh.nodes.col(n2)) / 2);
    return id;
  };
  for (MeshIndex q = 0; q < nq; ++q) {
    const auto n = mesh.quads.col(q);
    for (int a = 0; a < 4; ++a) b.node_on_surface[static_cast<std::size_t>(n[a])] = 1;
    const QuadNodes N = quad_corners(mesh, q);
    Element e;
    e.region = b.region_of_surface[static_cast<std::size_t>(mesh.quad_surface[static_cast<std::size_t>(q)])];
    // Eq. 6: a1 = (N1+N2)/2, a3 = (N3+N4)/2, b1 = (N1+N4)/2, b3 = (N2+N3)/2, c = mean.
    e.points = {midpoint(n[0], n[1]), midpoint(n[2], n[3]), midpoint(n[0], n[3]), midpoint(n[1], n[2]),
                b.add_point((N[0] + N[1] + N[2] + N[3]) / 4)};
    e.area = quad_vector_area(N).norm();
    e.recon = reconstruction_coefficients(N);
    const Material& m = b.network.materials[static_cast<std::size_t>(b.network.regions[static_cast<std::size_t>(e.region)].material)];
    // c is the midpoint of a1-a3 and of b1-b3, so each fibre is straight with length l.
    for (int fibre = 0; fibre < 2; ++fibre) {
      const Index p1 = e.points[static_cast<std::size_t>(2 * fibre)], p3 = e.points[static_cast<std::size_t>(2 * fibre + 1)];
      const double l = (b.points[static_cast<std::size_t>(p3)] - b.points[static_cast<std::size_t>(p1)]).norm();
      const double s = 2 * m.E * m.thickness * e.area / (l * l);
      b.add_segment(p1, e.points[4], s, l / 2);
      b.add_segment(e.points[4], p3, s, l / 2);
    }
    b.network.elements.push_back(e);
  }
  b.surface_points = static_cast<Index>(b.points.size());
}

Network build_network(const QuadMesh& mesh, const FibregenConfig& config, std::vector<std::string>& warnings) {
  NetworkBuilder b(mesh, config, warnings);
  add_surface_network(b);
  add_beam_network(b);
  b.node_point.assign(static_cast<std::size_t>(mesh.num_nodes()), -1);
  add_chord_network(b);
  add_tether_network(b);
  add_clamp_beams(b);
  b.network.points.resize(3, static_cast<Eigen::Index>(b.points.size()));
  for (std::size_t k = 0; k < b.points.size(); ++k) b.network.points.col(static_cast<Eigen::Index>(k)) = b.points[k];
  return std::move(b.network);
}

Source make_network_source(const std::filesystem::path& mesh_file, const FibregenConfig& config) {
  return {mesh_file.filename().string(), sha256_hex_of_file(mesh_file),
          fmt::format("fibregen {}", ibvalve::version), resolved_config_json(config)};
}

}  // namespace fg
