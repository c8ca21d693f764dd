#pragma once
// Dynamic relaxation with kinetic damping (Day; Barnes): the fictitious dynamics
//   M dV/dtau = F(X, t),  dX/dtau = V   (unit pseudo time step)
// with a diagonal mass per degree of freedom from the Gershgorin bound of the tangent,
// m_i = 1/2 sum_j |K_ij| (stable for the explicit scheme), and the velocity zeroed at every
// peak of the kinetic energy. Slow but globally robust: the static solver's fallback where
// Newton fails (mechanisms, snap-through, contact chatter).

#include "forces/force_model.hpp"

namespace ib {

struct RelaxationOptions {
  int max_iterations = 200000;
  double tolerance = 0.0;  // stop when ||F||_2 <= tolerance [N]
  int mass_update_every = 200;  // rebuild the masses from the current tangent
};

struct RelaxationResult {
  int iterations = 0;
  double residual = 0.0;  // ||F||_2 at the end [N]
  bool converged = false;
};

// Relaxes X in place at load time t.
RelaxationResult relax(const ForceModel& forces, double t, Eigen::Matrix3Xd& X,
                       const RelaxationOptions& options);

}  // namespace ib
