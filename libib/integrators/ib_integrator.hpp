#pragma once
// The immersed-boundary time step (Eqs. 1-5 of the paper), second order in time:
// Peskin's midpoint rule for the structure, Crank-Nicolson viscosity and Adams-Bashforth-2
// convection for the fluid (docs/numerics.md has the equations). One step reads
//
//   U^n       = J(X^n) u^n                                    interpolate
//   X^{n+1/2} = X^n + dt/2 U^n                                 move points (predictor;
//                                                              or U^{n-1/2}, see Predictor)
//   F^{n+1/2} = sum of the force models at X^{n+1/2}           forces       (Eq. 2)
//   f^{n+1/2} = S(X^{n+1/2}) F^{n+1/2} (+ body force)          spread       (Eq. 3)
//   rho [(u^{n+1}-u^n)/dt + 3/2 N(u^n) - 1/2 N(u^{n-1})]
//       = -grad p + mu L (u^{n+1}+u^n)/2 + f^{n+1/2},  div u^{n+1} = 0      fluid (Eqs. 1, 4)
//   X^{n+1}   = X^n + dt J(X^{n+1/2}) (u^n + u^{n+1})/2         move points  (Eq. 5)
//
// with J the interpolation and S = J^* the spreading of coupling/spread_interpolate.hpp.
// With convection off, N is never computed. Every field a second-order restart needs is in
// IbState, so writing IbState to a checkpoint and reading it back resumes bit-identically.

#include "fluid/fft_planning.hpp"
#include "forces/force_model.hpp"
#include "grid/field.hpp"
#include "grid/grid.hpp"
#include "integrators/stiff_springs.hpp"
#include "kernels/kernel_type.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ib {

// Where the forces of a step are evaluated, X^{n+1/2} = X^n + dt/2 U:
//   interpolate  U = J(X^n) u^n (Peskin's midpoint predictor)
//   extrapolate  U = U^{n-1/2}, the velocity the points moved with in the previous step,
//                i.e. X^{n+1/2} = (3 X^n - X^{n-1}) / 2: also second order, and saves one
//                weight computation and one interpolation per step (docs/numerics.md).
//   previous_weights  U = J(X^{n-1/2}) u^n (the default): the current velocity interpolated
//                with the previous step's weights (at X^{n-1/2}), in the same pass as that
//                step's midpoint velocity. X^{n+1/2} is then off by O(dt^2), which keeps
//                the scheme second order; it saves the interpolation at X^n (a pass over
//                the points) and, unlike extrapolate, uses the fluid's current velocity: its
//                stable dt is the interpolating predictor's (docs/stability.md).
enum class Predictor { interpolate, extrapolate, previous_weights };

struct IbParams {
  double density = 1000.0;    // rho [kg/m^3]
  double viscosity = 1.0e-3;  // dynamic viscosity mu [Pa s]
  bool convection = true;     // false: Stokes (the convective term is not computed at all)
  KernelType kernel = KernelType::ib4;
  int threads = 1;            // worker threads (1 = everything on the calling thread)
  FftPlanning fft_planning = FftPlanning::measure;
  Predictor predictor = Predictor::previous_weights;
  // Points whose positions never change (e.g. fixed wall points). They are not advected,
  // and their delta weights are computed once.
  std::vector<Index> fixed_points;
  // What the fixed points do to the fluid:
  //   false  their force-model forces are spread like any point's (a fixed point feels no
  //          fluid: it is only a source of force);
  //   true   direct forcing (Uhlmann 2005; issue 8): the fixed points hold the fluid at rest
  //          there (no slip). Their model forces are not spread (a held point's tether and
  //          spring loads go to the ground, as with an infinitely stiff tether); after the
  //          fluid step each fixed point q gets the force that cancels the interpolated
  //          velocity U_q of u^{n+1},  F_q = -(rho / dt) U_q / r_q,  r_q = (J (I-aL)^{-1} S 1)_q
  //          the velocity a unit force on every fixed point gives at q per unit dt/rho
  //          (their kernel overlap, diffused by one step's implicit viscosity; computed
  //          once per dt); the response of the fluid to it, P (I - aL)^{-1} dt S F / rho,
  //          is added to u^{n+1} (6 FFTs). This gain never amplifies the slip (proof at
  //          update_overlap in the .cpp). No spring is involved, so a held point sets no
  //          time-step limit (docs/stability.md).
  bool direct_forcing = false;
  // Corrections per step (multi-direct forcing, Luo et al. 2007): each one more
  // interpolation, spread and 6 FFTs; the slip left falls with each (never grows).
  int direct_forcing_iterations = 1;
  // Springs whose force each step evaluates semi-implicitly (integrators/stiff_springs.hpp):
  // they set no time-step limit. Empty: every spring is explicit.
  StiffSprings stiff_springs;
};

