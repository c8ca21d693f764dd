#pragma once
// IbState <-> Checkpoint: every field of the state that the next step reads (positions,
// velocity, the previous convective term, t, step), stored bit for bit, so that a resumed
// run continues exactly as an uninterrupted one would.

#include "integrators/ib_integrator.hpp"
#include "output/checkpoint_io.hpp"

#include <filesystem>
#include <string>

namespace ib {

Checkpoint checkpoint_of(const IbState& state, std::string metadata);

// Throws fg::InputError naming `file` if the checkpoint does not fit the grid or the
// number of points.
IbState state_of(const Checkpoint& c, const Grid& grid, Index num_points,
                 const std::filesystem::path& file);

}  // namespace ib
