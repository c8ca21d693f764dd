#include "statics/dynamic_relaxation.hpp"

#include "forces/force_sum.hpp"

#include <cmath>
#include <vector>

namespace ib {

namespace {

// m_i = 1/2 sum_j |K_ij| from the models' tangent triplets. A model without a tangent
// contributes nothing, so the masses are doubled as a margin in that case.
Eigen::VectorXd gershgorin_masses(const ForceModel& forces, const Eigen::Matrix3Xd& X, double t) {
  std::vector<Eigen::Triplet<double>> K;
  const bool complete = forces.add_tangent(X, t, K);
  Eigen::VectorXd m = Eigen::VectorXd::Zero(X.size());
  for (const auto& e : K) m[e.row()] += std::abs(e.value());
  m *= complete ? 0.5 : 1.0;
  const double floor = 1e-2 * std::max(m.mean(), 1e-300);  // dofs with no stiffness yet
  return m.cwiseMax(floor);
}

}  // namespace

RelaxationResult relax(const ForceModel& forces, double t, Eigen::Matrix3Xd& X,
                       const RelaxationOptions& options) {
  RelaxationResult r;
  Eigen::Map<Eigen::VectorXd> x(X.data(), X.size());
  Eigen::VectorXd v = Eigen::VectorXd::Zero(X.size());
  Eigen::VectorXd m = gershgorin_masses(forces, X, t);
  double kinetic_prev = 0.0;
  for (r.iterations = 0; r.iterations < options.max_iterations; ++r.iterations) {
    const Eigen::Matrix3Xd F = total_force(forces, X, t);
    const Eigen::Map<const Eigen::VectorXd> f(F.data(), F.size());
    r.residual = f.norm();
    if (!std::isfinite(r.residual)) return r;
    if (r.residual <= options.tolerance) {
      r.converged = true;
      return r;
    }
    v += f.cwiseQuotient(m);
    const double kinetic = 0.5 * v.cwiseProduct(m).dot(v);
    if (kinetic < kinetic_prev) {
      // Past a kinetic-energy peak: stop there (the peak is near a minimum along the path).
      v.setZero();
      kinetic_prev = 0.0;
      continue;
    }
    kinetic_prev = kinetic;
    x += v;
    if (options.mass_update_every > 0 && (r.iterations + 1) % options.mass_update_every == 0) {
      // New masses for the stiffness the structure has now; the momentum is kept.
      const Eigen::VectorXd m_new = gershgorin_masses(forces, X, t);
      v = v.cwiseProduct(m).cwiseQuotient(m_new);
      m = m_new;
      kinetic_prev = 0.5 * v.cwiseProduct(m).dot(v);
    }
  }
  return r;
}

}  // namespace ib
