#include "construct/fibregen_config.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace fg {
namespace {

using Json = nlohmann::ordered_json;  // keeps the file's key order: first matching glob wins

class Parser {
 public:
  explicit Parser(std::string where) : where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", where_, path, what));
  }

  void only_keys(const Json& object, const std::string& path, std::initializer_list<const char*> allowed) const {
    if (!object.is_object()) fail(path, fmt::format("expected an object, got {}", object.dump()));
    for (const auto& [key, value] : object.items()) {
      bool known = false;
      for (const char* k : allowed) known = known || key == k;
      if (!known) {
        std::string list;
        for (const char* k : allowed) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", k);
        fail(path.empty() ? key : path + "." + key, fmt::format("unknown key (expected one of {})", list));
      }
    }
  }

  double positive(const Json& object, const std::string& path, const char* key, bool required,
                  double fallback = 0.0) const {
    const std::string at = path.empty() ? key : path + "." + key;
    if (!object.contains(key)) {
      if (required) fail(at, "missing (a number > 0)");
      return fallback;
    }
    const Json& v = object.at(key);
    if (!v.is_number()) fail(at, fmt::format("expected a number > 0, got {}", v.dump()));
    const double x = v.get<double>();
    if (!(x > 0.0) || !std::isfinite(x)) fail(at, fmt::format("expected a number > 0, got {}", v.dump()));
    if (x > largest) fail(at, fmt::format("expected a number <= {:g}, got {}", largest, v.dump()));
    return x;
  }

  double non_negative(const Json& object, const std::string& path, const char* key, double fallback) const {
    const std::string at = path.empty() ? key : path + "." + key;
    if (!object.contains(key)) return fallback;
    const Json& v = object.at(key);
    if (!v.is_number()) fail(at, fmt::format("expected a number >= 0, got {}", v.dump()));
    const double x = v.get<double>();
    if (!(x >= 0.0) || !std::isfinite(x)) fail(at, fmt::format("expected a number >= 0, got {}", v.dump()));
    if (x > largest) fail(at, fmt::format("expected a number <= {:g}, got {}", largest, v.dump()));
    return x;
  }

  // Every number of a config is a modulus, a length, an area, a stiffness or a factor; none
  // of them is meaningful beyond 1e15 in SI (or the mesh's unit), and products of a few
  // (E h^3 / 12 times the bending factor: the beams' stiffness) must stay finite.
  static constexpr double largest = 1.0e15;

  bool boolean(const Json& object, const std::string& path, const char* key, bool fallback) const {
    if (!object.contains(key)) return fallback;
    const Json& v = object.at(key);
    if (!v.is_boolean()) fail(path + "." + key, fmt::format("expected true or false, got {}", v.dump()));
    return v.get<bool>();
  }

  std::string string(const Json& object, const std::string& path, const char* key, std::string fallback) const {
    if (!object.contains(key)) return fallback;
    const Json& v = object.at(key);
    if (!v.is_string()) fail(path + "." + key, fmt::format("expected a string, got {}", v.dump()));
    return v.get<std::string>();
  }

 private:
  std::string where_;
};

std::string quoted_path(const char* section, const std::string& key) {
  return fmt::format("{}.\"{}\"", section, key);
}

}  // namespace

double metres_per_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return 1.0;
    case LengthUnit::cm: return 1e-2;
    case LengthUnit::mm: return 1e-3;
    case LengthUnit::um: return 1e-6;
  }
  return 1.0;
}

const char* unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::m: return "m";
    case LengthUnit::cm: return "cm";
    case LengthUnit::mm: return "mm";
    case LengthUnit::um: return "um";
  }
  return "m";
}

const char* bending_rest_name(BendingRest rest) { return rest == BendingRest::flat ? "flat" : "initial"; }

bool is_glob(std::string_view pattern) { return pattern.find_first_of("*?") != std::string_view::npos; }

