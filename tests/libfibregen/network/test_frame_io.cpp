// Frame files (docs/frame-format.md): exact round trip, the header layout, and refusal of
// missing, truncated and foreign files with an InputError that names the file.
#include "network/frame_io.hpp"
#include "network/input_error.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace fg {
namespace {

namespace fs = std::filesystem;

class FrameIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("fg_frame_io_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

Frame sample_frame() {
  Frame f;
  f.time = 0.123456789012345;
  f.step = 4242;
  f.points.resize(3, 4);
  f.points << 0.1, 1.0 / 3.0, -0.0, 1e-300,                                   //
      std::numeric_limits<double>::denorm_min(), 2.0, -3.5, 1e300,            //
      std::numeric_limits<double>::max(), -1.0, 0.0, std::nextafter(1.0, 2.0);
  return f;
}

std::vector<char> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::vector<char>& bytes) {
  std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string read_error(const fs::path& file) {
  try {
    read_frame(file);
  } catch (const InputError& e) {
    std::printf("refused: %s\n", e.what());
    return e.what();
  }
  ADD_FAILURE() << "reading " << file << " did not throw InputError";
  return "";
}

TEST_F(FrameIo, RoundTripIsBitExact) {
  const Frame f = sample_frame();
  const fs::path file = dir_ / frame_file_name(f.step);
  EXPECT_EQ(file.filename(), "frame_000004242.bin");
  write_frame(file, f);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const Frame back = read_frame(file);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.time), std::bit_cast<std::uint64_t>(f.time));
  EXPECT_EQ(back.step, f.step);
  ASSERT_EQ(back.points.cols(), f.points.cols());
  EXPECT_EQ(std::memcmp(back.points.data(), f.points.data(), sizeof(double) * 12), 0);

  const FrameInfo info = read_frame_info(file);
  EXPECT_EQ(info.num_points, 4u);
  EXPECT_EQ(info.step, 4242);
}

TEST_F(FrameIo, HeaderLayoutIsAsDocumented) {
  const Frame f = sample_frame();
  const fs::path file = dir_ / "frame.bin";
  write_frame(file, f);
  const auto bytes = bytes_of(file);
  ASSERT_EQ(bytes.size(), frame_header_bytes + 12 * sizeof(double));
  EXPECT_EQ(std::string(bytes.data(), 8), "IBFRAME1");
  auto field = [&](std::size_t at, auto value) {
    std::memcpy(&value, bytes.data() + at, sizeof value);
    return value;
  };
  EXPECT_EQ(field(8, std::uint32_t{}), 1u);       // version
  EXPECT_EQ(field(12, std::uint32_t{}), 0u);      // reserved
  EXPECT_EQ(field(16, std::uint64_t{}), 4u);      // number of points
  EXPECT_EQ(field(24, std::int64_t{}), 4242);     // step
  EXPECT_EQ(field(32, double{}), f.time);         // time
  // Then x0 y0 z0 x1 ...: the 3 x N matrix column by column.
  EXPECT_EQ(field(64, double{}), f.points(0, 0));
  EXPECT_EQ(field(64 + 8, double{}), f.points(1, 0));
  EXPECT_EQ(field(64 + 24, double{}), f.points(0, 1));
}

TEST_F(FrameIo, ListsFramesByStep) {
  for (const std::int64_t step : {30, 10, 20}) {
    Frame f = sample_frame();
    f.step = step;
    write_frame(dir_ / frame_file_name(step), f);
  }
  const auto frames = list_frames(dir_);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].step, 10);
  EXPECT_EQ(frames[2].step, 30);
}

TEST_F(FrameIo, MissingFileIsRefused) {
  const auto msg = read_error(dir_ / "frame_000000001.bin");
  EXPECT_EQ(msg.rfind((dir_ / "frame_000000001.bin").string() + ": ", 0), 0u) << msg;
}

TEST_F(FrameIo, TruncatedDataIsRefused) {
  const fs::path file = dir_ / "frame.bin";
  write_frame(file, sample_frame());
  auto bytes = bytes_of(file);
  bytes.resize(bytes.size() - 8);
  write_bytes(file, bytes);
  const auto msg = read_error(file);
  EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find("4 points"), std::string::npos) << msg;
}

TEST_F(FrameIo, TruncatedHeaderIsRefused) {
  const fs::path file = dir_ / "frame.bin";
  write_frame(file, sample_frame());
  auto bytes = bytes_of(file);
  bytes.resize(20);
  write_bytes(file, bytes);
  const auto msg = read_error(file);
  EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find("too short"), std::string::npos) << msg;
}

TEST_F(FrameIo, WrongMagicIsRefused) {
  const fs::path file = dir_ / "frame.bin";
  write_frame(file, sample_frame());
  auto bytes = bytes_of(file);
  bytes[0] = 'X';
  write_bytes(file, bytes);
  const auto msg = read_error(file);
  EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find("not a frame file"), std::string::npos) << msg;
}

TEST_F(FrameIo, UnknownVersionIsRefused) {
  const fs::path file = dir_ / "frame.bin";
  write_frame(file, sample_frame());
  auto bytes = bytes_of(file);
  bytes[8] = 2;
  write_bytes(file, bytes);
  const auto msg = read_error(file);
  EXPECT_NE(msg.find("version 2 is not supported"), std::string::npos) << msg;
}

// A corrupt point count must be caught by the size check, not by a huge allocation.
TEST_F(FrameIo, HugePointCountIsRefusedBeforeAllocating) {
  const fs::path file = dir_ / "frame.bin";
  write_frame(file, sample_frame());
  auto bytes = bytes_of(file);
  const std::uint64_t n = std::uint64_t{1} << 40;
  std::memcpy(bytes.data() + 16, &n, sizeof n);
  write_bytes(file, bytes);
  const auto msg = read_error(file);
  EXPECT_NE(msg.find(std::to_string(n) + " points"), std::string::npos) << msg;
}

TEST_F(FrameIo, MissingResultsFolderIsRefused) {
  EXPECT_THROW(list_frames(dir_ / "nowhere"), InputError);
}

}  // namespace
}  // namespace fg
