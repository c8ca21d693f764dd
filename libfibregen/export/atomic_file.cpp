#include "export/atomic_file.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>

namespace fg {

void commit_file_atomically(const std::filesystem::path& file,
                            const std::function<void(const std::filesystem::path&)>& write) {
  std::filesystem::path temporary = file;
  temporary += fmt::format(".tmp-{}", static_cast<long>(::getpid()));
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
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw InputError(fmt::format("{}: cannot create it", file.string()));
    write(out);
    out.flush();
    if (!out) throw InputError(fmt::format("{}: writing failed", file.string()));
  });
}

}  // namespace fg
