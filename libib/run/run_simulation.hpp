#pragma once
// The driver of ibsolve: run_simulation(scene, options) reads
//   setup   networks placed, force models built, grid, integrator, initial state
//           (or the checkpoint of --resume), results folder, step-0 output;
//   loop    step -> guard -> output (frames, probes, log, snapshots) -> checkpoint;
//   finish  final checkpoint, run.json with timings.
// Mode "static" solves the structure alone (ib::statics) and writes its equilibrium as
// one frame. Mode "static-ib" is the dynamic loop with the loads ramped, stopped at the first
// output (after the ramps) where the fluid and the points are at rest (StaticIbSpec). Bad input throws fg::InputError; a blow-up returns a failed summary (the tool
// exits 1) after keeping the last good checkpoint.

#include "fluid/fft_planning.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace ib {

struct RunOptions {
  std::filesystem::path output_dir;                // the results folder
  std::optional<std::filesystem::path> resume_dir; // continue from its checkpoint.bin
  int threads = 1;
  bool quiet = false;     // no console log lines and no progress line
  bool progress = true;   // the progress line (drawn only on a terminal)
  FftPlanning fft_planning = FftPlanning::measure;
  std::string wisdom_path;  // FFTW wisdom file ("" = none); the same plans keep a resume exact
  // Stops after this step as if the run were interrupted: no final checkpoint, run.json
  // says "interrupted" (for testing --resume). Negative: run to the end.
  std::int64_t stop_after_step = -1;
  // Asked after every step of modes dynamic and static-ib (may be empty): true ends the run
  // at that step with a checkpoint of it, run.json "interrupted", so that --resume goes on
  // from there and loses nothing (ibsolve sets it on SIGINT and SIGTERM).
  std::function<bool()> stop_requested;
};

struct RunSummary {
  bool ok = true;
  std::string failure;  // when !ok: step, time, what blew up, the stiffest spring
  std::int64_t steps = 0;  // index of the last step taken
  bool interrupted = false;  // stopped before time.end by stop_after_step or stop_requested
  double time = 0.0;       // simulated time reached [s]
  double wall_seconds = 0.0;
  // Mode "static":
  int iterations = 0;
  double residual = 0.0;  // ||F||_2 of the force models at the result [N] (also "static-ib")
  // Mode "static-ib" (at the last settle check):
  double relative_residual = 0.0;       // residual / the largest force model's ||F_m||_2
  double max_speed = 0.0;               // max |u| over the grid nodes [m/s]
  double max_displacement_change = 0.0; // max |dX| over the last output interval [m]
};

RunSummary run_simulation(const Scene& scene, const RunOptions& options);

}  // namespace ib
