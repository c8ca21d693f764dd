#pragma once
// What ibpost needs from a network, prepared once and reused for every frame: each
// element's reference fibre points and rebuilt reference quad, the springs of its two
// fibres, its thickness, its same-region neighbours and reference fold angle, and for each
// segment the chord it belongs to.

#include "element/quad_reconstruction.hpp"
#include "network/network.hpp"
#include "post/fold_angle.hpp"

#include <array>
#include <string>
#include <vector>

namespace fg {

struct PostModel {
  const Network* network = nullptr;  // not owned; must outlive the model
  // Per element k (in network order):
  std::vector<ElementPoints> reference;  // fibre points at the network's positions (strains)
  // Displacements are measured from `origin` (3 x #points): the network's points, or the
  // first frame of a run, where ibsolve has placed the network (X' = R X + t, a rigid motion
  // that leaves the strains alone but not the displacements).
  Eigen::Matrix3Xd origin;
  std::vector<QuadNodes> reference_nodes;  // Eqs. 7-8 applied to the origin's fibre points
  // Springs a1-c, c-a3 (fibre 1), b1-c, c-b3 (fibre 2): indices into network->segments.
  std::vector<std::array<Index, 4>> springs;
  std::vector<double> thickness;  // h of the element's material [m]
  ElementNeighbours neighbours;   // same region, sharing an edge midpoint (fold_angle.hpp)
  // The fold angle at the network's points [deg]: a curved leaflet is folded a little
  // between its elements already (a few degrees at 0.5 mm), so crimping is the change.
  std::vector<double> reference_fold_angle_deg;
  // Per segment: index into network->chords, or -1 for a leaflet segment.
  std::vector<Index> segment_chord;
};

// The fibre points of element k at positions X (3 x #points).
ElementPoints element_points(const Element& e, const Eigen::Matrix3Xd& X);

// Throws InputError (prefixed with `where`, usually the network file) when an element's
// fibre springs are missing from the segment list, its reference shape is degenerate
// (parallel fibres) or its region/material is out of range.
PostModel build_post_model(const Network& network, const std::string& where);

// Measures displacements from X0 (3 x #points) instead of the network's points.
void set_displacement_origin(PostModel& model, const Eigen::Matrix3Xd& X0);

}  // namespace fg
