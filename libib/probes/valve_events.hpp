#pragma once
// Opening and closing times of the valve from its orifice-area series a(t), by default open
// above 10 % of the way from the series' minimum to its maximum: the rule of
// post/valve_crossings.hpp, shared with ibpost's fg::valve_events (docs/ibpost.md), so both
// report the same times (examples/mitral: a closed valve already shows 2 166 of the tube's
// 2 463 mm^2, hence the minimum as the base).

#include "post/valve_crossings.hpp"

#include <vector>

namespace ib {

using ValveTimes = fg::ValveCrossings;  // threshold [m^2], opening and closing times [s]

// threshold = min(a) + fraction * (max(a) - min(a)). Throws std::invalid_argument unless t
// and a have equal sizes.
ValveTimes valve_times(const std::vector<double>& t, const std::vector<double>& a, double fraction = 0.1);

}  // namespace ib
