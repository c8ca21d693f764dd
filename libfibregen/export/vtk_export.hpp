#pragma once
// The network as VTK XML PolyData (.vtp) for ParaView: fibre points as points, segments as
// lines (VTK_LINE cells) with cell data "region" (-1 for chords), "material" (-1 for chords),
// "chord" (-1 for leaflet fibres), "stiffness" [N/m] and "rest_length" [m]; point data
// "tether_stiffness" (0 where untethered). Binary appended data, uncompressed (zlib is slow
// at 1e6 points). Written atomically.

#include "network/network.hpp"

#include <filesystem>

namespace fg {

void write_network_vtp(const std::filesystem::path& file, const Network& network);

}  // namespace fg
