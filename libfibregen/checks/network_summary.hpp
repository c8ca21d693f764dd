#pragma once
// The summary fibregen prints at the end: counts, area per region, the range of segment
// stiffness and rest length, and the stiffest spring, which sets an explicit solver's time
// step (dt ~ sqrt(m / s_max)); with bending (issue 8) also the beams' stiffness range.

#include "network/network.hpp"

#include <string>
#include <vector>

namespace fg {

struct NetworkSummary {
  Index points = 0, segments = 0, elements = 0, chords = 0, tethers = 0;
  std::vector<double> region_area;  // [m^2], per region
  double min_stiffness = 0, max_stiffness = 0;      // segments [N/m]
  double min_rest_length = 0, max_rest_length = 0;  // [m]
  Index stiffest_segment = -1;
  std::string stiffest_owner;  // "region 'anterior'" or "chord 'chord_1'"
  double max_tether_stiffness = 0;  // [N/m]
  Index beams = 0;
  double min_beam_stiffness = 0, max_beam_stiffness = 0;  // k_b [N/m]
};

NetworkSummary summarize_network(const Network& network);

// Human-readable lines, one fact each.
std::vector<std::string> summary_lines(const Network& network, const NetworkSummary& summary);

}  // namespace fg
