#pragma once
// Test reference, independent of the Newton solver: the clamped circular membrane of
// radial and hoop linear fibres (the continuum limit of a polar fibre net) under a follower
// pressure, by the large-deformation axisymmetric ODE solved by shooting.
//
// Reference radius R in (0, a]; deformed meridian (r(R), z(R)); fibre tensions per unit
// reference length T_r = E h (lambda_r - 1), T_theta = E h (r/R - 1) (linear springs,
// nu = 0, no shear stiffness); pressure p on the CURRENT area along the normal. With
// H = R T_r cos(phi) and V = R T_r sin(phi) (phi the meridian slope):
//   V = -p r^2 / 2                      (vertical balance of the cap inside R),
//   H' = T_theta + p r z',   r' = lambda_r cos(phi),   z' = lambda_r sin(phi),
// from an isotropic stretch lambda_0 at the centre, shooting lambda_0 until r(a) = a.
// This models linear fibres and a follower load: the paper's fibre net, not an
// St.Venant-Kirchhoff shell (DESIGN.md: ~6-7 % apart) nor a dead load (~8 %).

namespace ib::test {

struct MembraneSolution {
  double centre_deflection = 0.0;  // z(0) - z(a) [m]
  double centre_stretch = 0.0;     // lambda_0
};

// a [m], E h [N/m], p [Pa]; steps: RK4 steps over (0, a].
MembraneSolution clamped_circle_follower(double a, double Eh, double p, int steps = 20000);

}  // namespace ib::test
