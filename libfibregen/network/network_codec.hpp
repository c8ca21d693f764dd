#pragma once
// Private to network_io.cpp: the streaming reader (network_reader.cpp) and writer
// (network_writer.cpp) behind read_network / write_network. Neither builds a JSON DOM:
// at 1e6 points and 2e6 segments nlohmann's DOM costs ~4 s and ~0.8 GB, the SAX reader a
// fraction of a second and little more than the network itself (docs/benchmarks.md).

#include "network/network.hpp"

#include <cstdio>
#include <filesystem>

namespace fg {

enum class NetworkEncoding { json, cbor };

// From the extension: ".json" or ".cbor"; anything else is an InputError naming the file.
NetworkEncoding network_encoding(const std::filesystem::path& file);

// Parses the file into a Network, checking types, shapes and sizes as it goes (InputError
// with the file and JSON path). Value rules are left to validate_network().
Network parse_network(const std::filesystem::path& file, NetworkEncoding encoding);

// Writes the network to an open file. Throws std::runtime_error on I/O failure.
void emit_network(std::FILE* out, const Network& network, NetworkEncoding encoding);

}  // namespace fg
