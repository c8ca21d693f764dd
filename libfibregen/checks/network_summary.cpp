#include "checks/network_summary.hpp"


#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace fg {
namespace {

// The owner of one segment, without segment_owners' table over all of them.
std::string owner_of(const Network& network, Index segment) {
  for (const Chord& c : network.chords)
    if (std::find(c.segments.begin(), c.segments.end(), segment) != c.segments.end())
      return fmt::format("chord '{}'", c.name);
  const Segment& g = network.segments[static_cast<std::size_t>(segment)];
  for (const Element& e : network.elements) {
    const bool has_i = std::find(e.points.begin(), e.points.end(), g.i) != e.points.end();
    const bool has_j = std::find(e.points.begin(), e.points.end(), g.j) != e.points.end();
    if (has_i && has_j) return fmt::format("region '{}'", network.regions[static_cast<std::size_t>(e.region)].name);
  }
  return "no region";
}

}  // namespace

NetworkSummary summarize_network(const Network& network) {
  NetworkSummary s;
  s.points = network.num_points();
  s.segments = static_cast<Index>(network.segments.size());
  s.elements = static_cast<Index>(network.elements.size());
  s.chords = static_cast<Index>(network.chords.size());
  s.tethers = static_cast<Index>(network.tethers.size());
  s.region_area.assign(network.regions.size(), 0.0);
  for (const Element& e : network.elements) s.region_area[static_cast<std::size_t>(e.region)] += e.area;
  if (!network.segments.empty()) {
    s.min_stiffness = s.min_rest_length = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < network.segments.size(); ++k) {
      const Segment& g = network.segments[k];
      s.min_stiffness = std::min(s.min_stiffness, g.stiffness);
      s.min_rest_length = std::min(s.min_rest_length, g.rest_length);
      s.max_rest_length = std::max(s.max_rest_length, g.rest_length);
      if (g.stiffness > s.max_stiffness) {
        s.max_stiffness = g.stiffness;
        s.stiffest_segment = static_cast<Index>(k);
      }
    }
    s.stiffest_owner = owner_of(network, s.stiffest_segment);
  }
  for (const Tether& t : network.tethers) s.max_tether_stiffness = std::max(s.max_tether_stiffness, t.stiffness);
  s.beams = static_cast<Index>(network.beams.size());
  if (!network.beams.empty()) {
    s.min_beam_stiffness = std::numeric_limits<double>::infinity();
    for (const Beam& b : network.beams) {
      s.min_beam_stiffness = std::min(s.min_beam_stiffness, b.stiffness);
      s.max_beam_stiffness = std::max(s.max_beam_stiffness, b.stiffness);
    }
  }
  return s;
}

std::vector<std::string> summary_lines(const Network& network, const NetworkSummary& s) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("{} points, {} segments, {} elements, {} chords, {} tethers{}", s.points, s.segments,
                              s.elements, s.chords, s.tethers,
                              s.beams > 0 ? fmt::format(", {} beams", s.beams) : std::string()));
  for (std::size_t r = 0; r < network.regions.size(); ++r)
    lines.push_back(fmt::format("region '{}': area {:.6g} m^2 (material '{}')", network.regions[r].name,
                                s.region_area[r],
                                network.materials[static_cast<std::size_t>(network.regions[r].material)].name));
  if (s.stiffest_segment >= 0) {
    lines.push_back(fmt::format("segment stiffness {:.6g} .. {:.6g} N/m, rest length {:.6g} .. {:.6g} m",
                                s.min_stiffness, s.max_stiffness, s.min_rest_length, s.max_rest_length));
    const Segment& g = network.segments[static_cast<std::size_t>(s.stiffest_segment)];
    lines.push_back(fmt::format("stiffest spring: segment {} (points {}-{}, {}), s = {:.6g} N/m, rest length {:.6g} m",
                                s.stiffest_segment, g.i, g.j, s.stiffest_owner, g.stiffness, g.rest_length));
  }
  if (s.tethers > 0) lines.push_back(fmt::format("stiffest tether {:.6g} N/m", s.max_tether_stiffness));
  // A chain of beams k_b/2 |X_i - 2 X_k + X_j|^2 at every point has its stiffest mode (the
  // zigzag) at 16 k_b: that, not k_b, is what competes with s_max for an explicit time step.
  if (s.beams > 0)
    lines.push_back(fmt::format("bending beam stiffness {:.6g} .. {:.6g} N/m "
                                "(stiffest zigzag mode 16 k_b = {:.6g} N/m)",
                                s.min_beam_stiffness, s.max_beam_stiffness, 16 * s.max_beam_stiffness));
  return lines;
}

}  // namespace fg
