#pragma once
// Mode "static": the structure alone, no fluid and no FFT. The equilibrium of springs,
// tethers and follower pressure from ib::statics (Newton with load stepping), written as
// one frame (step 0 = the initial positions, step 1 = the equilibrium) plus run.json with
// the iterations and the residual, so that ibpost reads it like any dynamic run.

#include "run/run_simulation.hpp"

namespace ib {

RunSummary run_static(const Scene& scene, const RunOptions& options);

}  // namespace ib