bool glob_match(std::string_view pattern, std::string_view name) {
  // Iterative matcher with one backtrack point (the last '*'): linear in practice.
  std::size_t p = 0, n = 0, star = std::string_view::npos, resume = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = n;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

FibregenConfig parse_fibregen_config(const std::string& json_text, const std::string& where) {
  Json root;
  try {
    root = Json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", where, e.what()));
  }
  const Parser p(where);
  p.only_keys(root, "", {"unit", "mesh_size", "surfaces", "chords", "tethers"});

  FibregenConfig config;
  config.file = where;
  // Required: a mesh file does not say its unit, and a guess of metres for a millimetre mesh
  // makes a valve a thousand times too large without any error downstream.
  if (!root.contains("unit"))
    p.fail("unit", "missing: the mesh's length unit, one of \"m\", \"cm\", \"mm\", \"um\" (docs/fibregen.md)");
  const std::string unit = p.string(root, "", "unit", "m");
  if (unit == "m") config.unit = LengthUnit::m;
  else if (unit == "cm") config.unit = LengthUnit::cm;
  else if (unit == "mm") config.unit = LengthUnit::mm;
  else if (unit == "um") config.unit = LengthUnit::um;
  else p.fail("unit", fmt::format("expected one of \"m\", \"cm\", \"mm\", \"um\", got \"{}\"", unit));
  config.mesh_size = p.positive(root, "", "mesh_size", false, 0.0);

  if (!root.contains("surfaces")) p.fail("surfaces", "missing: every surface of the mesh needs a material");
  if (!root["surfaces"].is_object()) p.fail("surfaces", "expected an object of group name -> material");
  for (const auto& [key, value] : root["surfaces"].items()) {
    const std::string at = quoted_path("surfaces", key);
    p.only_keys(value, at, {"E", "thickness", "material", "bending", "bending_rest"});
    SurfaceRule rule{key, p.string(value, at, "material", key), p.positive(value, at, "E", true),
                     p.positive(value, at, "thickness", true)};
    rule.bending = p.non_negative(value, at, "bending", 0.0);
    const std::string rest = p.string(value, at, "bending_rest", "initial");
    if (rest == "initial") rule.bending_rest = BendingRest::initial;
    else if (rest == "flat") rule.bending_rest = BendingRest::flat;
    else p.fail(at + ".bending_rest", fmt::format("expected \"initial\" or \"flat\", got \"{}\"", rest));
    config.surfaces.push_back(rule);
  }
  if (root.contains("chords")) {
    if (!root["chords"].is_object()) p.fail("chords", "expected an object");
    for (const auto& [key, value] : root["chords"].items()) {
      const std::string at = quoted_path("chords", key);
      p.only_keys(value, at, {"E", "area"});
      config.chords.push_back({key, p.positive(value, at, "E", true), p.positive(value, at, "area", true)});
    }
  }
  if (root.contains("tethers")) {
    if (!root["tethers"].is_object()) p.fail("tethers", "expected an object");
    for (const auto& [key, value] : root["tethers"].items()) {
      const std::string at = quoted_path("tethers", key);
      p.only_keys(value, at, {"stiffness", "clamp"});
      config.tethers.push_back({key, p.positive(value, at, "stiffness", true), p.boolean(value, at, "clamp", false)});
    }
  }
  return config;
}

FibregenConfig read_fibregen_config(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the config file", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_fibregen_config(text.str(), file.string());
}

std::string resolved_config_json(const FibregenConfig& config) {
  Json root;
  root["unit"] = unit_name(config.unit);
  if (config.mesh_size > 0) root["mesh_size"] = config.mesh_size;
  root["surfaces"] = Json::object();
  for (const auto& s : config.surfaces)
    root["surfaces"][s.pattern] = {{"E", s.E},
                                   {"thickness", s.thickness},
                                   {"material", s.material},
                                   {"bending", s.bending},
                                   {"bending_rest", bending_rest_name(s.bending_rest)}};
  root["chords"] = Json::object();
  for (const auto& c : config.chords) root["chords"][c.pattern] = {{"E", c.E}, {"area", c.area}};
  root["tethers"] = Json::object();
  for (const auto& t : config.tethers) root["tethers"][t.pattern] = {{"stiffness", t.stiffness}, {"clamp", t.clamp}};
  return root.dump();
}

}  // namespace fg
