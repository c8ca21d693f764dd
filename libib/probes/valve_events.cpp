#include "probes/valve_events.hpp"

#include <algorithm>
#include <stdexcept>

namespace ib {

ValveTimes valve_times(const std::vector<double>& t, const std::vector<double>& a, double fraction) {
  if (t.size() != a.size()) throw std::invalid_argument("valve_times: t and a differ in size");
  ValveTimes v;
  if (a.empty()) return v;
  const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
  if (!(*hi > *lo)) return v;  // the area never changes: no events
  v.threshold = *lo + fraction * (*hi - *lo);
  for (std::size_t i = 1; i < a.size(); ++i) {
    const bool was = a[i - 1] > v.threshold, is = a[i] > v.threshold;
    if (was == is) continue;
    const double w = (v.threshold - a[i - 1]) / (a[i] - a[i - 1]);
    (is ? v.opening : v.closing).push_back(t[i - 1] + w * (t[i] - t[i - 1]));
  }
  return v;
}

}  // namespace ib
