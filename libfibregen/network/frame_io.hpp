#pragma once
// Frames: the positions of every fibre point at one output time, written by ibsolve
// into RESULTS/frames/ and read by ibpost (docs/results-format.md).
//
// One little-endian binary file per frame, frame_<step, 9 digits>.bin:
//   bytes  0..7   magic "IBFRAME1"
//   bytes  8..11  uint32 format version (1)
//   bytes 12..15  uint32 reserved (0)
//   bytes 16..23  uint64 number of points N
//   bytes 24..31  int64  time-step index
//   bytes 32..39  float64 simulated time [s]
//   bytes 40..63  reserved (0)
//   then N x 3 float64: x0 y0 z0 x1 y1 z1 ... [m]
// Files are written to a temporary name and renamed, so a reader never sees half a frame.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace fg {

struct Frame {
  double time = 0.0;      // [s]
  std::int64_t step = 0;  // time-step index
  Eigen::Matrix3Xd points;  // 3 x N [m]
};

struct FrameInfo {
  std::filesystem::path path;
  double time = 0.0;
  std::int64_t step = 0;
  std::uint64_t num_points = 0;
};

inline constexpr std::size_t frame_header_bytes = 64;

// "frame_000000123.bin"
std::filesystem::path frame_file_name(std::int64_t step);

// Writes atomically (temporary file + rename). Throws std::runtime_error on I/O failure.
void write_frame(const std::filesystem::path& file, const Frame& frame);

// Throws InputError naming the file when it is missing, truncated or not a frame file.
Frame read_frame(const std::filesystem::path& file);
FrameInfo read_frame_info(const std::filesystem::path& file);

// All frame files in DIR/frames (or DIR itself if it holds them), sorted by step.
std::vector<FrameInfo> list_frames(const std::filesystem::path& results_dir);

}  // namespace fg
