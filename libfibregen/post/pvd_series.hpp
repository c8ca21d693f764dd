#pragma once
// A ParaView collection (.pvd): the time series of one kind of dataset, one file per frame.

#include <filesystem>
#include <string>
#include <vector>

namespace fg {

struct PvdEntry {
  double time = 0.0;  // [s]
  std::string file;   // relative to the .pvd
};

// Writes atomically.
void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

}  // namespace fg
