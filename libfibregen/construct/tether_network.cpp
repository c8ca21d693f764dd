// Tethers (Section 2.2): "Fixed boundary conditions are easily implemented by attaching the
// tethering fibres to the elastic fibre points, which are required to be spatially
// constrained." Every network point on a tethered group gets one tether anchored at its
// initial position: on a curve, the points at the midpoints of its line elements (leaflet
// edge midpoints, chord points) and at its nodes (chord ends); on a physical point, the
// point there (a papillary point); on a surface, all its element points. A point on several
// tethered groups keeps the stiffest tether.
#include "construct/network_builder.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace fg {

void add_tether_network(NetworkBuilder& b) {
  const QuadMesh& mesh = b.mesh;
  enum class Kind { surface, curve, point };
  struct Group {
    Kind kind;
    std::size_t index;
  };
  std::vector<std::string> names;
  std::vector<Group> groups;
  for (std::size_t s = 0; s < mesh.surface_names.size(); ++s)
    if (b.region_of_surface[s] >= 0) {
      names.push_back(mesh.surface_names[s]);
      groups.push_back({Kind::surface, s});
    }
  for (std::size_t c = 0; c < mesh.curves.size(); ++c) {
    names.push_back(mesh.curves[c].name);
    groups.push_back({Kind::curve, c});
  }
  for (std::size_t p = 0; p < mesh.points.size(); ++p) {
    names.push_back(mesh.points[p].name);
    groups.push_back({Kind::point, p});
  }
  std::vector<std::string> patterns;
  for (const auto& t : b.config.tethers) patterns.push_back(t.pattern);
  const std::vector<int> rule = match_rules(patterns, names, "tethers", "group", b.config.file, b.warnings);

  std::vector<double> stiffness(b.points.size(), 0.0);  // 0: not tethered
  b.clamped_point.assign(b.points.size(), 0);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (rule[g] < 0) continue;
    const TetherRule& tether_rule = b.config.tethers[static_cast<std::size_t>(rule[g])];
    const double k = tether_rule.stiffness;
    std::size_t found = 0;
    auto tether = [&](Index p) {
      if (p < 0) return;
      ++found;
      stiffness[static_cast<std::size_t>(p)] = std::max(stiffness[static_cast<std::size_t>(p)], k);
      if (tether_rule.clamp) b.clamped_point[static_cast<std::size_t>(p)] = 1;
    };
    auto node = [&](MeshIndex n) { tether(b.node_point[static_cast<std::size_t>(n)]); };
    switch (groups[g].kind) {
      case Kind::surface: {
        const Index region = b.region_of_surface[groups[g].index];
        for (const Element& e : b.network.elements)
          if (e.region == region)
            for (Index p : e.points) tether(p);
        break;
      }
      case Kind::curve:
        for (const auto& l : mesh.curves[groups[g].index].lines) {
          tether(b.edge_point.find(l[0], l[1]));
          node(l[0]);
          node(l[1]);
        }
        break;
      case Kind::point:
        for (MeshIndex n : mesh.points[groups[g].index].nodes) node(n);
        break;
    }
    if (found == 0)
      b.warnings.push_back(fmt::format("{}: tethers.\"{}\": group '{}' holds no network point (a fibre point lies "
                                       "at edge midpoints, element centres and chord ends only); nothing tethered",
                                       b.config.file, b.config.tethers[static_cast<std::size_t>(rule[g])].pattern,
                                       names[g]));
  }
  for (std::size_t p = 0; p < stiffness.size(); ++p)
    if (stiffness[p] > 0) b.network.tethers.push_back({static_cast<Index>(p), b.points[p], stiffness[p]});
}

}  // namespace fg
