#include "network/run_structures.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

namespace fg {

RunStructures read_run_structures(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot read", file.string()));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
  if (!j.is_object() || !j.contains("structures") || !j["structures"].is_array() || !j.contains("points") ||
      !j["points"].is_number_integer())
    throw InputError(fmt::format("{}: \"structures\" (array) and \"points\" (an integer) expected", file.string()));
  RunStructures out;
  out.total_points = j["points"].get<Index>();
  const auto& list = j["structures"];
  auto three_numbers = [](const nlohmann::json& v) {
    return v.is_array() && v.size() == 3 && std::all_of(v.begin(), v.end(), [](const auto& x) { return x.is_number(); });
  };
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& s = list[i];
    if (!s.is_object() || !s.contains("network") || !s["network"].is_string())
      throw InputError(fmt::format("{}: structures[{}]: an object with \"network\" (a path) expected, got {}",
                                   file.string(), i, s.dump()));
    RunStructure r;
    r.network = s["network"].get<std::string>();
    if (!s.contains("first_point") || !s["first_point"].is_number_integer() || !s.contains("points") ||
        !s["points"].is_number_integer())
      throw InputError(fmt::format("{}: structures[{}]: \"first_point\" and \"points\" (integers) expected",
                                   file.string(), i));
    r.first = s["first_point"].get<Index>();
    r.count = s["points"].get<Index>();
    if (r.first < 0 || r.count < 0 || r.first + r.count > out.total_points)
      throw InputError(fmt::format("{}: structures[{}]: points {} .. {} lie outside the frames' {} points",
                                   file.string(), i, r.first, r.first + r.count - 1, out.total_points));
    if (s.contains("rotation") && s.contains("translate")) {
      const auto& R = s["rotation"];
      const auto& t = s["translate"];
      if (!three_numbers(t) || !R.is_array() || R.size() != 3 || !std::all_of(R.begin(), R.end(), three_numbers))
        throw InputError(fmt::format("{}: structures[{}]: rotation (3 rows of 3 numbers) and translate (3 numbers) "
                                     "expected, got {} and {}", file.string(), i, R.dump(), t.dump()));
      for (int a = 0; a < 3; ++a) {
        r.translate[a] = t[a].get<double>();
        for (int b = 0; b < 3; ++b) r.rotation(a, b) = R[a][b].get<double>();
      }
      r.placement_known = true;
    }
    out.list.push_back(std::move(r));
  }
  return out;
}

}  // namespace fg
