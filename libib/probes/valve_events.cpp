#include "probes/valve_events.hpp"

#include <stdexcept>

namespace ib {

ValveTimes valve_times(const std::vector<double>& t, const std::vector<double>& a, double fraction) {
  if (t.size() != a.size()) throw std::invalid_argument("valve_times: t and a differ in size");
  return fg::valve_crossings(t, a, fraction);
}

}  // namespace ib
