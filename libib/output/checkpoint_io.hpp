#pragma once
// Checkpoints: everything a run needs to continue bit for bit (docs/results-format.md).
// The driver packs its state into named arrays of doubles; this file only stores them.
//
// One little-endian binary file:
//   magic "IBCHKPT1", uint32 version (1), uint32 number of arrays,
//   int64 step, float64 time [s], uint64 metadata length, metadata (JSON text),
//   per array: uint32 name length, name, uint64 count, count x float64,
//   uint64 FNV-1a hash of every byte before it.
// Written to a temporary file, flushed and renamed, so a crash never leaves half a file;
// the hash catches a file damaged later.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ib {

struct Checkpoint {
  std::int64_t step = 0;
  double time = 0.0;  // [s]
  std::string metadata;  // JSON text: what produced it (sizes, grid), checked on resume
  std::vector<std::pair<std::string, std::vector<double>>> arrays;

  // The array named `name`; throws fg::InputError naming `file` if absent or of another size.
  const std::vector<double>& array(const std::string& name, std::size_t expected_size,
                                   const std::filesystem::path& file) const;
};

// Throws std::runtime_error on I/O failure (nothing is left at `file` then).
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);

// Throws fg::InputError naming the file if it is missing, truncated, damaged or not a
// checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace ib