// Everything that evolves. A checkpoint must store all of it (bit-identical resume).
struct IbState {
  double t = 0.0;          // time [s]
  std::int64_t step = 0;   // steps taken
  Eigen::Matrix3Xd X;      // fibre-point positions, 3 x #points [m]
  VectorField u;           // fluid velocity on the grid nodes [m/s]
  // Convective term N(u^{n-1}) of the previous step [m/s^2], for Adams-Bashforth 2.
  // Empty (size 0) before the first step and when convection is off; the first step then
  // uses N(u^{-1}) := N(u^0).
  VectorField convection_prev;
  // The predictor's velocity of the moving points (3 x #moving, in point order, fixed
  // points left out) [m/s]: Predictor::extrapolate U^{n-1/2}, Predictor::previous_weights
  // J(X^{n-1/2}) u^n; empty before the first step and with Predictor::interpolate.
  Eigen::Matrix3Xd velocity_prev;
};

// A state at rest: t = 0, the given points, u = 0.
IbState make_state(const Grid& grid, Eigen::Matrix3Xd X);

// Adds scale times an Eulerian force density [N/m^3] at time t (e.g. a flow-forcing zone)
// to f, given the current velocity u. Called once per step at t^{n+1/2} (with u = u^n), with
// scale = dt/rho and f the fluid's right-hand side, and by pressure(), with scale = 1/rho and
// f the acceleration field.
using BodyForce = std::function<void(double t, const VectorField& u, double scale, VectorField& f)>;

// Wall-clock seconds spent in each phase, summed over steps.
struct PhaseTimes {
  double fft = 0.0;          // forward + inverse transforms of the fluid solve
  double spread = 0.0;
  double interpolate = 0.0;
  double weights = 0.0;      // delta-kernel weights and their spreading schedule
  double forces = 0.0;       // the force models
  double direct_forcing = 0.0;  // the fixed points' no-slip correction, its FFTs excepted
  double stiff_springs = 0.0;   // the semi-implicit stiff springs' solve (IbParams::stiff_springs)
  double rest = 0.0;         // convection, right-hand side, Fourier-space solve, point moves
  double total = 0.0;        // whole steps
  std::int64_t steps = 0;
};

class IbIntegrator {
 public:
  // forces: not owned, must outlive the integrator. wisdom_path: FFTW wisdom file, read if
  // present and rewritten after planning ("" = none).
  IbIntegrator(const Grid& grid, const IbParams& params, std::vector<const ForceModel*> forces,
               const std::string& wisdom_path = "");
  ~IbIntegrator();
  IbIntegrator(const IbIntegrator&) = delete;
  IbIntegrator& operator=(const IbIntegrator&) = delete;

  // Advances state by dt [s] (one step of the scheme above).
  void step(IbState& state, double dt);

  // The pressure [Pa] of the state, up to a constant (zero mean), from the discrete
  // Poisson equation D.G p = D.(f - rho N(u)) with f = S(X) F(X) + body force at state.t.
  // Computed only when called (4 FFTs).
  ScalarField pressure(const IbState& state);

  // Interpolation with the integrator's kernel at arbitrary points (probes): 1 x #points
  // and 3 x #points.
  Eigen::VectorXd interpolate(const ScalarField& field, const Eigen::Matrix3Xd& at);
  Eigen::Matrix3Xd interpolate(const VectorField& field, const Eigen::Matrix3Xd& at);

  // The largest |J u| of the state's fluid at the fixed points [m/s]: the slip that direct
  // forcing leaves (0 without fixed points).
  double max_fixed_point_speed(const IbState& state);

  // The direct-forcing forces of the last step on the fluid at the fixed points, 3 x
  // #fixed in increasing point order [N] (empty without direct forcing): minus the load the
  // fluid puts on a held wall.
  const Eigen::Matrix3Xd& fixed_point_forces() const;

  double kinetic_energy(const IbState& state) const;  // rho/2 sum |u|^2 hx hy hz [J]
  double max_speed(const IbState& state) const;       // max over nodes of |u| [m/s]
  double elastic_energy(const IbState& state) const;  // sum of the force models' energy [J]

  void set_body_force(BodyForce body_force);

  const Grid& grid() const;
  const IbParams& params() const;
  const PhaseTimes& timings() const;
  void reset_timings();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ib
