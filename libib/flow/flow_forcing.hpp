#pragma once
// The flow driving of Section 2.5.2 as an Eulerian body force (IbIntegrator::set_body_force):
//
//   forcing zone (a slab of the tube):  f = kappa (u_target - u) + kappa b,
//       u_target = u_max(t) (1 - r^2/R^2) e_axis for r < R,  0 for r >= R,
//   wall (penalty mode, every node with r >= R):  f = -kappa u + kappa b,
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
//
// Integral control (FlowSpec::integral_control, the default): the b above. The proportional
// force alone holds a pressure gradient only with slip: the projection after it gives back
// dt grad p / rho at every penalised node. In the zone, whose force carries the pressure drop
// Dp of a valve downstream, the flux then falls short of F(t) by a slip of
// Dp dt / (rho penalty L_zone) over the section (against the mitral valve at h = 2.5 mm, Dp =
// 31 kPa, dt = 6.6 us, L_zone = 5 mm: 0.04 m/s, 22 % of F); in the wall the same slip lets
// the flow bypass the valve (and the zone) outside the tube. So each penalised node also
// carries the integral of its velocity error,
//   b^{n+1} = b^n + gamma (u_target(t^{n+1}) - u^{n+1})       (update(), once per step),
// a PI controller whose integral part carries the pressure gradient with no slip in steady
// state: the zone delivers F(t) and the wall holds. gamma = alpha / 4 with alpha = penalty x
// (zone planes / planes along the axis), the fraction of the tube's momentum deficit that one
// step of the proportional force removes: a model of the flux loop (e^{n+1} = (1 - alpha) e^n
// - alpha B^n + d, B^{n+1} = B^n + gamma e^{n+1}) is critically damped there (double root
// 1 - alpha/2), settling in ~2/alpha steps (64 on the examples' grids) without overshoot;
// gamma = alpha/2 overshoots by 4 %. Local (wall) errors, which one step removes almost
// wholly, settle as fast or faster.
//
// Back pressure (FlowSpec::back_pressure): from its start the zone's axial force is
// -p(t) / L_zone instead, a pump of head p against the forward flow (the in-plane components
// and the wall keep their control; the zone's axial integral terms are frozen). A periodic
// back pressure ends at each cycle's end, where the zone's control resumes with those terms.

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

  // Integral control: updates b from u^{n+1} at t^{n+1}; call once after every step (not
  // from the body force, which pressure() also calls). Does nothing without it.
  void update(double t, const VectorField& u);
  // b at the penalised nodes [m/s]: a checkpoint stores it so that a resumed run continues
  // exactly. restore() throws std::invalid_argument on a size that does not fit.
  const std::vector<double>& integral() const { return integral_; }
  void restore(const std::vector<double>& b);

  // The zone's mean flux sum_{r<R} u_axis h_a h_b over its planes [m^3/s].
  double zone_flux(const VectorField& u) const;

  double u_max(double t) const;  // centreline target velocity [m/s]
  double back_pressure(double t) const;  // p(t) of the back-pressure phase [Pa]; 0 before it
  bool pumping(double t) const { return spec_.back_pressure.active && phase_time(t) >= spec_.back_pressure.start; }
  double kappa() const { return kappa_; }

 private:
  // Calls visit(cell, target axial velocity, in the zone's tube section) for every penalised
  // node, always in one order (the order of integral_'s entries).
  template <class Visit> void for_each_penalised(double u_max, Visit&& visit) const;
  // t, or with a periodic back pressure the time since the start of t's waveform cycle.
  double phase_time(double t) const;

  Grid grid_;
  FlowSpec spec_;
  PlaneNodes nodes_;
  std::vector<int> zone_planes_;  // plane indices of the forcing zone
  double kappa_ = 0.0;            // [kg/(m^3 s)]
  double dt_ = 0.0;               // [s]
  double shape_flux_ = 0.0;       // sum_{r<R} (1 - r^2/R^2) h_a h_b [m^2]
  double gain_ = 0.0;             // gamma (0: no integral control)
  double zone_length_ = 0.0;      // L_zone = zone planes x h [m]
  std::vector<double> integral_;  // b, three components per penalised node [m/s]
};

}  // namespace ib
