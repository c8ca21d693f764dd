#include "post/atomic_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace fg {

void write_file_atomically(const std::filesystem::path& file, std::string_view bytes) {
  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp.string()));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) {
      out.close();
      std::filesystem::remove(tmp);
      throw std::runtime_error(fmt::format("{}: write failed (disk full?)", tmp.string()));
    }
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace fg
