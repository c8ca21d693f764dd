#include "post/pvd_series.hpp"

#include "network/atomic_file.hpp"

#include <fmt/format.h>

namespace fg {

void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries)
    xml += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       e.time, e.file);
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(file, xml);
}

}  // namespace fg
