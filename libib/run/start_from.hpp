#pragma once
// A start taken from an earlier run (`"static": {"start_from": RESULTS}`): the displacements
// of that run's last frame, carried over to this scene's points, which may belong to other
// meshes of the same structures (a coarser mesh solved first: a two-level static solve; or
// the previous design of a valve being iterated on). The transfer is a guess for the
// pseudo-transient solve to start from, not a result: it only has to be close.
//
// Each point takes the displacement of the earlier network's points of its own kind near it
// in the reference configuration (both networks as their scenes placed them): leaflet points
// from points of the region of the same name, free chord points from the chord of the same
// name, so that two leaflets a gap apart never mix. Weights: Wendland's C2 function of the
// distance within `radius`, normalised (a smooth, compactly supported average; exact for a
// uniform displacement and where a point coincides with an earlier one).

#include "network/network.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace ib {

// The kind of each point of a network: "region:<name>" for the points of an element,
// "chord:<name>" for chord points in no element, "" for the rest.
std::vector<std::string> point_kinds(const fg::Network& net);

// Displacements at the points to_X (3 x M) from the displacements from_U at from_X
// (3 x N), points of the same kind only, within `radius` [m] (the nearest point of that
// kind where none is that close). Throws std::invalid_argument naming the kind when a kind
// of to_kinds has no point among from_kinds.
Eigen::Matrix3Xd transfer_displacements(const Eigen::Matrix3Xd& from_X, const Eigen::Matrix3Xd& from_U,
                                        const std::vector<std::string>& from_kinds, const Eigen::Matrix3Xd& to_X,
                                        const std::vector<std::string>& to_kinds, double radius);

// The start positions for the structures `to` (placed networks, in scene order; their
// points are the columns of to_X) from the results folder `results`: its run.json lists as
// many structures, matched in order, and its last frame holds their positions. The radius
// is the mean rest length of each earlier network's segments (so a point averages the few
// earlier points nearest to it; docs/benchmarks.md "A start from a coarser mesh" has the
// radii tried on the mitral valve). Throws fg::InputError
// naming `scene_file`, the folder and what does not fit.
Eigen::Matrix3Xd start_from_results(const std::filesystem::path& scene_file, const std::filesystem::path& results,
                                    const std::vector<const fg::Network*>& to, const Eigen::Matrix3Xd& to_X);

}  // namespace ib
