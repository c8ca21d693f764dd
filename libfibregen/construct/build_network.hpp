#pragma once
// Fibre network construction from a checked quad mesh (Section 2.2 of the paper):
//  - surfaces (Eq. 6): per quad E the edge midpoints a1, a3, b1, b3 (shared with the
//    neighbours) and the centre c; four segments a1-c, c-a3, b1-c, c-b3 with stiffness
//    s = 2 E h A_E / l^2 and rest length l/2, l = |a3 - a1| (resp. |b3 - b1|) the whole
//    fibre; the element table with A_E and (alpha, beta, gamma) of Eq. 7.
//  - beams (beyond the paper, issue 8): bending along the fibre lines of regions with
//    "bending" > 0 (construct/beam_network.cpp);
//  - chords: physical curves matching the config's chord keys (construct/chord_network.cpp);
//  - tethers: every network point on a tethered group (construct/tether_network.cpp).
// The mesh must have passed check_and_repair_mesh (no degenerate or non-manifold elements).

#include "construct/fibregen_config.hpp"
#include "mesh/quad_mesh.hpp"
#include "network/network.hpp"

#include <string>
#include <vector>

namespace fg {

// Throws InputError (naming the config file and the group) for surfaces without a material,
// config keys naming no group, and bad chords; warnings are appended to `warnings`.
// network.source is left for the caller (make_network_source).
Network build_network(const QuadMesh& mesh, const FibregenConfig& config, std::vector<std::string>& warnings);

// source = {mesh file name, sha256 of its bytes, "fibregen <version>", resolved config}.
Source make_network_source(const std::filesystem::path& mesh_file, const FibregenConfig& config);

}  // namespace fg
