#pragma once
// Output files appear whole or not at all: write to "<file>.tmp-<pid>" beside it, then
// rename over the target (atomic on one filesystem). On failure the temporary is removed.

#include <filesystem>
#include <functional>
#include <ostream>

namespace fg {

// `write` fills the stream; throws InputError if the file cannot be written.
void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write);

// For writers that take a file name (VTK): `write(temporary)` creates the temporary.
void commit_file_atomically(const std::filesystem::path& file,
                            const std::function<void(const std::filesystem::path&)>& write);

}  // namespace fg
