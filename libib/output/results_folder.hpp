#pragma once
// The results folder of a run (docs/results-format.md):
//   run.json                   resolved scene, version, timings, step count, status
//   frames/frame_<step>.bin    fibre-point positions at each output time (fg::write_frame)
//   probes.csv                 time,<probe columns>, one row per output time
//   snapshots/fluid_<step>.vti fluid velocity and pressure on request (write_vti)
//   log.txt                    step, time, max |u|, CFL, kinetic and elastic energy
//   checkpoint.bin             the last checkpoint (checkpoint_io.hpp)
// Rows are flushed as they are written, so a crashed run leaves whole lines; files that
// are rewritten (run.json, frames, snapshots, checkpoints) go through temp + rename.

#include "network/frame_io.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace ib {

struct LogRow {
  std::int64_t step = 0;
  double time = 0.0;      // [s]
  double max_speed = 0.0; // max |u| on the grid [m/s]
  double cfl = 0.0;       // max |u| dt / h
  double kinetic = 0.0;   // fluid kinetic energy [J]
  double elastic = 0.0;   // elastic energy of the structures [J]
};

class ResultsFolder {
 public:
  // Creates `dir` and its subfolders and starts probes.csv and log.txt. With `resume_step`,
  // keeps what an earlier run wrote up to and including that step (rows of probes.csv up to
  // `resume_time`) and deletes frames and snapshots after it, so that the continued run
  // leaves the same folder as an uninterrupted one.
  ResultsFolder(std::filesystem::path dir, std::vector<std::string> probe_columns,
                std::optional<std::int64_t> resume_step = std::nullopt, double resume_time = 0.0);

  // With resume_step: the rows of probes.csv kept from the earlier run, each [time, values...]
  // in the order of probe_columns (a row that does not parse is skipped); else empty. What a
  // probe that keeps a history (the orifice area's opening times) restores on --resume.
  const std::vector<std::vector<double>>& kept_probe_rows() const { return kept_probe_rows_; }

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path checkpoint_path() const { return dir_ / "checkpoint.bin"; }
  std::filesystem::path snapshot_path(std::int64_t step) const;
  std::filesystem::path run_json_path() const { return dir_ / "run.json"; }

  void write_frame(const fg::Frame& frame) const;
  void add_probe_row(double time, const std::vector<double>& values);
  void add_log_row(const LogRow& row);
  void write_run_json(const nlohmann::json& run) const;  // atomic

 private:
  std::filesystem::path dir_;
  std::size_t num_probe_columns_ = 0;
  std::vector<std::vector<double>> kept_probe_rows_;
  std::ofstream probes_;
  std::ofstream log_;
};

// The line log.txt and the console show for a row.
std::string format_log_row(const LogRow& row);

}  // namespace ib
