// Atomic output files (network/atomic_file.hpp), shared by fibregen and ibpost: a target is
// replaced whole or not at all, and a group of targets appears together or not at all.
#include "network/atomic_file.hpp"

#include "network/input_error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fg {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fg_atomic_file_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  // Only the named files are in the folder (no temporaries).
  void expect_files(std::vector<std::string> names) const {
    std::vector<std::string> there;
    for (const auto& e : fs::directory_iterator(dir_)) there.push_back(e.path().filename().string());
    std::sort(there.begin(), there.end());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(there, names);
  }

  fs::path dir_;
};

TEST_F(AtomicFile, WritesStreamsAndBytes) {
  write_file_atomically(path("a.txt"), [](std::ostream& out) { out << "stream"; });
  write_file_atomically(path("b.txt"), std::string_view("bytes"));
  write_file_atomically(path("b.txt"), std::string("replaced"));  // std::string: the bytes overload
  EXPECT_EQ(read(path("a.txt")), "stream");
  EXPECT_EQ(read(path("b.txt")), "replaced");
  expect_files({"a.txt", "b.txt"});
}

TEST_F(AtomicFile, AFailingWriterLeavesTheOldFile) {
  write("a.txt", "old");
  EXPECT_THROW(write_file_atomically(path("a.txt"),
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read(path("a.txt")), "old");
  expect_files({"a.txt"});
  try {
    write_file_atomically(path("missing/a.txt"), std::string_view("x"));
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/a.txt"), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFile, GroupRenamesAllOnCommit) {
  write("net.json", "old network");
  AtomicFileGroup group;
  const fs::path net = group.add(path("net.json"));
  const fs::path ibamr = group.add_prefix(path("net"), std::array<const char*, 2>{".vertex", ".spring"});
  EXPECT_EQ(net.extension(), ".json");  // writers choose the encoding by the extension
  EXPECT_EQ(net.parent_path(), dir_);   // same directory: the rename is atomic
  std::ofstream(net) << "new network";
  std::ofstream(ibamr.string() + ".vertex") << "vertices";
  std::ofstream(ibamr.string() + ".spring") << "springs";
  EXPECT_EQ(read(path("net.json")), "old network");  // nothing replaced before commit
  group.commit();
  EXPECT_EQ(read(path("net.json")), "new network");
  EXPECT_EQ(read(path("net.vertex")), "vertices");
  EXPECT_EQ(read(path("net.spring")), "springs");
  expect_files({"net.json", "net.vertex", "net.spring"});
}

TEST_F(AtomicFile, GroupWithoutCommitLeavesNothing) {
  write("net.json", "old network");
  {
    AtomicFileGroup group;
    std::ofstream(group.add(path("net.json"))) << "new network";
    std::ofstream(group.add(path("net.vtp"))) << "vtk";
    // a failure here: no commit
  }
  EXPECT_EQ(read(path("net.json")), "old network");
  expect_files({"net.json"});
}

TEST_F(AtomicFile, GroupChecksDirectoriesWhenAdding) {
  AtomicFileGroup group;
  try {
    group.add_prefix(path("missing/net"), std::array<const char*, 1>{".vertex"});
    ADD_FAILURE() << "accepted a prefix in a missing directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/net.vertex: cannot write it: there is no directory"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(group.add(dir_ / ""), InputError);  // a directory, not a file name
}

TEST_F(AtomicFile, AFailedRenameUndoesTheGroup) {
  fs::create_directory(path("net.vtp"));  // the last target cannot be replaced by a file
  AtomicFileGroup group;
  std::ofstream(group.add(path("net.json"))) << "network";
  std::ofstream(group.add(path("net.vertex"))) << "vertices";
  std::ofstream(group.add(path("net.vtp"))) << "vtk";
  try {
    group.commit();
    ADD_FAILURE() << "committed onto a directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("net.vtp: cannot write it"), std::string::npos) << e.what();
  }
  expect_files({"net.vtp"});  // the two renamed before it are gone, and no temporary is left
  EXPECT_TRUE(fs::is_empty(path("net.vtp")));
}

}  // namespace
}  // namespace fg
