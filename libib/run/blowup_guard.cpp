#include "run/blowup_guard.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ib {

BlowupGuard::BlowupGuard(const GuardSpec& spec, bool has_loads, double initial_energy)
    : spec_(spec), has_loads_(has_loads), initial_energy_(initial_energy) {}

std::optional<std::string> BlowupGuard::check_positions(const Eigen::Matrix3Xd& X) const {
  // allFinite() is one vectorised pass; only on failure look for the first bad point.
  if (X.allFinite()) return std::nullopt;
  for (Eigen::Index k = 0; k < X.cols(); ++k)
    if (!X.col(k).allFinite())
      return fmt::format("position of point {} is not finite ({}, {}, {})", k, X(0, k), X(1, k), X(2, k));
  return std::nullopt;
}

std::optional<std::string> BlowupGuard::check(const GuardSample& s) {
  if (!std::isfinite(s.max_speed)) return fmt::format("max |u| is not finite ({})", s.max_speed);
  if (!std::isfinite(s.kinetic) || !std::isfinite(s.elastic))
    return fmt::format("energy is not finite (kinetic {}, elastic {})", s.kinetic, s.elastic);
  if (s.cfl > spec_.max_cfl)
    return fmt::format("CFL number {:.3g} > guard.max_cfl = {} (max |u| = {:.3e} m/s)", s.cfl,
                       spec_.max_cfl, s.max_speed);

  const double energy = s.kinetic + s.elastic;
  if (!has_loads_ && initial_energy_ > 0.0 && energy > spec_.energy_bound * initial_energy_)
    return fmt::format("total energy {:.3e} J > guard.energy_bound = {} x the initial {:.3e} J "
                       "(kinetic {:.3e} J, elastic {:.3e} J)",
                       energy, spec_.energy_bound, initial_energy_, s.kinetic, s.elastic);

  // Compare with the sample at least `window` steps older.
  history_.emplace_back(s.step, energy);
  while (history_.size() > 2 && history_[1].first <= s.step - spec_.window) history_.pop_front();
  const auto& [old_step, old_energy] = history_.front();
  if (s.step >= 4 * spec_.window && s.step - old_step >= spec_.window && old_energy > 0.0 &&
      energy > spec_.energy_growth * old_energy)
    return fmt::format("total energy grew {:.3g}-fold in {} steps (from {:.3e} J at step {} to "
                       "{:.3e} J; guard.energy_growth = {} per {} steps)",
                       energy / old_energy, s.step - old_step, old_energy, old_step, energy,
                       spec_.energy_growth, spec_.window);
  return std::nullopt;
}

}  // namespace ib
