#pragma once
// The per-frame quantities of ibpost (docs/ibpost.md): for every element the rebuilt quad
// (Eqs. 7-8), its area and normal, the surface strain (Appendix A, convected base vectors),
// the fibre measures (Section 2.3.1), the fold angle against its neighbours (fold_angle.hpp,
// issue 8); for every segment its stretch and force.
// Structure of arrays, element k / segment k in network order.

#include "post/post_model.hpp"

#include <array>
#include <vector>

namespace fg {

struct ElementFields {
  std::vector<QuadNodes> nodes;         // rebuilt N1..N4 [m]
  std::vector<QuadNodes> displacement;  // nodes - reference nodes [m]
  std::vector<Eigen::Vector3d> normal;  // unit normal n_E [-]
  std::vector<double> area;             // |vector area| A_E [m^2]
  std::vector<std::array<double, 6>> green_strain;  // Cartesian E: xx yy zz xy yz xz [-]
  std::vector<double> principal_green_strain;       // E1 [-]
  std::vector<double> principal_green_strain_2;     // E2 [-]
  std::vector<double> principal_stretch;            // sqrt(1 + 2 E1) [-]
  std::vector<double> principal_eng_strain;         // principal_stretch - 1 [-]
  std::vector<Eigen::Vector3d> principal_direction;  // unit, deformed surface [-]
  // Per fibre (0: a1-c-a3, 1: b1-c-b3):
  std::array<std::vector<double>, 2> fibre_stretch, fibre_strain, fibre_force, fibre_piola;
  std::vector<Eigen::Vector3d> fibre_normal;  // unit (a3 - a1) x (b3 - b1), fold_angle.hpp [-]
  std::vector<double> fold_angle_deg;         // largest angle to a same-region neighbour [deg]
  // Per spring (a1-c, c-a3, b1-c, c-b3):
  std::array<std::vector<double>, 4> segment_stretch;

  std::size_t size() const { return area.size(); }
};

struct SegmentFields {
  std::vector<double> length;   // [m]
  std::vector<double> stretch;  // length / rest length [-]
  std::vector<double> force;    // s (length - rest length) [N], tension > 0
  std::vector<double> stress;   // chord segments: force / chord area [Pa]; leaflet: 0
};

// The scalar element quantities under their output names (VTK cell arrays, summary.json),
// in a fixed order. The pointers refer into `f`.
struct NamedField {
  const char* name;
  const char* unit;
  const std::vector<double>* values;
};
std::vector<NamedField> scalar_fields(const ElementFields& f);
// scalar_fields() less the four segment stretches (fibres.vtp has them per segment).
std::vector<NamedField> surface_fields(const ElementFields& f);

// X: 3 x #points, the positions of the frame (same point count as the network). The
// overloads with an output argument reuse its memory from frame to frame: at 1e6 elements,
// first-touch page faults of fresh arrays cost as much as the arithmetic.
void compute_element_fields(const PostModel& model, const Eigen::Matrix3Xd& X, ElementFields& out);
void compute_segment_fields(const PostModel& model, const Eigen::Matrix3Xd& X, SegmentFields& out);
ElementFields compute_element_fields(const PostModel& model, const Eigen::Matrix3Xd& X);
SegmentFields compute_segment_fields(const PostModel& model, const Eigen::Matrix3Xd& X);

}  // namespace fg
