#include "post/elements_csv.hpp"

#include "post/atomic_file.hpp"

#include <charconv>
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

void write_elements_csv(const std::filesystem::path& file, const Network& net,
                        const ElementFields& f) {
  std::vector<std::string> region(net.regions.size());
  for (std::size_t r = 0; r < region.size(); ++r) region[r] = csv_field(net.regions[r].name);

  const std::array<const std::vector<double>*, 8> columns = {
      &f.area,          &f.principal_green_strain, &f.principal_stretch, &f.principal_eng_strain,
      &f.fibre_strain[0], &f.fibre_strain[1],      &f.fibre_piola[0],    &f.fibre_piola[1]};

  std::string out;
  out.reserve(64 + f.size() * 200);
  out += elements_csv_header;
  out += '\n';
  char buf[32];
  for (std::size_t k = 0; k < f.size(); ++k) {
    out.append(buf, std::to_chars(buf, buf + sizeof buf, k).ptr);
    out += ',';
    out += region[net.elements[k].region];
    for (const auto* c : columns) {
      out += ',';
      out.append(buf, std::to_chars(buf, buf + sizeof buf, (*c)[k]).ptr);
    }
    out += '\n';
  }
  write_file_atomically(file, out);
}

}  // namespace fg
