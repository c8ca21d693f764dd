#pragma once
// The time-step limit of the explicit IB scheme (docs/stability.md). The structure is
// advanced explicitly (the forces of Eq. 2 are evaluated at the predicted X^{n+1/2}), so
// the stiffest spring s_max sets the step: a fibre point carries about a grid cell of fluid,
// mass ~ rho h^3, and the step must resolve the period of that mass on the spring,
//     dt_s = C_s(kernel) sqrt(rho h^3 / s_max),
// with C_s fitted per kernel from the stress test tests/libib/run/test_stability.cpp.
// Viscosity is Crank-Nicolson (implicit) and never limits the step by itself; where the
// fluid is so viscous that it damps the point within a step (dt >> rho h^2 / mu) the
// point relaxes like dX/dt = -s X / (c mu h) and the limit becomes the larger
//     dt_v = C_v(kernel) mu h / s_max,
// so the estimate is max(dt_s, dt_v) (viscosity only ever helps).

#include "kernels/kernel_type.hpp"
#include "network/network.hpp"

#include <string>

namespace ib {

// The stiffest spring of one network (segments and tethers).
struct StiffSpring {
  std::string what;        // e.g. "segment 12 (points 40-41) of sphere.json" / "tether 3 (point 7) of ..."
  double stiffness = 0.0;  // [N/m]
};

// The stiffest segment or tether of `net`; `name` names the network in `what`. Zero
// stiffness and an empty `what` for a network without springs.
StiffSpring stiffest_spring(const fg::Network& net, const std::string& name);

struct StableDt {
  double inertial = 0.0;  // dt_s = C_s sqrt(rho h^3 / s_max) [s]
  double viscous = 0.0;   // dt_v = C_v mu h / s_max [s]
  double dt = 0.0;        // max(inertial, viscous) [s]; +inf without springs
  double c_s = 0.0, c_v = 0.0;  // the kernel's constants
  std::string formula;    // how dt came about, with the numbers
};

// The fitted constants (docs/stability.md, "Fitted constants").
double inertial_constant(KernelType kernel);
double viscous_constant(KernelType kernel);

// The estimate for density rho [kg/m^3], viscosity mu [Pa s], grid spacing h [m] (the
// smallest of the three), the kernel and the stiffest spring s_max [N/m].
StableDt stable_dt(double rho, double mu, double h, KernelType kernel, double s_max);

}  // namespace ib
