#include "run/run_static.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

namespace ib {

// TEMPORARY until ib::statics exists: says so instead of pretending.
RunSummary run_static(const Scene& scene, const RunOptions&) {
  throw fg::InputError(fmt::format("{}: mode \"static\": the structure-only solver (ib::statics) "
                                   "is not part of this build yet", scene.file.string()));
}

}  // namespace ib
