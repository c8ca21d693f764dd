// Chordae (Section 2.2): "The chordae emanate from the papillary point, attach to the leaflet
// edge and continue through the leaflets to the valve annulus", and "each fibre point on a
// chord shares identical spatial coordinates with a fibre point on the leaflet".
//
// A chord is a physical curve: a chain of line elements n0-n1-...-nK. Its points are the
// midpoints of its line elements, in path order; a line element that is an edge of a
// surface quad contributes the leaflet's own edge-midpoint point (same id), one outside the
// leaflet a point of the chord's own. A path end that is not a corner of any quad (the
// papillary point) is a point too, so it can be tethered. Mesh nodes on the leaflet are never
// chord points: they are not fibre points of the leaflet (Eq. 6 uses only midpoints and
// centres), so the chord joins the leaflet's midpoint chain directly. Consecutive points are
// joined by segments of stiffness E_c A_c / l_seg and rest length l_seg; then
// sum s l^2 = E_c A_c L with L the length of the chord's polyline.
#include "construct/network_builder.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

namespace fg {
namespace {

std::string at(const QuadMesh& mesh, MeshIndex n) {
  const auto x = mesh.nodes.col(n);
  return fmt::format("node {} at ({:.6g}, {:.6g}, {:.6g}) m", n, x[0], x[1], x[2]);
}

// The curve's nodes in path order, starting at the end off the leaflet if there is one.
std::vector<MeshIndex> ordered_path(const NetworkBuilder& b, const CurveGroup& curve, const std::string& where) {
  std::unordered_map<MeshIndex, std::vector<MeshIndex>> next;
  for (const auto& l : curve.lines) {
    if (l[0] == l[1]) throw InputError(fmt::format("{}: a line element has both ends at {}", where, at(b.mesh, l[0])));
    next[l[0]].push_back(l[1]);
    next[l[1]].push_back(l[0]);
  }
  std::vector<MeshIndex> ends;
  for (const auto& [n, nb] : next) {
    if (nb.size() > 2)
      throw InputError(fmt::format("{}: is not one connected path: {} line elements meet at {}", where,
                                   nb.size(), at(b.mesh, n)));
    if (nb.size() == 1) ends.push_back(n);
  }
  if (ends.empty()) throw InputError(fmt::format("{}: is not one connected path: it is a closed loop", where));
  std::sort(ends.begin(), ends.end());
  MeshIndex start = ends.front();
  for (MeshIndex e : ends)
    if (!b.node_on_surface[static_cast<std::size_t>(e)]) {
      start = e;
      break;
    }
  std::vector<MeshIndex> path{start};
  MeshIndex previous = -1, current = start;
  while (true) {
    const auto& nb = next[current];
    const auto it = std::find_if(nb.begin(), nb.end(), [&](MeshIndex m) { return m != previous; });
    if (it == nb.end() || (nb.size() == 1 && previous >= 0)) break;
    previous = current;
    current = *it;
    path.push_back(current);
  }
  if (path.size() != curve.lines.size() + 1)
    throw InputError(fmt::format("{}: is not one connected path: it has {} line elements, but the path from {} "
                                 "covers only {}", where, curve.lines.size(), at(b.mesh, start), path.size() - 1));
  return path;
}

void add_chord(NetworkBuilder& b, const CurveGroup& curve, const ChordRule& rule) {
  const std::string where = fmt::format("{}: chord '{}' (chords.\"{}\")", b.config.file, curve.name, rule.pattern);
  if (curve.lines.empty()) throw InputError(fmt::format("{}: has no line elements", where));
  const std::vector<MeshIndex> path = ordered_path(b, curve, where);

  Chord chord{curve.name, rule.E, rule.area, {}, {}};
  auto node_point = [&](MeshIndex n) {
    Index& p = b.node_point[static_cast<std::size_t>(n)];
    if (p < 0) p = b.add_point(b.mesh.nodes.col(n));  // shared by chords meeting there
    return p;
  };
  std::size_t on_leaflet = 0;
  if (!b.node_on_surface[static_cast<std::size_t>(path.front())]) chord.points.push_back(node_point(path.front()));
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const MeshIndex n1 = path[k], n2 = path[k + 1];
    const auto [p, inserted] = b.edge_point.try_emplace(n1, n2, static_cast<Index>(b.points.size()));
    if (inserted) {
      b.points.push_back((b.mesh.nodes.col(n1) + b.mesh.nodes.col(n2)) / 2);
      if (b.node_on_surface[static_cast<std::size_t>(n1)] && b.node_on_surface[static_cast<std::size_t>(n2)])
        b.warnings.push_back(fmt::format("{}: its line element {}-{} joins two leaflet nodes but is no element "
                                         "edge; its midpoint is a chord point of its own", where, n1, n2));
    }
    if (p < b.surface_points) ++on_leaflet;
    chord.points.push_back(p);
  }
  if (!b.node_on_surface[static_cast<std::size_t>(path.back())]) chord.points.push_back(node_point(path.back()));
  if (on_leaflet == 0)
    throw InputError(fmt::format("{}: touches no leaflet: none of its {} line elements is an edge of a surface "
                                 "element (a chord must run along leaflet element edges)", where, curve.lines.size()));

  for (std::size_t k = 0; k + 1 < chord.points.size(); ++k) {
    const Index i = chord.points[k], j = chord.points[k + 1];
    const double l = (b.points[static_cast<std::size_t>(j)] - b.points[static_cast<std::size_t>(i)]).norm();
    if (!(l > 0))
      throw InputError(fmt::format("{}: points {} and {} coincide (a zero-length chord segment)", where, i, j));
    chord.segments.push_back(b.add_segment(i, j, rule.E * rule.area / l, l));
  }
  b.network.chords.push_back(std::move(chord));
}

}  // namespace

void add_chord_network(NetworkBuilder& b) {
  std::vector<std::string> patterns, names;
  for (const auto& c : b.config.chords) patterns.push_back(c.pattern);
  for (const auto& c : b.mesh.curves) names.push_back(c.name);
  const std::vector<int> rule = match_rules(patterns, names, "chords", "curve", b.config.file, b.warnings);
  for (std::size_t c = 0; c < names.size(); ++c)
    if (rule[c] >= 0) add_chord(b, b.mesh.curves[c], b.config.chords[static_cast<std::size_t>(rule[c])]);
}

}  // namespace fg
