#pragma once
// Incompressible Navier-Stokes on the periodic node-based grid (Eqs. 1 and 4 of the paper),
// solved in Fourier space with the symbols of the DISCRETE operators, so that the discrete
// divergence of the result vanishes to round-off:
//
//   G, D   central differences, symbol  i s_d,  s_d = sin(2 pi m_d / n_d) / h_d
//   L      7-point Laplacian,   symbol  lambda = -sum_d (4 / h_d^2) sin^2(pi m_d / n_d)
//   P      projection onto D-free fields: P r = r - s (s . r) / |s|^2  (per wavenumber;
//          modes with s = 0 -- the mean and the Nyquist planes -- pass unchanged, they are
//          divergence-free already)
//
// One time step (Crank-Nicolson viscosity, implicit, diagonal in Fourier space):
//
//   u^{n+1} = P (I - a L)^{-1} [(I + a L) u^n + dt g],   a = nu dt / 2,  nu = mu / rho
//
// where g [m/s^2] is the explicit part: force density / rho minus the (extrapolated)
// convective term. (I + a L) u^n is applied in physical space with the same 7-point
// stencil, so the scheme is exactly the discrete one; P and (I - a L)^{-1} commute.
//
// Convection N(u) is in skew-symmetric form, N = 1/2 [(u.G) u + D.(u u)] with central
// differences: sum over nodes of u.N(u) = 0 exactly for any u (summation by parts), so
// convection neither creates nor destroys discrete kinetic energy and the explicit scheme
// stays free of the aliasing-driven energy growth of the advective form; with D.u = 0 (which
// P guarantees to round-off for the same D) it also conserves momentum.

#include "fluid/fft_planning.hpp"
#include "fluid/periodic_fft.hpp"
#include "grid/field.hpp"
#include "grid/thread_pool.hpp"

#include <array>
#include <string>
#include <vector>

namespace ib {

struct FluidParams {
  double density = 1000.0;    // rho [kg/m^3]
  double viscosity = 1.0e-3;  // mu [Pa s]
  bool convection = true;
};

class NavierStokesFft {
 public:
  NavierStokesFft(const Grid& grid, const FluidParams& params, ThreadPool& pool,
                  FftPlanning planning, const std::string& wisdom_path = "");

  const Grid& grid() const { return fft_.grid(); }
  const FluidParams& params() const { return params_; }

  // N (resized) = the skew-symmetric convective term of u [m/s^2].
  void convection(const VectorField& u, VectorField& N);

  // u_next = P (I - a L)^{-1} [(I + a L) u + dt g]  (u_next must not alias u or g).
  void advance(const VectorField& u, const VectorField& g, double dt, VectorField& u_next);

  // The same step with Adams-Bashforth-2 convection folded in:
  //   u_next = P (I - a L)^{-1} [(I + a L) u + dt (g - 3/2 N(u) + 1/2 N_prev)],
  // N (resized) = N(u) for the next step; an empty N_prev stands for N(u) (first step).
  // One pass over the grid computes N, the stencil and the right-hand side row by row, so
  // N is never read back (docs/benchmarks.md: the grid passes of a step).
  void advance(const VectorField& u, const VectorField& g, const VectorField& N_prev,
               VectorField& N, double dt, VectorField& u_next);

  // advance() in two halves, for a caller that adds its forcing straight into the
  // right-hand side (the IB step spreads dt S F / rho into it: no force field to zero and
  // read back). begin_step returns rhs = (I + a L) u (- dt (3/2 N(u) - 1/2 N_prev), N = N(u),
  // when N is given; N_prev as in advance); the caller adds dt g into it; finish_step then
  // sets u_next = P (I - a L)^{-1} rhs, with the same dt.
  VectorField& begin_step(const VectorField& u, const VectorField* N_prev, VectorField* N, double dt);
  void finish_step(double dt, VectorField& u_next);

  // u <- u + P (I - a L)^{-1} dt g: the response of advance() to a further force g added
  // to its right-hand side (advance is linear in g), e.g. a direct-forcing correction
  // computed from advance's result. Same a = dt mu / (2 rho) as advance.
  void add_forced_response(const VectorField& g, double dt, VectorField& u);

  // g <- (I - a L)^{-1} g, no projection (a = dt mu / (2 rho), as in advance).
  void viscous_inverse(VectorField& g, double dt);

  // u <- P u.
  void project(VectorField& u);

  // p [Pa] with zero mean solving D.G p = rho D.g, i.e. the pressure that keeps
  // du/dt = g - G p / rho divergence-free.
  void pressure(const VectorField& g, ScalarField& p);

  double fft_seconds() const { return fft_.seconds(); }
  void reset_fft_seconds() { fft_.reset_seconds(); }

 private:
  // Applies, per wavenumber, r <- factor(lambda) * P r with the symbols above.
  template <class Factor>
  void project_spectral(Factor factor);

  // rhs_ = (I + a L) u (+ dt g when g is given) (- dt (3/2 N(u) - 1/2 N_prev), N = N(u),
  // when N is given).
  void build_rhs(const VectorField& u, const VectorField* g, const VectorField* N_prev, VectorField* N,
                 double dt);

  FluidParams params_;
  ThreadPool& pool_;
  PeriodicFft fft_;
  SpectralRange range_;
  std::array<std::vector<double>, 3> s_;       // sin(2 pi m / n) / h per axis
  std::array<std::vector<double>, 3> lambda_;  // -(4 / h^2) sin^2(pi m / n) per axis
  std::array<ComplexField, 3> spectral_;
  VectorField rhs_;
};

}  // namespace ib
