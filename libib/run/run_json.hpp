#pragma once
// run.json of a results folder (docs/results-format.md): what ran (the resolved scene,
// the structures and where their points sit in the frames), with which build, how far it
// got and where the time went.

#include "integrators/ib_integrator.hpp"
#include "run/run_simulation.hpp"
#include "run/scene_setup.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace ib {

// Wall-clock seconds of the driver's own phases.
struct RunTimes {
  double setup = 0.0;       // networks, forces, FFT plans, initial state and output
  double loop = 0.0;        // the time loop, everything in it
  double guard = 0.0;       // blow-up checks
  double output = 0.0;      // frames, probes (with their pressure solves), log, snapshots
  double checkpoint = 0.0;
  double total = 0.0;
  std::int64_t steps = 0;   // steps taken by this invocation
};

struct RunInfo {
  const Scene* scene = nullptr;
  const SceneSetup* setup = nullptr;
  int threads = 1;
  std::optional<std::int64_t> resumed_from;
};

// status: "running", "completed", "interrupted" or "failed". `phases` may be null (static).
nlohmann::json run_json(const RunInfo& info, const char* status, const RunSummary& summary,
                        const RunTimes& times, const PhaseTimes& phases);

// The stable-dt estimate of the scene's springs on its grid (run/stable_dt.hpp).
StableDt stable_dt_of(const Scene& scene, const SceneSetup& setup);

// "time_step" of run.json: dt, whether it was "auto" (and its safety factor), the stable
// estimate, dt / estimate and the spring that sets the estimate, with the formula.
nlohmann::json time_step_json(const Scene& scene, const SceneSetup& setup);

// The structures block alone (static mode writes it too): per structure its network, where
// its points are in the frames, its counts, and its placement (rotation, translate).
nlohmann::json structures_json(const Scene& scene, const SceneSetup& setup);

}  // namespace ib
