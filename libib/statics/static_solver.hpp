#pragma once
// Structure-only static equilibrium (issue 7, scene mode "static"): find X with
//   F(X, t_end) = 0,   F = the sum of springs, tethers, follower pressure and contact,
// without fluid. Newton's method on the analytic tangent K = -dF/dX (non-symmetric with a
// follower load), globalised four ways:
//  - load stepping along the pseudo time t of the load ramps (the ramps define the load
//    path; loads are full at t_end), the step halved on failure and grown after easy steps;
//  - a Levenberg-Marquardt shift, solving (K + lambda D) dx = F with D the per-point mean
//    |diagonal| of K: lambda grows where K is singular or Newton's step does not reduce
//    ||F|| (a stress-free leaflet has no stiffness along its normal, so the first step of a
//    load path from zero load is singular) and falls to 0 as the iterates converge;
//  - a backtracking line search on the residual norm ||F||;
//  - pre-tension continuation where that fails: solve F - mu S X = 0 for decreasing mu,
//    each from the last, then mu = 0; S X are zero-rest-length springs on every coupling of
//    the tangent (an isotropic pre-tension, DESIGN.md: "start from pre-tension or a good
//    guess"), removed again;
// and where Newton still fails at the smallest load step, dynamic relaxation (kinetic
// damping) at that load, after which Newton resumes.
//
// Or (StaticMethod::ptc) pseudo-transient continuation at the full load (Kelley & Keyes
// 1998), the implicit form of the gradient flow that the IB method's fluid provides:
//   (D / dtau + K) dx = F,   X += dx,
// with D = d I, d the mean |diagonal| of K (a uniform drag on every point, like the fluid's),
// no line search and no abort on a stall: the residual may rise while a mechanism (a leaflet
// swinging shut, a fibre net shearing) moves. dtau grows by switched evolution relaxation,
// dtau_k+1 = dtau_k ||F_k-1|| / ||F_k||, and at least x2 while the steps are short; a step
// that moves the points more than half the mean coupling length (its 99th-percentile move, or a
// quarter of its largest: a few slack points may move 4x that) is redone with a shorter dtau
// (a displacement "CFL" limit that keeps the follower pressure and the contact pairs from
// jumping), one that triples ||F|| with dtau / 4. As ||F|| falls, dtau -> infinity and the
// iteration becomes Newton's (quadratic convergence at the end). The steps are inexact: the
// iterative linear solve stops at a relative residual eta = 0.1 min(1, ||F|| / ||F_0||)
// (on the mitral valve 1-3 BiCGSTAB iterations a step instead of ~10-20, for 12 % more
// steps); eta falls with ||F||, so that the last, Newton, steps are as exact as ||F|| needs
// (there they are mostly exact LU solves anyway: linear_solve.hpp). For structures whose start
// is far from equilibrium through mechanisms (the valves), where load-stepped Newton stalls.
//
// Convergence: ||F||_2 <= tolerance * max(f_ref, f_s) + force_tolerance, with
//  - f_ref the largest ||F_m||_2 over the force models at the current state (the size of
//    the forces in balance: the external load and the spring forces that carry it), and
//  - f_s the force scale of the structure, s_max * L_mean: the stiffest coupling between
//    two points (a spring's stiffness s) times the mean distance of coupled points (about
//    the mean rest length), i.e. the force of a unit strain of the stiffest spring. It keeps
//    the test reachable at zero load, where f_ref is zero (or round-off) and a purely
//    relative test would ask for a residual below round-off; tolerance 1e-9 then means a
//    residual below the force of a 1e-9 strain of the stiffest spring;
// or ||F||_2 at the round-off floor 64 eps || |K| |X| || (stiff tethers in absolute
// coordinates cancel large terms).

#include "forces/force_sum.hpp"
#include "statics/linear_solve.hpp"

#include <functional>
#include <string>
#include <vector>

