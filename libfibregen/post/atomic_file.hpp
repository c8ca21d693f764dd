#pragma once
// Writing files so that a reader never sees half of one: write "<file>.tmp", then rename.

#include <filesystem>
#include <string_view>

namespace fg {

// Throws std::runtime_error naming the file when it cannot be written.
void write_file_atomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace fg
