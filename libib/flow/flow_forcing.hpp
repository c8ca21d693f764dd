#pragma once
// The flow driving of Section 2.5.2 as an Eulerian body force (IbIntegrator::set_body_force):
//
//   forcing zone (a slab of the tube):  f = kappa (u_target - u),
//       u_target = u_max(t) (1 - r^2/R^2) e_axis for r < R,  0 for r >= R,
//   wall (penalty mode, every node with r >= R):  f = -kappa u,
//
// with kappa = penalty rho / dt. The force is explicit in u^n, so with penalty = kappa dt/rho
// = 1 each step removes the whole velocity error at those nodes before the viscous solve and
// the projection (a split step; stable for 0 < kappa dt/rho < 2). Zero velocity outside the
// tube in the zone also closes the periodic box's return path outside the tube.
//
// u_max: the paper's u_max(t) = 2 F(t) / (pi R^2) makes the continuum flux of the parabola
// F(t). On the grid the flux is the node sum sum_{r<R} u hx hy, whose parabola integral
// differs from pi R^2 / 2 by O(h) (the staircase disc), so u_max = F(t) / sum_{r<R}
// (1 - r^2/R^2) hx hy: the discrete flux through the zone is F(t) exactly, and the
// flow-rate probe (same quadrature) reads F(t) back.

#include "flow/flow_spec.hpp"
#include "flow/tube_section.hpp"
#include "grid/field.hpp"
#include "grid/grid.hpp"

#include <vector>

namespace ib {

class FlowForcing {
 public:
  FlowForcing(const Grid& grid, const FlowSpec& spec, double density, double dt);

  // Adds scale times the force density [N/m^3] at time t for velocity u to f (the
  // BodyForce signature; scale = 1/rho gives the acceleration).
  void add(double t, const VectorField& u, VectorField& f, double scale = 1.0) const;

  double u_max(double t) const;  // centreline target velocity [m/s]
  double kappa() const { return kappa_; }
  const std::vector<int>& zone_planes() const { return zone_planes_; }

 private:
  Grid grid_;
  FlowSpec spec_;
  PlaneNodes nodes_;
  std::vector<int> zone_planes_;  // plane indices of the forcing zone
  double kappa_ = 0.0;            // [kg/(m^3 s)]
  double dt_ = 0.0;               // [s]
  double shape_flux_ = 0.0;       // sum_{r<R} (1 - r^2/R^2) h_a h_b [m^2]
};

}  // namespace ib
