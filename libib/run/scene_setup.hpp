#pragma once
// Setting a scene up: its networks read and placed (X' = R X + t, anchors too), their
// points concatenated in scene order, and the force models the scene needs (springs,
// tethers, pressure loads) summed into one ForceSum. Models a scene does not use are
// never built.

#include "forces/force_sum.hpp"
#include "integrators/stiff_springs.hpp"
#include "network/network.hpp"
#include "run/stable_dt.hpp"
#include "scene/scene.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ib {

struct PlacedStructure {
  std::filesystem::path file;
  fg::Network net;         // placed: points and tether anchors in box coordinates
  fg::Index offset = 0;    // index of its first point in the scene's point array
};

struct SceneSetup {
  std::vector<PlacedStructure> structures;
  Eigen::Matrix3Xd X;  // all points, 3 x #points [m]
  ForceSum forces;
  StiffestSprings springs;  // the stiffest segment and tether: stable dt and blow-up message (run/stable_dt.hpp)
  // Points held by direct forcing (structures[i].hold), scene indices, increasing; their
  // redundant springs are not in `forces` (forces/network_forces.hpp apply_hold).
  std::vector<fg::Index> held_points;
  // The springs the scene's "semi_implicit" block makes semi-implicit (scene indices; empty
  // when off). They are in `forces` like every spring, but not in `springs`.
  StiffSprings stiff;
};

// Reads the networks (fg::read_network) and builds the force models. Throws
// fg::InputError (naming the scene file and key) for a load on a region no network has.
SceneSetup setup_scene(const Scene& scene);

// The rigid placement of one structure applied to a network (points and tether anchors).
void place_network(fg::Network& net, const StructureSpec& spec);

}  // namespace ib
