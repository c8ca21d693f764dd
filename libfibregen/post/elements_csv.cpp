#include "post/elements_csv.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fg {
namespace {

// Region names go into a CSV field: quote them if they hold a comma, quote or newline.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q(1, '"');
  for (char c : s) {
    if (c == '"') q.push_back('"');
    q.push_back(c);
  }
  q.push_back('"');
  return q;
}

}  // namespace

void write_elements_csv(const std::filesystem::path& file, const PostModel& model,
                        const ElementFields& f) {
  const Network& net = *model.network;
  if (f.size() != net.elements.size() || model.reference_fold_angle_deg.size() != f.size())
    throw std::logic_error("write_elements_csv: fields of another network");
  std::vector<std::string> region(net.regions.size());
  for (std::size_t r = 0; r < region.size(); ++r) region[r] = csv_field(net.regions[r].name);

  const std::array<const std::vector<double>*, 10> columns = {
      &f.area,          &f.principal_green_strain, &f.principal_stretch, &f.principal_eng_strain,
      &f.fibre_strain[0], &f.fibre_strain[1],      &f.fibre_piola[0],    &f.fibre_piola[1],
      &f.fold_angle_deg, &model.reference_fold_angle_deg};

  // Formatted in blocks into one reused buffer and streamed out: a 1e6-element table is
  // ~170 MB, which as one string would cost its first-touch page faults on top.
  auto tmp = file;
  tmp += ".tmp";
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp.string()));
  std::string block;
  constexpr std::size_t block_bytes = 1 << 20;
  block.reserve(block_bytes + 512);
  block += elements_csv_header;
  block += '\n';
  char buf[32];
  for (std::size_t k = 0; k < f.size(); ++k) {
    block.append(buf, std::to_chars(buf, buf + sizeof buf, k).ptr);
    block += ',';
    block += region[net.elements[k].region];
    for (const auto* c : columns) {
      block += ',';
      block.append(buf, std::to_chars(buf, buf + sizeof buf, (*c)[k]).ptr);
    }
    block += '\n';
    if (block.size() >= block_bytes) {
      out.write(block.data(), static_cast<std::streamsize>(block.size()));
      block.clear();
    }
  }
  out.write(block.data(), static_cast<std::streamsize>(block.size()));
  if (!out.flush()) {
    out.close();
    std::filesystem::remove(tmp);
    throw std::runtime_error(fmt::format("{}: write failed (disk full?)", tmp.string()));
  }
  out.close();
  std::filesystem::rename(tmp, file);
}

}  // namespace fg
