#pragma once
// The blow-up guard: explicit IB is only conditionally stable (the stiffest spring sets
// the time-step limit), and an unstable run grows exponentially. The guard looks at each
// checked state and reports the first of
//   - a NaN or Inf in the positions or in max |u|,
//   - CFL = max |u| dt / h above guard.max_cfl,
//   - the total energy growing by more than guard.energy_growth over guard.window steps
//     (from step 4 window on: a load ramp's growth from zero is polynomial, not this),
//   - without loads or flow driving, the total energy above guard.energy_bound times its
//     initial value (a passive system in a viscous fluid can only lose energy).

#include "scene/scene.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>

namespace ib {

struct GuardSample {
  std::int64_t step = 0;
  double time = 0.0;
  double max_speed = 0.0;  // [m/s]
  double cfl = 0.0;
  double kinetic = 0.0;    // [J]
  double elastic = 0.0;    // [J]
};

class BlowupGuard {
 public:
  // has_loads: something does work on the system (pressure loads, flow driving), so the
  // energy bound does not apply. initial_energy: total energy of the run's first state
  // (kept across a resume).
  BlowupGuard(const GuardSpec& spec, bool has_loads, double initial_energy);

  // NaN/Inf in the positions; checked every step (cheap).
  std::optional<std::string> check_positions(const Eigen::Matrix3Xd& X) const;
  // The energy and CFL checks on one sample; returns what blew up, or nothing.
  std::optional<std::string> check(const GuardSample& s);

 private:
  GuardSpec spec_;
  bool has_loads_;
  double initial_energy_;
  std::deque<std::pair<std::int64_t, double>> history_;  // (step, total energy)
};

}  // namespace ib
