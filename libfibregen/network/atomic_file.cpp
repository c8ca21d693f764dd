#include "network/atomic_file.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <system_error>

namespace fg {
namespace {

// The pid keeps two processes writing the same target apart.
std::string temporary_tag() { return fmt::format(".tmp-{}", static_cast<long>(::getpid())); }

}  // namespace

void commit_file_atomically(const std::filesystem::path& file,
                            const std::function<void(const std::filesystem::path&)>& write) {
  std::filesystem::path temporary = file;
  temporary += temporary_tag();
  try {
    write(temporary);
    std::error_code ec;
    std::filesystem::rename(temporary, file, ec);
    if (ec) throw InputError(fmt::format("{}: cannot write it: {}", file.string(), ec.message()));
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write) {
  commit_file_atomically(file, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(fmt::format("{}: cannot create it", file.string()));
    write(out);
    out.flush();
    if (!out) throw InputError(fmt::format("{}: writing failed (disk full?)", file.string()));
  });
}

void write_file_atomically(const std::filesystem::path& file, std::string_view bytes) {
  write_file_atomically(file, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

AtomicFileGroup::~AtomicFileGroup() {
  if (committed_) return;
  std::error_code ignored;  // never throw from a destructor
  for (const auto& [temporary, target] : files_) std::filesystem::remove(temporary, ignored);
}

std::filesystem::path AtomicFileGroup::add(const std::filesystem::path& file) {
  if (file.filename().empty()) throw InputError(fmt::format("{}: expected a file name, not a directory", file.string()));
  const std::filesystem::path dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(fmt::format("{}: cannot write it: there is no directory '{}'", file.string(), dir.string()));
  std::filesystem::path temporary = file.parent_path() / (file.stem().string() + temporary_tag() + file.extension().string());
  files_.emplace_back(temporary, file);
  return temporary;
}

std::filesystem::path AtomicFileGroup::add_prefix(const std::filesystem::path& prefix,
                                                  std::span<const char* const> suffixes) {
  std::filesystem::path temporary_prefix = prefix;
  temporary_prefix += temporary_tag();
  for (const char* suffix : suffixes) {
    std::filesystem::path file = prefix, temporary = temporary_prefix;
    file += suffix;
    temporary += suffix;
    add(file);  // checks the directory
    files_.back().first = temporary;
  }
  return temporary_prefix;
}

void AtomicFileGroup::commit() {
  for (std::size_t k = 0; k < files_.size(); ++k) {
    std::error_code ec;
    std::filesystem::rename(files_[k].first, files_[k].second, ec);
    if (!ec) continue;
    // Undo: nothing of this group stays, neither the targets renamed so far nor the temporaries.
    std::error_code ignored;
    for (std::size_t j = 0; j < k; ++j) std::filesystem::remove(files_[j].second, ignored);
    for (std::size_t j = k; j < files_.size(); ++j) std::filesystem::remove(files_[j].first, ignored);
    committed_ = true;
    throw InputError(fmt::format("{}: cannot write it: {}", files_[k].second.string(), ec.message()));
  }
  committed_ = true;
}

}  // namespace fg
