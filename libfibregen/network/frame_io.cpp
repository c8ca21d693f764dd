#include "network/frame_io.hpp"

#include "network/input_error.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <string>

#include <fmt/format.h>

namespace fg {
namespace {

static_assert(std::endian::native == std::endian::little,
              "frame files are little-endian; add byte swapping for this platform");

constexpr std::array<char, 8> magic = {'I', 'B', 'F', 'R', 'A', 'M', 'E', '1'};
constexpr std::uint32_t frame_version = 1;

struct Header {
  std::uint64_t num_points = 0;
  std::int64_t step = 0;
  double time = 0.0;
};

template <class T>
void put(std::array<char, frame_header_bytes>& buf, std::size_t at, T value) {
  std::memcpy(buf.data() + at, &value, sizeof(T));
}
template <class T>
T get(const std::array<char, frame_header_bytes>& buf, std::size_t at) {
  T value;
  std::memcpy(&value, buf.data() + at, sizeof(T));
  return value;
}

Header read_header(std::ifstream& in, const std::filesystem::path& file) {
  std::array<char, frame_header_bytes> buf{};
  if (!in.read(buf.data(), buf.size()))
    throw InputError(fmt::format("{}: too short for a frame header ({} bytes expected)",
                                 file.string(), frame_header_bytes));
  if (!std::equal(magic.begin(), magic.end(), buf.begin()))
    throw InputError(fmt::format("{}: not a frame file (magic \"IBFRAME1\" expected)", file.string()));
  const auto version = get<std::uint32_t>(buf, 8);
  if (version != frame_version)
    throw InputError(fmt::format("{}: frame format version {} is not supported (expected {})",
                                 file.string(), version, frame_version));
  return {get<std::uint64_t>(buf, 16), get<std::int64_t>(buf, 24), get<double>(buf, 32)};
}

std::ifstream open_frame(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open frame file", file.string()));
  return in;
}

}  // namespace

std::filesystem::path frame_file_name(std::int64_t step) {
  return fmt::format("frame_{:09d}.bin", step);
}

void write_frame(const std::filesystem::path& file, const Frame& frame) {
  std::array<char, frame_header_bytes> buf{};
  std::copy(magic.begin(), magic.end(), buf.begin());
  put(buf, 8, frame_version);
  put(buf, 16, static_cast<std::uint64_t>(frame.points.cols()));
  put(buf, 24, frame.step);
  put(buf, 32, frame.time);

  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write frame", tmp.string()));
    out.write(buf.data(), buf.size());
    out.write(reinterpret_cast<const char*>(frame.points.data()),
              static_cast<std::streamsize>(frame.points.size() * sizeof(double)));
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: write failed", tmp.string()));
  }
  std::filesystem::rename(tmp, file);
}

FrameInfo read_frame_info(const std::filesystem::path& file) {
  auto in = open_frame(file);
  const Header h = read_header(in, file);
  return {file, h.time, h.step, h.num_points};
}

Frame read_frame(const std::filesystem::path& file) {
  auto in = open_frame(file);
  const Header h = read_header(in, file);
  // Check the size before allocating: a corrupt count must not ask for terabytes.
  const auto expected = frame_header_bytes + h.num_points * 3 * sizeof(double);
  const auto actual = std::filesystem::file_size(file);
  if (actual != expected)
    throw InputError(fmt::format("{}: frame of {} points needs {} bytes, the file has {}",
                                 file.string(), h.num_points, expected, actual));
  Frame frame;
  frame.time = h.time;
  frame.step = h.step;
  frame.points.resize(3, static_cast<Eigen::Index>(h.num_points));
  in.read(reinterpret_cast<char*>(frame.points.data()),
          static_cast<std::streamsize>(frame.points.size() * sizeof(double)));
  if (!in) throw InputError(fmt::format("{}: truncated frame data", file.string()));
  return frame;
}

std::vector<FrameInfo> list_frames(const std::filesystem::path& results_dir) {
  auto dir = results_dir / "frames";
  if (!std::filesystem::is_directory(dir)) dir = results_dir;
  if (!std::filesystem::is_directory(dir))
    throw InputError(fmt::format("{}: no such results folder", results_dir.string()));
  std::vector<FrameInfo> frames;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto name = entry.path().filename().string();
    if (name.starts_with("frame_") && name.ends_with(".bin"))
      frames.push_back(read_frame_info(entry.path()));
  }
  std::sort(frames.begin(), frames.end(),
            [](const FrameInfo& a, const FrameInfo& b) { return a.step < b.step; });
  return frames;
}

}  // namespace fg
