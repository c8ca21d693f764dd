#pragma once
// Element reconstruction from fibre points (Section 2.3, Eqs. 7-8 of the paper).
//
// A quad's four midpoints and centre do not fix its nodes, so each element stores
// (alpha, beta, gamma) with
//   N1 = c + alpha (a1 - c) + beta (b1 - c) + gamma ((a1 - c) x (b1 - c))      (Eq. 7)
// and the other nodes follow from the midpoints (Eq. 8):
//   N2 = 2 a1 - N1,  N4 = 2 b1 - N1,  N3 = 2 a3 - N4.
// gamma multiplies an unnormalised cross product, so it carries units of 1/length.

#include <Eigen/Core>

#include <array>

namespace fg {

// The five fibre points of an element in the order of Element::points.
struct ElementPoints {
  Eigen::Vector3d a1, a3, b1, b3, c;
};

using QuadNodes = std::array<Eigen::Vector3d, 4>;  // N1..N4, in order around the quad

// Eq. 6: the fibre points of a quad.
ElementPoints fibre_points_of_quad(const QuadNodes& N);

// Solves Eq. 7 for (alpha, beta, gamma) given the initial nodes. Requires a1-c and b1-c
// not parallel (a non-degenerate element).
Eigen::Vector3d reconstruction_coefficients(const QuadNodes& N);

// Eqs. 7-8: the nodes of the element from its (current) fibre points.
QuadNodes reconstruct_quad(const ElementPoints& p, const Eigen::Vector3d& recon);

// Vector area of a quad, (N3 - N1) x (N4 - N2) / 2: its norm is the area A_E (exact for a
// planar quad) and its direction the unit normal n_E, oriented by the node order.
Eigen::Vector3d quad_vector_area(const QuadNodes& N);

}  // namespace fg