namespace ib {

enum class StaticMethod { newton, ptc };  // load-stepped Newton, or pseudo-transient continuation

// One pseudo-time step of the ptc method as tried: what happened to it, for a trace of the
// solve (ibsolve writes them to ptc.csv). A rejected step is retried with a shorter dtau.
enum class PtcOutcome {
  accepted,
  solve_failed,   // the linear solve failed or gave a non-finite step: dtau / 10
  too_long,       // the step would move more than move_limit: dtau shortened in proportion
  residual_grew,  // ||F|| would triple: dtau / 4
};
struct PtcStep {
  int attempt = 0;            // steps tried so far, accepted or not (1, 2, ...)
  int accepted = 0;           // steps accepted so far
  double dtau = 0.0;          // the pseudo-time step tried [s]
  double residual = 0.0;      // ||F||_2 after the step if accepted, else before it [N]
  double longest_move = 0.0;  // the largest |dx| of a point in the step (0 if the solve failed) [m]
  long fastest_point = -1;    // the point that moved it (-1 if the solve failed)
  double move_limit = 0.0;    // the displacement limit per step (static_solver.cpp, step_move) [m]
  int krylov_iterations = 0;  // BiCGSTAB iterations of the step's solve
  bool lu = false;            // the step was solved by the LU (not BiCGSTAB)
  PtcOutcome outcome = PtcOutcome::accepted;
};
const char* to_string(PtcOutcome o);

struct StaticOptions {
  StaticMethod method = StaticMethod::newton;
  int max_ptc_iterations = 5000;   // pseudo-time steps (ptc)
  double t_end = 1.0;              // pseudo time at which every load is at its final value [s]
  double first_step = 0.1;         // first load step, as a fraction of t_end
  double min_step = 1e-4;          // smallest load step (fraction) before dynamic relaxation
  double max_step = 0.5;           // largest load step (fraction)
  int max_newton_iterations = 40;  // per load step (and per continuation step)
  double tolerance = 1e-9;         // relative residual
  double force_tolerance = 0.0;    // absolute residual [N], added to the relative one
  double force_scale = 0.0;        // f_s [N]; 0: structure_force_scale at the start
  LinearSolver linear_solver = LinearSolver::bicgstab_ldlt;
  bool dynamic_relaxation = true;  // fall back to it where Newton fails
  int max_relaxation_iterations = 20000;  // per fallback
  std::function<void(const PtcStep&)> on_ptc_step;  // called for every ptc step tried (may be empty)
  // ptc only: start at the full load from X0 instead of first bringing X0 to equilibrium at
  // zero load (a start that is already deformed, such as an earlier equilibrium).
  bool loaded_start = false;
};

struct LoadStepLog {
  double t = 0.0;          // load time reached (or tried) [s]
  double step = 0.0;       // its increment [s]
  int iterations = 0;      // Newton iterations (or relaxation iterations)
  double residual = 0.0;   // ||F||_2 at the end [N]
  bool converged = false;
  std::string method;      // "newton", "newton with pre-tension", "relaxation", ...
};

struct StaticResult {
  Eigen::Matrix3Xd X;         // equilibrium positions (or the last converged ones) [m]
  double load_factor = 0.0;   // t reached / t_end
  int iterations = 0;         // Newton iterations over all load steps
  int relaxation_iterations = 0;
  double residual = 0.0;      // ||F||_2 at X, at the load reached [N]
  double force_scale = 0.0;   // f_s of the convergence test [N] (above)
  bool converged = false;     // the full load was reached in equilibrium
  std::vector<LoadStepLog> log;
};

// f_s = s_max L_mean from a tangent K at positions X (above): s_max the largest |trace| of
// K's off-diagonal 3x3 blocks (s for a spring at rest), L_mean the mean distance of the
// coupled points. Tethers touch only the diagonal blocks and do not enter. [N]
double structure_force_scale(const Eigen::SparseMatrix<double>& K, const Eigen::Matrix3Xd& X);

// Solves from the initial positions X0 (3 x #points [m]). With no analytic tangent from some
// model, relaxation alone is used.
StaticResult solve_static(const ForceSum& forces, const Eigen::Matrix3Xd& X0,
                          const StaticOptions& options = {});

}  // namespace ib
