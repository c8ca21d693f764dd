#pragma once
// The force interface of the IB solver: every Lagrangian force (springs, tethers, pressure
// loads, bending, contact) is a ForceModel that adds its nodal forces for the current
// positions. The integrator sums the models a scene asks for and nothing else, so a force
// model that a scene does not use costs nothing.

#include <Eigen/Core>

#include <string>

namespace ib {

class ForceModel {
 public:
  virtual ~ForceModel() = default;

  // Adds this model's force on each point [N] to F (3 x #points), for positions X [m]
  // at time t [s]. Must not resize F.
  virtual void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const = 0;

  // Stored elastic energy [J] at X (0 for non-conservative loads such as pressure).
  virtual double energy(const Eigen::Matrix3Xd& X, double t) const = 0;

  // Short name for logs and timing tables ("springs", "tethers", "pressure:leaflet").
  virtual std::string name() const = 0;
};

}  // namespace ib
