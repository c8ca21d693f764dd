#pragma once
// Opening and closing times of a valve from its orifice-area series a(t): the one rule that
// ibsolve (ib::valve_times, logged at the end of a run) and ibpost (fg::valve_events, in
// summary.json) both report. The valve is open while a(t) > min(a) + fraction (max(a) -
// min(a)): measured from the minimum, not from zero, because the orifice probe counts the
// whole section disc outside the leaflets (a closed valve in a tube already shows most of
// it). Opening = upward crossing, closing = downward crossing, each time interpolated
// linearly between the two samples around it. Header-only, so that libib uses it without
// linking ibpost's library.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace fg {

struct ValveCrossings {
  double threshold = 0.0;                // [m^2]; 0 when the area never changes
  std::vector<double> opening, closing;  // [s]
};

// t and a of equal size (the callers check).
inline ValveCrossings valve_crossings(const std::vector<double>& t, const std::vector<double>& a,
                                      double fraction) {
  ValveCrossings v;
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

}  // namespace fg
