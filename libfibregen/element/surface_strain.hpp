#pragma once
// Surface strain of an element from its fibre points (Section 2.3.1 and Appendix A).
//
// Convected base vectors. Appendix A builds covariant base vectors along the two fibres of
// the element, undeformed g_alpha (Eq. 9) and deformed G_alpha (Eq. 10), and the strain
//   E~_ab = (G_a . G_b - g_a . g_b) / 2,   eps = E~_mn g^m (x) g^n.
// As printed, Eqs. 9-10 normalise both sets to unit length; then G_aa = g_aa = 1 and every
// normal strain along a fibre vanishes identically, leaving only the change of the angle
// between the fibres. We therefore do NOT normalise: g_alpha and G_alpha are the same
// material vectors before and after the deformation (convected), scaled by the same
// undeformed length, which makes E the exact Green-Lagrange strain of any affine map.
//
// Which vector: half the fibre's chord, (p^3 - p^1)/2, i.e. g_1 = (a3 - a1)/2 and
// g_2 = (b3 - b1)/2. In the state built by Eq. 6 the centre c is the midpoint of both
// fibres, so this equals Eq. 9's p^2 - p^1 exactly; after deformation c moves on its own, and
// the chord over both segments avoids the alternating half-segment strains of tapered
// elements (docs/ibpost.md). The centre's kink shows up in the fibre measures instead.
//
// The third base vector is the unit normal (g_3 = g_1 x g_2 / |...|, G_3 likewise), so
// E~_a3 = E~_33 = 0 and the strain lives in the tangent plane. The principal values are the
// eigenvalues of the in-plane tensor, E1 >= E2 (the roots of det[(2 eps + 1) - C 1] = 0 of
// Section 2.3.1 are 1 + 2 E1, 1 + 2 E2 and the normal's 1; we report E1 even when it is
// negative, where the cubic's largest root would be the normal's 1).

#include "element/quad_reconstruction.hpp"

#include <Eigen/Core>

namespace fg {

struct SurfaceStrain {
  // Green-Lagrange strain in Cartesian components (referred to the undeformed configuration),
  // symmetric, zero along the undeformed normal [-].
  Eigen::Matrix3d green = Eigen::Matrix3d::Zero();
  double principal_green = 0.0;    // E1, the largest in-plane eigenvalue [-]
  double principal_green_2 = 0.0;  // E2 <= E1 [-]
  // Unit direction of E1 carried to the deformed surface (v^a G_a / |v^a G_a|).
  Eigen::Vector3d principal_direction = Eigen::Vector3d::UnitX();
};

// The two convected base vectors (p^3 - p^1)/2 of the fibres of an element, as columns.
Eigen::Matrix<double, 3, 2> convected_base_vectors(const ElementPoints& p);

// Appendix A with convected base vectors. `reference` is the undeformed state (the network's
// points), `current` the deformed one. Requires a non-degenerate reference element (fibres
// not parallel); a degenerate deformed one is fine.
SurfaceStrain surface_strain(const ElementPoints& reference, const ElementPoints& current);

// Principal stretch sqrt(1 + 2 E) of a principal Green-Lagrange strain E (>= -1/2).
double stretch_from_green(double E);

}  // namespace fg
