#pragma once
// Internal to construct/: the state shared by the surface, beam, chord and tether stages of
// build_network, so that chords reuse the leaflet's edge-midpoint points, tethers find
// every point on a group and beams find each region's config rule.

#include "construct/fibregen_config.hpp"
#include "mesh/edge_map.hpp"
#include "mesh/quad_mesh.hpp"
#include "network/network.hpp"

#include <string>
#include <vector>

namespace fg {

struct NetworkBuilder {
  NetworkBuilder(const QuadMesh& m, const FibregenConfig& c, std::vector<std::string>& w)
      : mesh(m), config(c), warnings(w), edge_point(static_cast<std::size_t>(2 * m.num_quads() + 16)) {}

  const QuadMesh& mesh;
  const FibregenConfig& config;
  std::vector<std::string>& warnings;

  Network network;
  std::vector<Eigen::Vector3d> points;  // copied into network.points at the end
  EdgeMap edge_point;                   // mesh edge -> the network point at its midpoint
  Index surface_points = 0;             // points [0, surface_points) belong to surfaces
  std::vector<Index> node_point;        // mesh node -> network point at the node (chord ends), or -1
  std::vector<char> node_on_surface;    // mesh node is a corner of some quad
  std::vector<Index> region_of_surface; // QuadMesh surface -> network region, or -1 (no quads)
  std::vector<std::size_t> rule_of_region;  // network region -> index into config.surfaces
  std::vector<char> clamped_point;          // point is on a tether group with "clamp" (tether stage)

  Index add_point(const Eigen::Vector3d& x) {
    points.push_back(x);
    return static_cast<Index>(points.size()) - 1;
  }
  Index add_segment(Index i, Index j, double stiffness, double rest_length) {
    network.segments.push_back({i, j, stiffness, rest_length});
    return static_cast<Index>(network.segments.size()) - 1;
  }
};

// Which rule applies to each group name: exact names before globs, then the first glob in
// the config's order; -1 where none does. An exact key naming no group throws InputError
// (section e.g. "surfaces"); a glob matching nothing is a warning.
std::vector<int> match_rules(const std::vector<std::string>& patterns, const std::vector<std::string>& names,
                             const std::string& section, const std::string& kind_of_group,
                             const std::string& config_file, std::vector<std::string>& warnings);

void add_surface_network(NetworkBuilder& b);
// Bending beams along the fibre lines of regions with "bending" > 0 (issue 8,
// construct/beam_network.cpp); after add_surface_network, before points are added elsewhere.
void add_beam_network(NetworkBuilder& b);
void add_chord_network(NetworkBuilder& b);
void add_tether_network(NetworkBuilder& b);
// Clamped edges for the bending beams (tether groups with "clamp"; construct/beam_network.cpp);
// after add_tether_network, as it adds tethered points.
void add_clamp_beams(NetworkBuilder& b);

}  // namespace fg
