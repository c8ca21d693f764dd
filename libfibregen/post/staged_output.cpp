#include "post/staged_output.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <system_error>

namespace fg {

StagedOutput::StagedOutput(std::filesystem::path destination)
    : destination_(std::move(destination)) {
  auto name = destination_.filename();
  if (name.empty()) name = destination_.parent_path().filename();  // "out/"
  const auto parent = std::filesystem::absolute(destination_).lexically_normal().parent_path();
  std::filesystem::create_directories(parent);
  stage_ = parent / fmt::format(".{}.ibpost-{}", name.string(), ::getpid());
  std::filesystem::remove_all(stage_);
  std::filesystem::create_directory(stage_);
}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  std::error_code ec;  // never throw from a destructor
  std::filesystem::remove_all(stage_, ec);
}

void StagedOutput::commit() {
  if (!std::filesystem::exists(destination_)) {
    std::filesystem::rename(stage_, destination_);
  } else {
    for (const auto& entry : std::filesystem::directory_iterator(stage_)) {
      const auto target = destination_ / entry.path().filename();
      std::filesystem::remove_all(target);
      std::filesystem::rename(entry.path(), target);
    }
    std::filesystem::remove_all(stage_);
  }
  committed_ = true;
}

}  // namespace fg
