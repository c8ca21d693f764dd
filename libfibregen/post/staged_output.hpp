#pragma once
// An output folder that appears complete or not at all: everything is written into a
// hidden staging folder beside it, and commit() moves the files into place. If the run
// fails before commit(), the destructor removes the staging folder and the destination is
// untouched.

#include <filesystem>

namespace fg {

class StagedOutput {
 public:
  explicit StagedOutput(std::filesystem::path destination);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const std::filesystem::path& dir() const { return stage_; }  // write here
  const std::filesystem::path& destination() const { return destination_; }

  // A new destination folder is renamed into place in one step; into an existing one each
  // top-level entry is moved (replacing an older entry of the same name).
  void commit();

 private:
  std::filesystem::path destination_, stage_;
  bool committed_ = false;
};

}  // namespace fg
