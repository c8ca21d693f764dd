#pragma once
// The fold angle: a mesh-scale crimping indicator (issue 8). The paper's fibre net has no
// bending stiffness, so on closure the leaflets crimp, folding sharply from one element to
// the next (Sections 3.2.2 and 4, Fig. 14). The fold angle measures that fold per element:
//
//   n_E   = unit((X_a3 - X_a1) x (X_b3 - X_b1))          the element's fibre-chord normal
//   fold_E = max over neighbours F of E in E's region of  angle(n_E, n_F)   [deg, 0..180]
//
// with angle(n, m) = atan2(|n x m|, n . m) (accurate at small and near-180 angles). Two
// elements are neighbours when they share an edge-midpoint point (a1, a3, b1 or b3: Eq. 6
// shares them between neighbouring quads). fibregen orients each surface consistently
// (checks/mesh_checks), so a flat sheet has fold 0 and a sheet folded back on itself 180.
// An element without a neighbour in its region, or whose fibres are parallel at that frame
// (n_E undefined), has fold 0.

#include "network/network.hpp"

#include <vector>

namespace fg {

// Same-region neighbours of every element, compressed-row: the neighbours of element k are
// adjacent[offset[k] .. offset[k+1]), in increasing order, without k itself. Built once per
// network (the topology does not change from frame to frame).
struct ElementNeighbours {
  std::vector<Index> offset, adjacent;
};

// Point and region indices must be in range (build_post_model checks them first).
ElementNeighbours element_neighbours(const Network& network);

// At positions X (3 x #points): every element's unit normal n_E (zero where undefined) and
// its fold angle [deg]. Both outputs are resized to #elements, their memory reused from
// frame to frame (at 1e6 elements, fresh arrays cost more in page faults than the work).
void fold_angles_deg(const Network& network, const ElementNeighbours& neighbours,
                     const Eigen::Matrix3Xd& X, std::vector<Eigen::Vector3d>& normal,
                     std::vector<double>& fold);

// Fold angles above this count as a crimp in summary.json's "fraction_above_30".
inline constexpr double fold_angle_crimp_deg = 30.0;

// Statistics of the fold angles of one region (summary.json "fold_angle_deg").
struct FoldAngleStats {
  Index count = 0;               // elements; 0: the other members are meaningless
  double max = 0.0;              // [deg]
  double p95 = 0.0;              // 95th percentile, linear between order statistics
                                 // (numpy's default): x_(i) + f (x_(i+1) - x_(i)), i + f = 0.95 (count - 1)
  double mean = 0.0;             // [deg]
  double fraction_above = 0.0;   // of elements with fold > fold_angle_crimp_deg [-]
};

// `values` is taken by value: the percentile reorders it.
FoldAngleStats fold_angle_stats(std::vector<double> values);

}  // namespace fg
