#pragma once
// SHA-256 (FIPS 180-4), recorded in the network's `source` so a network can be traced to the
// exact mesh bytes it came from. Small and dependency-free; ~200 MB/s.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace fg {

// Lower-case hex digest of the bytes.
std::string sha256_hex(std::string_view bytes);

// Lower-case hex digest of a file's bytes; throws InputError if it cannot be read.
std::string sha256_hex_of_file(const std::filesystem::path& file);

}  // namespace fg
