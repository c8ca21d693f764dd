#pragma once
// The Taylor-Green vortex: an exact decaying solution of the incompressible Navier-Stokes
// equations on the periodic box, used as a named initial field and as the reference of the
// convergence tests. In the plane of the axes (a, b) (the two axes other than `normal`),
// with k_a = 2 pi / L_a, k_b = 2 pi / L_b and E(t) = exp(-nu (k_a^2 + k_b^2) t):
//
//   u_a =  U sin(k_a x_a) cos(k_b x_b) E
//   u_b = -U (k_a / k_b) cos(k_a x_a) sin(k_b x_b) E,    u_normal = 0
//   p   =  rho U^2 / 4 [cos(2 k_a x_a) + (k_a / k_b)^2 cos(2 k_b x_b)] E^2
//
// (vorticity is a function of the stream function, so u.grad u is a gradient and balances
// grad p; viscosity alone decays the vortex). With a uniform drift V (Galilean invariance)
// u(x, t) = V + u_TG(x - V t, t) and p(x, t) = p_TG(x - V t, t) are exact as well; the drift
// makes the convective term matter (without it u.grad u is a pure gradient, projected away).

#include "grid/field.hpp"
#include "grid/grid.hpp"

#include <array>

namespace ib {

struct TaylorGreen {
  double amplitude = 1.0;  // U [m/s]
  int normal = 2;          // the axis the vortex does not depend on (0, 1 or 2)
  std::array<double, 3> drift{0.0, 0.0, 0.0};  // uniform background velocity V [m/s]
};

// The exact velocity at the grid nodes at time t for kinematic viscosity nu [m^2/s].
VectorField taylor_green_velocity(const Grid& grid, const TaylorGreen& tg, double nu, double t);
// The exact pressure [Pa] at the grid nodes (zero mean).
ScalarField taylor_green_pressure(const Grid& grid, const TaylorGreen& tg, double rho, double nu,
                                  double t);

}  // namespace ib
