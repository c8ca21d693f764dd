#pragma once
// Opening and closing times of the valve from its orifice-area series a(t): the valve is
// open while a(t) exceeds a threshold, by default 10 % of the way from the series' minimum
// to its maximum (the same rule as ibpost's fg::valve_events, docs/ibpost.md, so both
// report the same times). Measured from the minimum, not from zero, because the orifice
// probe counts the whole section disc outside the leaflets: a closed valve in a tube
// already shows most of the disc (examples/mitral: 2 166 of 2 463 mm^2), which a fraction of
// the maximum alone would call open from the start.
// Opening = upward crossing of the threshold, closing = downward crossing, each time found
// by linear interpolation between the two samples around it.

#include <vector>

namespace ib {

struct ValveTimes {
  double threshold = 0.0;              // [m^2]
  std::vector<double> opening, closing;  // [s]
};

// threshold = min(a) + fraction * (max(a) - min(a)). Requires t and a of equal size.
ValveTimes valve_times(const std::vector<double>& t, const std::vector<double>& a, double fraction = 0.1);

}  // namespace ib
