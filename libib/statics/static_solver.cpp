#include "statics/static_solver.hpp"

#include "statics/dynamic_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ib {

namespace {

Eigen::Map<const Eigen::VectorXd> as_vector(const Eigen::Matrix3Xd& A) { return {A.data(), A.size()}; }

// The size of the forces in balance: the largest ||F_m||_2 over the models.
double balance_scale(const ForceSum& forces, const Eigen::Matrix3Xd& X, double t) {
  double s = 0.0;
  for (const auto& m : forces.models()) s = std::max(s, total_force(*m, X, t).norm());
  return s;
}

// The trace of each off-diagonal 3x3 block of K, T(i, j) = sum_a K(3i+a, 3j+a), i != j: the
// coupling stiffness of points i and j (s for a spring at rest, spring_kernel.hpp).
Eigen::SparseMatrix<double> coupling_traces(const Eigen::SparseMatrix<double>& K) {
  std::vector<Eigen::Triplet<double>> w;
  w.reserve(static_cast<std::size_t>(K.nonZeros()) / 3);
  for (Eigen::Index c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (it.row() / 3 != c / 3 && it.row() % 3 == c % 3)
        w.emplace_back(static_cast<int>(it.row() / 3), static_cast<int>(c / 3), it.value());
  Eigen::SparseMatrix<double> T(K.rows() / 3, K.cols() / 3);
  T.setFromTriplets(w.begin(), w.end());  // sums the three axes
  return T;
}

// The stiffest coupling of the tangent between two points and the mean distance of coupled
// points (tethers, which couple a point to itself, do not count).
struct Couplings {
  double s_max = 0.0;
  double mean_length = 0.0;
};
Couplings couplings(const Eigen::SparseMatrix<double>& K, const Eigen::Matrix3Xd& X) {
  const Eigen::SparseMatrix<double> T = coupling_traces(K);
  Couplings c;
  double length = 0.0;
  Eigen::Index pairs = 0;
  for (Eigen::Index j = 0; j < T.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(T, j); it; ++it) {
      if (it.row() >= j) continue;
      c.s_max = std::max(c.s_max, std::abs(it.value()));
      length += (X.col(it.row()) - X.col(j)).norm();
      ++pairs;
    }
  if (pairs > 0) c.mean_length = length / static_cast<double>(pairs);
  return c;
}

}  // namespace

double structure_force_scale(const Eigen::SparseMatrix<double>& K, const Eigen::Matrix3Xd& X) {
  const Couplings c = couplings(K, X);
  return c.s_max * c.mean_length;
}

namespace {

// The convergence threshold (static_solver.hpp): tolerance x max(the forces in balance,
// f_s) + force_tolerance. The floor f_s makes it reachable at zero load, where the forces in
// balance vanish and a purely relative test asks for a residual below round-off.
double converged_below(const ForceSum& forces, const Eigen::Matrix3Xd& X, double t, const StaticOptions& o,
                       double f_s) {
  return o.tolerance * std::max(balance_scale(forces, X, t), f_s) + o.force_tolerance;
}

// The pre-tension of the continuation: zero-rest-length springs on every coupling of the
// tangent, with stiffness mu w_ij (w_ij the mean |diagonal entry| of K's block (i, j)), i.e.
// the force -mu S X with S the graph Laplacian of the weights in each component. For a
// spring at rest it is a tension mu s L: stiffness mu s across the spring, which a flat
// membrane at rest length and edge midpoints of a slack fibre family lack.
Eigen::SparseMatrix<double> coupling_laplacian(const Eigen::SparseMatrix<double>& K) {
  const Eigen::Index n = K.rows() / 3;
  std::vector<Eigen::Triplet<double>> w;
  w.reserve(static_cast<std::size_t>(K.nonZeros()) / 3);
  for (Eigen::Index c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (it.row() / 3 != c / 3 && it.row() % 3 == c % 3)
        w.emplace_back(static_cast<int>(it.row() / 3), static_cast<int>(c / 3), std::abs(it.value()) / 3);
  Eigen::SparseMatrix<double> W(n, n);
  W.setFromTriplets(w.begin(), w.end());
  W = 0.5 * (W + Eigen::SparseMatrix<double>(W.transpose()));  // symmetric: a conservative tension
  std::vector<Eigen::Triplet<double>> S;
  S.reserve(6 * static_cast<std::size_t>(W.nonZeros()));
  for (Eigen::Index j = 0; j < W.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(W, j); it; ++it)
      for (int a = 0; a < 3; ++a) {
        const auto r = static_cast<int>(3 * it.row() + a), col = static_cast<int>(3 * j + a);
        S.emplace_back(r, r, it.value());
        S.emplace_back(r, col, -it.value());
      }
  Eigen::SparseMatrix<double> M(K.rows(), K.cols());
  M.setFromTriplets(S.begin(), S.end());
  return M;
}

// The system Newton solves: F(X, t) - mu S X = 0 (mu = 0: the real equilibrium).
struct System {
  const ForceSum& forces;
  double t;
  double mu = 0.0;
  const Eigen::SparseMatrix<double>* S = nullptr;

  Eigen::Matrix3Xd residual(const Eigen::Matrix3Xd& X) const {
    Eigen::Matrix3Xd G = total_force(forces, X, t);
    if (mu > 0.0) {
      const Eigen::VectorXd SX = *S * as_vector(X);
      Eigen::Map<Eigen::VectorXd>(G.data(), G.size()) -= mu * SX;
    }
    return G;
  }
  void tangent(const Eigen::Matrix3Xd& X, Eigen::SparseMatrix<double>& K) const {
    tangent_matrix(forces, X, t, K);
    if (mu > 0.0) K += mu * *S;
  }
};

struct NewtonOutcome {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;
};

// The residual that round-off alone leaves at X: forces are sums of terms K_ij x_j in
// absolute coordinates (a tether of 1e7 N/m at 5 mm carries 5e4 N of cancelling terms),
// so ||G|| cannot go below about eps || |K| |x| ||.
double roundoff_floor(const Eigen::SparseMatrix<double>& K, const Eigen::Matrix3Xd& X) {
  const Eigen::VectorXd ax = as_vector(X).cwiseAbs();
  Eigen::VectorXd s = Eigen::VectorXd::Zero(K.rows());
  for (Eigen::Index c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      s[it.row()] += std::abs(it.value()) * ax[c];
  return 64 * std::numeric_limits<double>::epsilon() * s.norm();
}

// The damping matrix D of the Levenberg-Marquardt shift K + lambda D: per point the mean
// |diagonal entry| of its 3x3 block, the same on its three axes (so that D does not favour
// an axis: a flat membrane at rest has no stiffness at all along its normal), floored at
// 1e-6 of the largest so that a point with no stiffness yet still gets a finite step.
Eigen::SparseMatrix<double> point_damping(const Eigen::SparseMatrix<double>& K) {
  const Eigen::Index n = K.rows() / 3;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  for (Eigen::Index c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (it.row() == c) d[c / 3] += std::abs(it.value()) / 3;
  const double floor = 1e-6 * std::max(d.maxCoeff(), std::numeric_limits<double>::min());
  Eigen::SparseMatrix<double> D(K.rows(), K.cols());
  D.reserve(Eigen::VectorXi::Constant(K.cols(), 1));
  for (Eigen::Index k = 0; k < K.rows(); ++k) D.insert(k, k) = std::max(d[k / 3], floor);
  D.makeCompressed();
  return D;
}

// Newton with a Levenberg-Marquardt shift and a backtracking (Armijo) line search on ||G||
// from X, updated in place. Each iteration solves (K + lambda D) dx = G: lambda = 0 is
// Newton's step; where K is singular or the step does not decrease ||G|| (a stress-free
// membrane has no stiffness along its normal: the first step from it), lambda grows x10
// (from 1e-6) until a step is accepted, a short, damped step along D^-1 G; after each
// accepted step lambda shrinks x10 and becomes 0 below 1e-8, so that the last iterations are
// Newton's (quadratic convergence). `lambda` carries over between calls (load steps).
// Converged when ||G|| <= max(tol, round-off floor); fails when lambda exceeds 1e6.
NewtonOutcome newton(const System& sys, Eigen::Matrix3Xd& X, double tol, int max_iterations,
                     LinearSolve& solver, double& lambda) {
  constexpr double armijo = 1e-4, lambda_first = 1e-6, lambda_zero = 1e-8, lambda_max = 1e6;
  constexpr int max_halvings = 8;
  NewtonOutcome out;
  Eigen::Matrix3Xd G = sys.residual(X);
  out.residual = G.norm();
  Eigen::SparseMatrix<double> K, A, D;
  Eigen::VectorXd dx;
  // Stagnation: damped steps that crawl (a mechanism the shift cannot get past: ||G|| down by
  // less than 10 % over `stall_window` damped iterations) end the attempt early, for the
  // fallbacks to take over.
  constexpr int stall_window = 8;
  int damped = 0;
  double r_window = out.residual;
  double step_limit = std::numeric_limits<double>::infinity();
  for (out.iterations = 0;; ++out.iterations) {
    if (!std::isfinite(out.residual)) return out;
    if (out.residual <= tol) {
      out.converged = true;
      return out;
    }
    sys.tangent(X, K);
    if (out.residual <= roundoff_floor(K, X)) {
      out.converged = true;
      return out;
    }
    if (out.iterations == max_iterations) return out;
    D = point_damping(K);
    if (out.iterations == 0) {
      const double length = couplings(K, X).mean_length;
      if (length > 0.0) step_limit = 0.5 * length;
    }
    bool accepted = false;
    while (!accepted) {
      A = lambda > 0.0 ? Eigen::SparseMatrix<double>(K + lambda * D) : K;
      if (solver.factorize(A) && solver.solve(as_vector(G), dx)) {
        const Eigen::Map<const Eigen::Matrix3Xd> DX(dx.data(), 3, X.cols());
        // Trust region: no point moves more than half the mean coupling length in one step.
        // A full Newton step from a state with mechanisms (a stress-free closed membrane under
        // pressure) can otherwise jump to a folded, inside-out equilibrium, where the follower
        // pressure acts the other way; the line search alone does not see that.
        const double longest = DX.colwise().norm().maxCoeff();
        double a = longest > step_limit ? step_limit / longest : 1.0;
        for (int h = 0; h <= max_halvings && !accepted; ++h, a *= 0.5) {
          Eigen::Matrix3Xd Xn = X + a * DX;
          Eigen::Matrix3Xd Gn = sys.residual(Xn);
          const double rn = Gn.norm();
          if (std::isfinite(rn) && rn <= (1.0 - armijo * a) * out.residual) {
            X = std::move(Xn);
            G = std::move(Gn);
            out.residual = rn;
            accepted = true;
          }
        }
      }
      if (accepted) {
        if (lambda > 0.0 && ++damped % stall_window == 0) {
          if (out.residual > 0.9 * r_window) return out;
          r_window = out.residual;
        }
        lambda = lambda * 0.1 < lambda_zero ? 0.0 : lambda * 0.1;
      } else {
        lambda = lambda > 0.0 ? 10.0 * lambda : lambda_first;
        if (lambda > lambda_max) {
          lambda = 0.0;
          return out;
        }
      }
    }
  }
}

// Pre-tension continuation at load t: solve F - mu S X = 0 for mu = mu_0, mu_0/4, ... from
// X, each from the last, then mu = 0. Newton on the pre-tensioned system is regular even at
// a flat membrane at rest length; as mu falls, the load's own tension takes over. A failed
// continuation step is retried with a gentler reduction. (Since the Levenberg-Marquardt
// shift handles the stress-free start, this is a second fallback; its pre-tension pulls
// free edges inwards, so it suits clamped membranes rather than leaflets.)
NewtonOutcome pretension_continuation(const ForceSum& forces, double t, Eigen::Matrix3Xd& X,
                                      const StaticOptions& o, double f_s, LinearSolve& solver) {
  constexpr double mu_0 = 0.1, mu_last = 1e-7;
  NewtonOutcome total;
  Eigen::SparseMatrix<double> K;
  tangent_matrix(forces, X, t, K);
  const Eigen::SparseMatrix<double> S = coupling_laplacian(K);
  double mu = mu_0, factor = 0.25, mu_done = -1.0;
  Eigen::Matrix3Xd X_done = X;
  while (true) {
    const System sys{forces, t, mu, &S};
    Eigen::Matrix3Xd Xt = X_done;
    // The continuation steps need only be solved loosely; the last (mu = 0) exactly.
    const double tol = mu > 0.0 ? 1e-3 * balance_scale(forces, Xt, t) : converged_below(forces, Xt, t, o, f_s);
    double lambda = 0.0;
    const NewtonOutcome n = newton(sys, Xt, tol, o.max_newton_iterations, solver, lambda);
    total.iterations += n.iterations;
    total.residual = n.residual;
    if (n.converged) {
      X_done = std::move(Xt);
      mu_done = mu;
      if (mu == 0.0) {
        total.converged = true;
        X = std::move(X_done);
        return total;
      }
      mu = mu * factor < mu_last ? 0.0 : mu * factor;
    } else {
      if (mu_done < 0.0) return total;  // not even the most pre-tensioned system converges
      factor = std::sqrt(factor);
      if (factor > 0.9) return total;
      mu = mu_done * factor;
    }
  }
}

// The size of a pseudo-time step's move that the displacement limit delta bounds: the 99th
// percentile of the points' moves, but at least a quarter of the largest. With the largest
// alone, a few points without a taut fibre (the centres of slack elements at the mitral
// valve's commissures, pushed by the pressure on them) set every step of the creep phase:
// in a trace of the 0.5 mm valve 5 such points were the fastest in 80 of 264 steps. The
// percentile lets them move up to 4 delta (twice the mean coupling length: 0.43 mm on the
// 0.5 mm valve, under its 0.5 mm contact distance; more on coarser meshes) while the rest of
// the net keeps within delta: 0.73-0.77x the steps on the mitral valve at 1.0, 0.7 and 0.5 mm,
// 0.31x at 0.35 mm (docs/benchmarks.md, "Static solver").
// `moves` (the points' |dx|) is reordered.
double step_move(Eigen::VectorXd& moves, double longest) {
  constexpr double quantile = 0.99, outlier_factor = 4.0;
  if (moves.size() == 0) return 0.0;
  const auto k = static_cast<Eigen::Index>(quantile * static_cast<double>(moves.size() - 1));
  std::nth_element(moves.data(), moves.data() + k, moves.data() + moves.size());
  return std::max(moves[k], longest / outlier_factor);
}

// Pseudo-transient continuation at load t from X, updated in place (static_solver.hpp).
NewtonOutcome pseudo_transient(const ForceSum& forces, double t, Eigen::Matrix3Xd& X, double tol,
                               int max_iterations, LinearSolve& solver,
                               const std::function<void(const PtcStep&)>& on_step) {
  constexpr double dtau_first = 1.0, reject_growth = 3.0, max_growth = 10.0, short_growth = 2.0;
  // eta_max: 0.1 took 1-3 BiCGSTAB iterations a step on the mitral valve (1e-2: ~5, exact
  // solves: ~10-20), for 239 steps (1e-2: 236, exact: 213; docs/benchmarks.md, "Static solver").
  constexpr double eta_max = 0.1;
  NewtonOutcome out;
  Eigen::Matrix3Xd G = total_force(forces, X, t);
  out.residual = G.norm();
  Eigen::SparseMatrix<double> K, A;
  Eigen::VectorXd dx, moves;
  tangent_matrix(forces, X, t, K);
  const double delta = 0.5 * couplings(K, X).mean_length;  // the largest move per step (step_move)
  double dtau = dtau_first;
  int steps = 0;  // solves, accepted or not
  const double r_first = std::max(out.residual, std::numeric_limits<double>::min());
  PtcStep trace;
  trace.move_limit = delta;
  // Reports the step just tried (to the caller's trace, where there is one).
  auto report = [&](PtcOutcome outcome, double residual, double longest, Eigen::Index fastest, int krylov_before) {
    if (!on_step) return;
    trace.attempt = steps;
    trace.accepted = out.iterations;
    trace.dtau = dtau;
    trace.residual = residual;
    trace.longest_move = longest;
    trace.fastest_point = static_cast<long>(fastest);
    trace.krylov_iterations = solver.krylov_iterations() - krylov_before;
    trace.lu = solver.solved_by_lu();
    trace.outcome = outcome;
    on_step(trace);
  };
  while (true) {
    if (!std::isfinite(out.residual)) return out;
    if (out.residual <= tol || out.residual <= roundoff_floor(K, X)) {
      out.converged = true;
      return out;
    }
    if (steps++ >= max_iterations) return out;
    // d: the mean |diagonal| of K, a uniform drag (a point with no stiffness yet, such as a
    // slack fibre's end, moves with the force on it).
    double d = 0.0;
    for (Eigen::Index k = 0; k < K.rows(); ++k) d += std::abs(K.coeff(k, k));
    d = std::max(d / static_cast<double>(K.rows()), std::numeric_limits<double>::min());
    Eigen::SparseMatrix<double> I(K.rows(), K.cols());
    I.setIdentity();
    A = K + (d / dtau) * I;
    // An inexact step: the iterative solve stops at ||A dx - F|| <= eta ||F||, with the
    // forcing term eta = eta_max min(1, ||F|| / ||F_0||) (Kelley & Keyes 1998 allow inexact
    // PTC steps; eta proportional to ||F|| keeps the last, Newton, steps quadratic).
    const double eta = eta_max * std::min(1.0, out.residual / r_first);
    const int krylov_before = solver.krylov_iterations();
    if (!(solver.factorize(std::move(A)) && solver.solve(as_vector(G), dx, eta))) {
      report(PtcOutcome::solve_failed, out.residual, 0.0, -1, krylov_before);
      dtau *= 0.1;
      continue;
    }
    const Eigen::Map<const Eigen::Matrix3Xd> DX(dx.data(), 3, X.cols());
    moves = DX.colwise().norm().transpose();
    Eigen::Index fastest = 0;
    const double longest = moves.maxCoeff(&fastest);
    if (!std::isfinite(longest)) {
      report(PtcOutcome::solve_failed, out.residual, 0.0, -1, krylov_before);
      dtau *= 0.1;
      continue;
    }
    const double move = step_move(moves, longest);
    if (move > delta) {  // too long a pseudo-time step: shorten it in proportion
      report(PtcOutcome::too_long, out.residual, longest, fastest, krylov_before);
      dtau *= 0.5 * delta / move;
      continue;
    }
    Eigen::Matrix3Xd Xn = X + DX;
    Eigen::Matrix3Xd Gn = total_force(forces, Xn, t);
    const double rn = Gn.norm();
    if (!std::isfinite(rn) || rn > reject_growth * out.residual) {
      report(PtcOutcome::residual_grew, out.residual, longest, fastest, krylov_before);
      dtau *= 0.25;
      continue;
    }
    // Switched evolution relaxation, and at least x2 while the steps are short of delta
    // (a mechanism moving under a nearly constant residual).
    const double ser = out.residual / std::max(rn, std::numeric_limits<double>::min());
    const double growth = std::max(ser, std::min(short_growth, 0.5 * delta / std::max(move, 1e-300)));
    X = std::move(Xn);
    G = std::move(Gn);
    out.residual = rn;
    ++out.iterations;
    report(PtcOutcome::accepted, rn, longest, fastest, krylov_before);
    dtau *= std::min(growth, max_growth);
    tangent_matrix(forces, X, t, K);
  }
}

}  // namespace

const char* to_string(PtcOutcome o) {
  switch (o) {
    case PtcOutcome::accepted: return "accepted";
    case PtcOutcome::solve_failed: return "solve_failed";
    case PtcOutcome::too_long: return "too_long";
    case PtcOutcome::residual_grew: return "residual_grew";
  }
  return "?";
}

StaticResult solve_static(const ForceSum& forces, const Eigen::Matrix3Xd& X0, const StaticOptions& o) {
  StaticResult res;
  res.X = X0;
  Eigen::SparseMatrix<double> K0;
  const bool has_tangent = tangent_matrix(forces, X0, 0.0, K0);
  // f_s from the couplings at the start; a model without a tangent has none, and then the
  // test is relative to the forces in balance alone (plus force_tolerance).
  const double f_s = o.force_scale > 0.0 ? o.force_scale : has_tangent ? structure_force_scale(K0, X0) : 0.0;
  res.force_scale = f_s;
  K0 = {};

  LinearSolve solver(o.linear_solver);
  const double t_end = o.t_end;
  if (o.method == StaticMethod::ptc && has_tangent) {
    // The start at zero load (usually at rest: no iteration), then the full load at once:
    // the pseudo time is the load path. A loaded start skips the first part: relaxing a
    // deformed start at zero load would undo the deformation it brings.
    NewtonOutcome n0;
    n0.converged = o.loaded_start;
    if (!o.loaded_start) {
      double lambda0 = 0.0;
      n0 = newton({forces, 0.0}, res.X, converged_below(forces, res.X, 0.0, o, f_s), o.max_newton_iterations,
                  solver, lambda0);
      res.log.push_back({0.0, 0.0, n0.iterations, n0.residual, n0.converged, "newton"});
      res.iterations += n0.iterations;
    }
    if (n0.converged) {
      Eigen::Matrix3Xd X = res.X;
      const NewtonOutcome p = pseudo_transient(forces, t_end, X, converged_below(forces, X, t_end, o, f_s),
                                               o.max_ptc_iterations, solver, o.on_ptc_step);
      res.log.push_back({t_end, t_end, p.iterations, p.residual, p.converged, "pseudo-transient"});
      res.iterations += p.iterations;
      if (p.converged) {
        res.X = std::move(X);
        res.residual = p.residual;
        res.load_factor = 1.0;
        res.converged = true;
        return res;
      }
    }
    res.load_factor = 0.0;
    res.residual = total_force(forces, res.X, 0.0).norm();
    return res;
  }
  double t = 0.0, dt = o.first_step * t_end, dt_prev = 0.0, lambda = 0.0;
  std::optional<Eigen::Matrix3Xd> X_prev;  // the equilibrium before the last, for the predictor

  // The start may not be in equilibrium at t = 0 (pre-tension): solve there first.
  bool first = true;
  while (first || t < t_end) {
    const double t_try = first ? 0.0 : std::min(t + dt, t_end);
    const double step = t_try - t;
    Eigen::Matrix3Xd X = res.X;
    if (X_prev && dt_prev > 0.0) X += (step / dt_prev) * (res.X - *X_prev);  // secant predictor
    LoadStepLog entry{t_try, step, 0, 0.0, false, "newton"};
    if (has_tangent) {
      const NewtonOutcome n = newton({forces, t_try}, X, converged_below(forces, X, t_try, o, f_s),
                                     o.max_newton_iterations, solver, lambda);
      entry.iterations = n.iterations;
      entry.residual = n.residual;
      entry.converged = n.converged;
      res.iterations += n.iterations;
      if (!n.converged) {
        res.log.push_back(entry);
        X = res.X;
        const NewtonOutcome c = pretension_continuation(forces, t_try, X, o, f_s, solver);
        entry = {t_try, step, c.iterations, c.residual, c.converged, "newton with pre-tension"};
        res.iterations += c.iterations;
      }
    }
    const bool smallest = step <= o.min_step * t_end;
    if (!entry.converged && (!has_tangent || smallest) && o.dynamic_relaxation) {
      res.log.push_back(entry);
      X = res.X;
      RelaxationOptions ro;
      ro.max_iterations = o.max_relaxation_iterations;
      ro.tolerance = converged_below(forces, X, t_try, o, f_s);
      const RelaxationResult r = relax(forces, t_try, X, ro);
      res.relaxation_iterations += r.iterations;
      entry = {t_try, step, r.iterations, r.residual, r.converged, "relaxation"};
      if (!r.converged && has_tangent && std::isfinite(r.residual)) {
        // Relaxation got past what stopped Newton (a mechanism, a snap) but converges
        // slowly near equilibrium: let Newton finish from where it got to.
        res.log.push_back(entry);
        lambda = 0.0;
        const NewtonOutcome n = newton({forces, t_try}, X, converged_below(forces, X, t_try, o, f_s),
                                       o.max_newton_iterations, solver, lambda);
        res.iterations += n.iterations;
        entry = {t_try, step, n.iterations, n.residual, n.converged, "newton after relaxation"};
      }
    }
    res.log.push_back(entry);
    if (entry.converged) {
      if (!first) {
        X_prev = res.X;
        dt_prev = step;
      }
      res.X = std::move(X);
      res.residual = entry.residual;
      t = t_try;
      if (!first && entry.method == "newton" && entry.iterations <= 6) dt = std::min(2.0 * dt, o.max_step * t_end);
      first = false;
    } else if (first || smallest || !has_tangent) {
      break;  // no equilibrium at the smallest step (or at the unloaded start)
    } else {
      dt = std::max(0.5 * step, o.min_step * t_end);
      X_prev.reset();  // the predictor may be what failed
      lambda = 0.0;
    }
  }
  res.load_factor = t_end > 0.0 ? t / t_end : 1.0;
  res.converged = t >= t_end && !res.log.empty() && res.log.back().converged;
  if (!res.converged) res.residual = total_force(forces, res.X, t).norm();
  return res;
}

}  // namespace ib
