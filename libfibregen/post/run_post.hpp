#pragma once
// The ibpost pipeline (docs/ibpost.md): read and validate every input, then for each chosen
// frame rebuild the elements and compute strains and stresses, and write the outputs into a
// staging folder that replaces the destination only when everything succeeded.
//
//   read network -> select frames (point counts checked) -> read probes -> per frame:
//   fields (Eqs. 7-8, App. A, Sec. 2.3.1) -> .vtp -> summary; last frame: elements.csv,
//   plot data -> .pvd, summary.json, export network -> plots (python) -> commit

#include "post/probe_series.hpp"
#include "post/vtk_output.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fg {

enum class FrameSelection { all, last, times };

struct PostOptions {
  std::filesystem::path network;
  // Exactly one of: a results folder (frames in results/frames) or a positions file (a
  // network file whose points are the deformed positions).
  std::optional<std::filesystem::path> results;
  std::optional<std::filesystem::path> positions;
  std::filesystem::path output;  // destination folder

  // Which of the run's structures (RESULTS/run.json "structures") is NETWORK; default: the
  // one whose network file is NETWORK (same file, else same file name).
  std::optional<int> structure;

  FrameSelection frames = FrameSelection::last;
  std::vector<double> times;  // FrameSelection::times: the frame nearest each time [s]

  std::optional<std::filesystem::path> export_network;  // the network at the chosen frame

  bool vtk = true, csv = true, summary = true, plots = true;
  VtkCompression compression = VtkCompression::none;
  ProbeColumns probe_columns;

  // Plots: tools/ibplot.py run by `python` (Debian's /usr/bin/python3 has numpy/matplotlib).
  std::string python = "/usr/bin/python3";
  std::filesystem::path plot_script;
  std::optional<std::filesystem::path> snapshot;  // fluid .vti; default: found in results
  int slice_normal = 1;                           // 0 x, 1 y, 2 z
  double slice_at = NAN;                          // default: the valve's centroid

  std::string generator = "ibpost";  // recorded in summary.json
};

struct PostReport {
  std::size_t frames = 0;    // chosen
  std::size_t computed = 0;  // frames whose fields were computed (only the last one where no
                             // output asked for needs the others: no .vtp, no summary.json)
  std::vector<std::filesystem::path> written;  // relative to the destination
  std::vector<std::string> warnings;
};

// Throws InputError for bad input (nothing is written then), std::runtime_error for I/O
// failures (nothing is left half-written).
PostReport run_post(const PostOptions& options);

}  // namespace fg
