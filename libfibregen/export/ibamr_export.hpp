#pragma once
// IBAMR structure files, so the same network runs in IBAMR's IBMethod (0-based indices, as
// IBAMR's IBStandardInitializer reads them):
//   PREFIX.vertex  first line N, then N lines "x y z"                 [m]
//   PREFIX.spring  first line M, then M lines "i j stiffness rest"    [N/m, m]
//   PREFIX.target  first line T, then T lines "i stiffness"           [N/m]
// IBAMR's target points are tethered to the vertex's initial position, which is exactly
// fibregen's tether anchor. Files are written atomically.

#include "network/network.hpp"

#include <array>
#include <filesystem>

namespace fg {

// The files written for a prefix, in this order.
inline constexpr std::array<const char*, 3> ibamr_suffixes{".vertex", ".spring", ".target"};

void write_ibamr_structure(const std::filesystem::path& prefix, const Network& network);

}  // namespace fg
