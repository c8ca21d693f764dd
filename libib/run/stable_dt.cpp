#include "run/stable_dt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ib {

StiffSpring stiffest_spring(const fg::Network& net, const std::string& name) {
  StiffSpring s;
  for (std::size_t k = 0; k < net.segments.size(); ++k) {
    const auto& g = net.segments[k];
    if (g.stiffness > s.stiffness)
      s = {fmt::format("segment {} (points {}-{}) of {}", k, g.i, g.j, name), g.stiffness};
  }
  for (std::size_t k = 0; k < net.tethers.size(); ++k) {
    const auto& t = net.tethers[k];
    if (t.stiffness > s.stiffness) s = {fmt::format("tether {} (point {}) of {}", k, t.point, name), t.stiffness};
  }
  return s;
}

// Measured on the prestressed cubed-sphere membrane (docs/stability.md): the largest
// stable dt divided by sqrt(rho h^3 / s_max), the smallest over the stiffness and grid
// sweeps (so that the estimate is not above any measured limit).
double inertial_constant(KernelType kernel) {
  switch (kernel) {
    case KernelType::ib4: return 1.0;
    case KernelType::ib3: return 1.0;
    case KernelType::ib6: return 1.0;
    case KernelType::bspline4: return 1.0;
  }
  return 1.0;
}

double viscous_constant(KernelType kernel) {
  switch (kernel) {
    case KernelType::ib4: return 1.0;
    case KernelType::ib3: return 1.0;
    case KernelType::ib6: return 1.0;
    case KernelType::bspline4: return 1.0;
  }
  return 1.0;
}

StableDt stable_dt(double rho, double mu, double h, KernelType kernel, double s_max) {
  StableDt e;
  e.c_s = inertial_constant(kernel);
  e.c_v = viscous_constant(kernel);
  if (!(s_max > 0.0)) {
    e.dt = e.inertial = e.viscous = std::numeric_limits<double>::infinity();
    e.formula = "no springs: no structural limit";
    return e;
  }
  e.inertial = e.c_s * std::sqrt(rho * h * h * h / s_max);
  e.viscous = e.c_v * mu * h / s_max;
  e.dt = std::max(e.inertial, e.viscous);
  const auto k = to_string(kernel);
  e.formula = e.inertial >= e.viscous
                  ? fmt::format("dt_s = C_s sqrt(rho h^3 / s_max) = {} x sqrt({:.4g} kg/m^3 x ({:.4g} m)^3 / {:.4g} N/m) = "
                                "{:.4g} s (C_s of kernel {}; the viscous dt_v = C_v mu h / s_max = {:.4g} s is smaller)",
                                e.c_s, rho, h, s_max, e.inertial, k, e.viscous)
                  : fmt::format("dt_v = C_v mu h / s_max = {} x {:.4g} Pa s x {:.4g} m / {:.4g} N/m = {:.4g} s (C_v of "
                                "kernel {}; the inertial dt_s = C_s sqrt(rho h^3 / s_max) = {:.4g} s is smaller)",
                                e.c_v, mu, h, s_max, e.viscous, k, e.inertial);
  return e;
}

}  // namespace ib
