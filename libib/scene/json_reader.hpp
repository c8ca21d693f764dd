#pragma once
// A strict reader for one JSON object of a config file: each key is read once with its
// type, default and range; finish() rejects the keys nobody asked for, so a misspelt key is
// an error, not silently ignored. Every message names the file and the key path:
//   "sphere.json: fluid.grid[1]: expected an integer in [4, 4096], got -3".

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ib {

class JsonReader {
 public:
  // `j` must outlive the reader. `path` is the key path of `j` ("" for the root).
  JsonReader(const nlohmann::json& j, std::filesystem::path file, std::string path);

  bool has(const std::string& key) const;

  double number(const std::string& key, double fallback, double lo, double hi);
  double number(const std::string& key, double lo, double hi);  // required
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi);
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi);  // required
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string string(const std::string& key);  // required
  // A string that must be one of `choices`; returns its index.
  std::size_t choice(const std::string& key, const std::vector<std::string>& choices,
                     std::size_t fallback);
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback);
  Eigen::Vector3d vec3(const std::string& key);  // required

  // A nested object or array: marks the key as used and returns the value and its path.
  // Throws if present but not an object / array.
  std::optional<JsonReader> object(const std::string& key);
  const nlohmann::json* array(const std::string& key);

  // Throws naming the first key that was never read.
  void finish() const;

  std::string key_path(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  const nlohmann::json* find(const std::string& key);

  const nlohmann::json& j_;
  std::filesystem::path file_;
  std::string path_;
  std::set<std::string> used_;
};

// The path of element i of an array at `path`: "structures[2]".
std::string element_path(const std::string& path, std::size_t i);

}  // namespace ib
