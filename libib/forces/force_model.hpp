#pragma once
// The force interface of the IB solver: every Lagrangian force (springs, tethers, pressure
// loads, bending, contact) is a ForceModel that adds its nodal forces for the current
// positions. The integrator sums the models a scene asks for and nothing else, so a force
// model that a scene does not use costs nothing.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>
#include <vector>

namespace ib {

class ForceModel {
 public:
  virtual ~ForceModel() = default;

  // Adds this model's force on each point [N] to F (3 x #points), for positions X [m]
  // at time t [s]. Must not resize F.
  virtual void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const = 0;

  // Stored elastic energy [J] at X (0 for non-conservative loads such as pressure).
  virtual double energy(const Eigen::Matrix3Xd& X, double t) const = 0;

  // Adds the tangent stiffness K = -dF/dX (3N x 3N, entry (3i+a, 3j+b)) as triplets, for the
  // structure-only static solver (Newton). Returns false if the model has no analytic
  // tangent; the static solver then falls back to dynamic relaxation.
  virtual bool add_tangent(const Eigen::Matrix3Xd& /*X*/, double /*t*/,
                           std::vector<Eigen::Triplet<double>>& /*K*/) const {
    return false;
  }

  // Short name for logs and timing tables ("springs", "tethers", "pressure:leaflet").
  virtual std::string name() const = 0;
};

}  // namespace ib
