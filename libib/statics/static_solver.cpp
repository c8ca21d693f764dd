#include "statics/static_solver.hpp"

#include "statics/dynamic_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ib {

namespace {

Eigen::Map<const Eigen::VectorXd> as_vector(const Eigen::Matrix3Xd& A) { return {A.data(), A.size()}; }

// The size of the forces in balance: the largest ||F_m||_2 over the models.
double force_scale(const ForceSum& forces, const Eigen::Matrix3Xd& X, double t) {
  double s = 0.0;
  for (const auto& m : forces.models()) s = std::max(s, total_force(*m, X, t).norm());
  return s;
}

double converged_below(const ForceSum& forces, const Eigen::Matrix3Xd& X, double t, const StaticOptions& o) {
  return o.tolerance * force_scale(forces, X, t) + o.force_tolerance;
}

struct NewtonOutcome {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;
};

// The shift matrix S: a graph Laplacian over the points, S_ij = -w_ij (i != j) and
// S_ii = sum_j w_ij in each component, with w_ij the mean |diagonal entry| of K's block
// (i, j). K + mu S is K with an isotropic tension added to every coupling (for a spring at
// rest, the stiffness of a pre-tension mu s L in every direction): unlike mu I it moves a
// mechanism's points together, so a shifted step from a flat membrane is a smooth bulge.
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

// Newton at fixed load time t, from X (updated in place), on (K + mu S) dx = F with a
// backtracking line search on ||F||. mu (relative, carried from step to step) follows
// switched evolution relaxation: it shrinks with the residual after an accepted step and
// grows tenfold when the line search finds no decrease, so the iteration moves from
// damped, tension-stabilised steps far from equilibrium to pure Newton near it.
NewtonOutcome newton(const ForceSum& forces, double t, Eigen::Matrix3Xd& X, const StaticOptions& o,
                     LinearSolve& solver, double& mu) {
  constexpr double max_shift = 1e4, first_shift = 1e-2, armijo = 1e-4;
  constexpr int max_halvings = 5;
  NewtonOutcome out;
  Eigen::Matrix3Xd F = total_force(forces, X, t);
  out.residual = F.norm();
  Eigen::SparseMatrix<double> K, S;
  Eigen::VectorXd dx;
  for (out.iterations = 0; out.iterations <= o.max_newton_iterations; ++out.iterations) {
    if (!std::isfinite(out.residual)) return out;
    if (out.residual <= converged_below(forces, X, t, o)) {
      out.converged = true;
      return out;
    }
    if (out.iterations == o.max_newton_iterations) return out;
    tangent_matrix(forces, X, t, K);
    S.resize(0, 0);
    bool accepted = false;
    while (!accepted) {
      if (mu > o.shift && S.size() == 0) S = coupling_laplacian(K);
      const Eigen::SparseMatrix<double> Ks = mu > o.shift ? Eigen::SparseMatrix<double>(K + mu * S) : K;
      if (solver.factorize(Ks) && solver.solve(as_vector(F), dx)) {
        const Eigen::Map<const Eigen::Matrix3Xd> DX(dx.data(), 3, X.cols());
        double a = 1.0;
        for (int h = 0; h <= max_halvings && !accepted; ++h, a *= 0.5) {
          Eigen::Matrix3Xd Xn = X + a * DX;
          Eigen::Matrix3Xd Fn = total_force(forces, Xn, t);
          const double rn = Fn.norm();
          if (std::isfinite(rn) && rn <= (1.0 - armijo * a) * out.residual) {
            mu = std::max(mu * std::clamp(rn / out.residual, 0.01, 1.0), o.shift);
            X = std::move(Xn);
            F = std::move(Fn);
            out.residual = rn;
            accepted = true;
          }
        }
      }
      if (!accepted) {
        mu = std::max(mu * 10.0, first_shift);
        if (mu > max_shift) return out;
      }
    }
  }
  return out;
}

}  // namespace

StaticResult solve_static(const ForceSum& forces, const Eigen::Matrix3Xd& X0, const StaticOptions& o) {
  StaticResult res;
  res.X = X0;
  std::vector<Eigen::Triplet<double>> probe;
  const bool has_tangent = forces.add_tangent(X0, o.t_end, probe);
  probe = {};

  LinearSolve solver(o.linear_solver);
  double mu = o.shift;
  const double t_end = o.t_end;
  double t = 0.0, dt = o.first_step * t_end, dt_prev = 0.0;
  std::optional<Eigen::Matrix3Xd> X_prev;  // the equilibrium before the last, for the predictor

  auto relax_at = [&](double t_try, Eigen::Matrix3Xd& X) {
    RelaxationOptions ro;
    ro.max_iterations = o.max_relaxation_iterations;
    ro.tolerance = converged_below(forces, X, t_try, o);
    const RelaxationResult r = relax(forces, t_try, X, ro);
    res.relaxation_iterations += r.iterations;
    return r;
  };

  // The start may not be in equilibrium at t = 0 (pre-tension): solve there first.
  bool first = true;
  while (first || t < t_end) {
    const double t_try = first ? 0.0 : std::min(t + dt, t_end);
    const double step = t_try - t;
    Eigen::Matrix3Xd X = res.X;
    if (X_prev && dt_prev > 0.0) X += (step / dt_prev) * (res.X - *X_prev);  // secant predictor
    LoadStepLog entry{t_try, step, 0, 0.0, false, "newton"};
    if (has_tangent) {
      const NewtonOutcome n = newton(forces, t_try, X, o, solver, mu);
      entry.iterations = n.iterations;
      entry.residual = n.residual;
      entry.converged = n.converged;
      res.iterations += n.iterations;
    }
    const bool give_up_newton = !has_tangent || (!entry.converged && step <= o.min_step * t_end);
    if (!entry.converged && give_up_newton && o.dynamic_relaxation) {
      res.log.push_back(entry);
      X = res.X;
      const RelaxationResult r = relax_at(t_try, X);
      entry = {t_try, step, r.iterations, r.residual, r.converged, "relaxation"};
      if (!r.converged && has_tangent) {
        // Relaxation got past what stopped Newton (a mechanism, a snap) but converges
        // slowly near equilibrium: let Newton finish from where it got to.
        res.log.push_back(entry);
        const NewtonOutcome n = newton(forces, t_try, X, o, solver, mu);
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
      if (entry.method != "relaxation" && entry.iterations <= 6) dt = std::min(2.0 * dt, o.max_step * t_end);
      first = false;
    } else if (give_up_newton) {
      break;  // neither Newton nor relaxation reached equilibrium at the smallest step
    } else if (first) {
      break;  // not even the unloaded start converges
    } else {
      dt = 0.5 * step;
      X_prev.reset();  // the predictor may be what failed
      dt = std::max(dt, o.min_step * t_end * 0.999);
    }
  }
  res.load_factor = t_end > 0.0 ? t / t_end : 1.0;
  res.converged = t >= t_end && !res.log.empty() && res.log.back().converged;
  if (!res.converged) res.residual = total_force(forces, res.X, t).norm();
  return res;
}

}  // namespace ib
