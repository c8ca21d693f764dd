#pragma once
// Builders of the force models of one network placed in a scene: its points start at
// `point_offset` in the global position array (several structures are concatenated) and
// are translated by `translate`. The builders return null for an empty set, so ForceSum
// skips what a network does not have.

#include "forces/beam_forces.hpp"
#include "forces/pressure_load.hpp"
#include "forces/spring_forces.hpp"
#include "forces/tether_forces.hpp"
#include "network/network.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ib {

struct Placement {
  fg::Index point_offset = 0;
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();  // [m]
};

// All the network's segments (leaflet fibres and chords) as one SpringForces.
std::unique_ptr<SpringForces> make_springs(const fg::Network& net, const Placement& at = {});

// The network's tethers; anchors move with the placement.
std::unique_ptr<TetherForces> make_tethers(const fg::Network& net, const Placement& at = {});

// The network's bending beams (fibregen's "bending"; none in the paper's model).
std::unique_ptr<BeamForces> make_beams(const fg::Network& net, const Placement& at = {});

// A pressure load on the elements of the named region. Throws fg::InputError naming the
// region and the ones that exist if the network has no such region.
std::unique_ptr<PressureLoad> make_pressure_load(const fg::Network& net, const std::string& region,
                                                 const PressureRamp& ramp, PressureSide side,
                                                 PressureSplit split, const Placement& at = {});

// Which points of a structure are held in place by direct forcing (IbParams::direct_forcing,
// scene key structures[i].hold) instead of by springs:
//   none      none (the default)
//   tethered  the tethered points, at their anchors: their tethers are removed
//   all       every point (a rigid wall, e.g. a valve housing): its tethers are removed,
//             and the segments between two held points, which could never stretch, and
//             the beams all of whose points are held
enum class Hold { none, tethered, all };

// Removes from `net` the springs that holding makes redundant (above) and returns the held
// points (network indices, increasing). Tethered points are moved onto their anchors.
std::vector<fg::Index> apply_hold(fg::Network& net, Hold hold);

// Removes the segments and tethers of stiffness >= stiffer_than [N/m] (those a scene's
// "semi_implicit" block treats semi-implicitly: they set no explicit time-step limit).
void drop_springs_stiffer_than(fg::Network& net, double stiffer_than);

// The network's points, placed: 3 x #points [m].
Eigen::Matrix3Xd placed_points(const fg::Network& net, const Placement& at = {});

}  // namespace ib
