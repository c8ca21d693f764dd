#pragma once
// Reading and writing network files (docs/network-format.md). The encoding follows the
// file extension: ".json" text, ".cbor" binary CBOR with the same structure.

#include "network/network.hpp"

#include <filesystem>

namespace fg {

// Reads and validates a network file. Throws InputError whose message names the file and
// the JSON path, e.g. "net.json: segments[41][2]: stiffness must be > 0, got -3".
Network read_network(const std::filesystem::path& file);

// Writes atomically (temporary file + rename): on failure nothing is left at `file`.
// Doubles are written so that they read back bit for bit.
void write_network(const std::filesystem::path& file, const Network& network);

// Throws InputError if the network breaks an invariant the reader checks (indices in
// range, positive stiffness and rest length, finite numbers, distinct element and beam points).
// `where` prefixes the messages (usually the file name).
void validate_network(const Network& network, const std::string& where);

}  // namespace fg
