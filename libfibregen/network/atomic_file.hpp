#pragma once
// Output files appear whole or not at all. Each is written to a temporary beside it (the same
// directory, so the rename is atomic on one filesystem) and renamed over the target once it
// is complete; on failure the temporary is removed. Shared by fibregen and ibpost.
//
// AtomicFileGroup extends this to several files: a tool whose run makes several outputs
// (fibregen: the network, IBAMR and VTK files) writes them all to temporaries and renames
// them only when every one of them was written, so a failure in the last leaves none.

#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace fg {

// `write` fills the stream. Throws InputError naming `file` if it cannot be written.
void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write);

// The same for bytes already in memory.
void write_file_atomically(const std::filesystem::path& file, std::string_view bytes);

// For writers that take a file name (VTK): `write(temporary)` creates the temporary.
void commit_file_atomically(const std::filesystem::path& file,
                            const std::function<void(const std::filesystem::path&)>& write);

// Several output files that appear together or not at all:
//   AtomicFileGroup outputs;
//   write_network(outputs.add("net.json"), network);    // writes "net.tmp-<pid>.json"
//   write_network_vtp(outputs.add("net.vtp"), network);
//   outputs.commit();                                    // renames both
// Temporaries keep the target's extension (writers choose the encoding by it). If commit() is
// not reached, the destructor removes every temporary and no target is touched. If a rename
// in commit() fails, the targets renamed before it are removed too (their older contents, if
// any, are gone: a rename has replaced them) and InputError names the file.
class AtomicFileGroup {
 public:
  AtomicFileGroup() = default;
  ~AtomicFileGroup();
  AtomicFileGroup(const AtomicFileGroup&) = delete;
  AtomicFileGroup& operator=(const AtomicFileGroup&) = delete;

  // The temporary to write `file` under. Throws InputError naming `file` if its directory
  // does not exist (checked here, so a tool can add its outputs before the expensive work).
  std::filesystem::path add(const std::filesystem::path& file);

  // For writers that take a prefix and append suffixes (IBAMR's PREFIX.vertex, ...): adds
  // prefix + suffix for each suffix and returns the temporary prefix to pass to the writer.
  std::filesystem::path add_prefix(const std::filesystem::path& prefix, std::span<const char* const> suffixes);

  // Renames every temporary to its target, in the order added.
  void commit();

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // (temporary, target)
  bool committed_ = false;
};

}  // namespace fg
