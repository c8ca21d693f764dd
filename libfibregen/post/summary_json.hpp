#pragma once
// summary.json (docs/ibpost.md): the chosen frame's per-region maxima with their element and
// position, chord maxima and largest displacement; one line per processed frame; and the
// valve events from the probes when they exist.

#include "post/frame_summary.hpp"
#include "post/probe_series.hpp"

#include <optional>
#include <string>
#include <vector>

namespace fg {

struct SummaryInput {
  std::string generator;           // "ibpost X.Y.Z (rev)"
  std::string network_file;
  std::string source;              // results folder or positions file
  FrameSummary chosen;             // the frame elements.csv is written for
  std::vector<FrameSummary> frames;  // every processed frame, in order
  std::optional<std::string> probe_file;
  std::optional<ValveEvents> valve;
  std::vector<std::string> probe_names;
};

std::string summary_json_text(const SummaryInput& in);

}  // namespace fg
