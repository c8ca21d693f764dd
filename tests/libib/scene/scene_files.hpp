#pragma once
// Test helper for the scene tests: write a scene JSON into a folder and read it with
// ib::read_scene, or get the message of the InputError that reading it throws.

#include "network/input_error.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace ib::test {

inline ib::Scene parse_scene(const std::filesystem::path& dir, const nlohmann::json& j) {
  const auto file = dir / "scene.json";
  std::ofstream(file) << j.dump(2);
  return ib::read_scene(file);
}

// The message of the InputError that parsing j throws ("" if none); printed for the log.
inline std::string scene_error(const std::filesystem::path& dir, const nlohmann::json& j) {
  try {
    parse_scene(dir, j);
  } catch (const fg::InputError& e) {
    std::cout << "    message: " << e.what() << "\n";
    return e.what();
  }
  return "";
}

}  // namespace ib::test
