#include "scene/json_reader.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace ib {
namespace {

std::string shown(const nlohmann::json& v) {
  auto s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

const char* type_name(const nlohmann::json& v) { return v.type_name(); }

}  // namespace

std::string element_path(const std::string& path, std::size_t i) {
  return fmt::format("{}[{}]", path, i);
}

JsonReader::JsonReader(const nlohmann::json& j, std::filesystem::path file, std::string path)
    : j_(j), file_(std::move(file)), path_(std::move(path)) {
  if (!j_.is_object())
    throw fg::InputError(fmt::format("{}: {}: expected an object, got {} {}", file_.string(),
                                     path_.empty() ? "(top level)" : path_, type_name(j_),
                                     shown(j_)));
}

std::string JsonReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& message) const {
  throw fg::InputError(fmt::format("{}: {}: {}", file_.string(),
                                   key.empty() ? (path_.empty() ? "(top level)" : path_)
                                               : key_path(key),
                                   message));
}

bool JsonReader::has(const std::string& key) const { return j_.contains(key); }

const nlohmann::json* JsonReader::find(const std::string& key) {
  used_.insert(key);
  const auto it = j_.find(key);
  return it == j_.end() ? nullptr : &*it;
}

double JsonReader::number(const std::string& key, double lo, double hi) {
  if (!has(key)) fail(key, fmt::format("required number in [{}, {}] is missing", lo, hi));
  return number(key, 0.0, lo, hi);
}

double JsonReader::number(const std::string& key, double fallback, double lo, double hi) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_number())
    fail(key, fmt::format("expected a number in [{}, {}], got {} {}", lo, hi, type_name(*v),
                          shown(*v)));
  const double x = v->get<double>();
  if (!std::isfinite(x) || x < lo || x > hi)
    fail(key, fmt::format("expected a number in [{}, {}], got {}", lo, hi, shown(*v)));
  return x;
}

std::int64_t JsonReader::integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                                 std::int64_t hi) {
  const auto* v = find(key);
  if (!v) return fallback;
  // 32.0 is accepted as 32; 32.5 is not.
  const bool integral = v->is_number_integer() ||
                        (v->is_number_float() && std::floor(v->get<double>()) == v->get<double>() &&
                         std::abs(v->get<double>()) < 9.0e15);
  if (!integral)
    fail(key, fmt::format("expected an integer in [{}, {}], got {} {}", lo, hi, type_name(*v),
                          shown(*v)));
  const auto x = v->is_number_float() ? static_cast<std::int64_t>(v->get<double>())
                                      : v->get<std::int64_t>();
  if (x < lo || x > hi)
    fail(key, fmt::format("expected an integer in [{}, {}], got {}", lo, hi, shown(*v)));
  return x;
}

std::int64_t JsonReader::integer(const std::string& key, std::int64_t lo, std::int64_t hi) {
  if (!has(key)) fail(key, fmt::format("required integer in [{}, {}] is missing", lo, hi));
  return integer(key, lo, lo, hi);
}

bool JsonReader::boolean(const std::string& key, bool fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean())
    fail(key, fmt::format("expected true or false, got {} {}", type_name(*v), shown(*v)));
  return v->get<bool>();
}

std::string JsonReader::string(const std::string& key) {
  if (!has(key)) fail(key, "required string is missing");
  return string(key, "");
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, fmt::format("expected a string, got {} {}", type_name(*v), shown(*v)));
  return v->get<std::string>();
}

std::size_t JsonReader::choice(const std::string& key, const std::vector<std::string>& choices,
                               std::size_t fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  const auto list = fmt::format("\"{}\"", fmt::join(choices, "\", \""));
  if (!v->is_string())
    fail(key, fmt::format("expected one of {}, got {} {}", list, type_name(*v), shown(*v)));
  const auto s = v->get<std::string>();
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (choices[i] == s) return i;
  fail(key, fmt::format("expected one of {}, got \"{}\"", list, s));
}

Eigen::Vector3d JsonReader::vec3(const std::string& key) {
  if (!has(key)) fail(key, "required array of 3 numbers is missing");
  return vec3(key, Eigen::Vector3d::Zero());
}

Eigen::Vector3d JsonReader::vec3(const std::string& key, const Eigen::Vector3d& fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_array() || v->size() != 3)
    fail(key, fmt::format("expected an array of 3 numbers, got {} {}", type_name(*v), shown(*v)));
  Eigen::Vector3d x;
  for (int i = 0; i < 3; ++i) {
    const auto& e = (*v)[static_cast<std::size_t>(i)];
    if (!e.is_number() || !std::isfinite(e.get<double>()))
      fail(element_path(key, static_cast<std::size_t>(i)),
           fmt::format("expected a finite number, got {} {}", type_name(e), shown(e)));
    x[i] = e.get<double>();
  }
  return x;
}

std::optional<JsonReader> JsonReader::object(const std::string& key) {
  const auto* v = find(key);
  if (!v) return std::nullopt;
  if (!v->is_object()) fail(key, fmt::format("expected an object, got {} {}", type_name(*v), shown(*v)));
  return JsonReader(*v, file_, key_path(key));
}

const nlohmann::json* JsonReader::array(const std::string& key) {
  const auto* v = find(key);
  if (v && !v->is_array())
    fail(key, fmt::format("expected an array, got {} {}", type_name(*v), shown(*v)));
  return v;
}

void JsonReader::finish() const {
  for (const auto& [key, value] : j_.items())
    if (!used_.contains(key)) fail(key, "unknown key (see docs/scene-format.md)");
}

}  // namespace ib
