#pragma once
// Private to the network reader: a file read in 1 MiB chunks, seen by nlohmann's input
// adapter as a range of chars (an input iterator). Holding only one chunk keeps the
// reader's memory at the size of the network, not of the file (~280 MB of JSON at 1e6 points).

#include "network/input_error.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <span>
#include <vector>

#include <fmt/format.h>

namespace fg {

class ChunkedFile {
 public:
  explicit ChunkedFile(const std::filesystem::path& file) : buffer_(std::size_t{1} << 20) {
    std::error_code ec;
    size_ = std::filesystem::file_size(file, ec);
    if (ec || !(f_ = std::fopen(file.c_str(), "rb")))
      throw InputError(fmt::format("{}: cannot open network file", file.string()));
    pos_ = end_ = buffer_.data();
  }
  ~ChunkedFile() { std::fclose(f_); }
  ChunkedFile(const ChunkedFile&) = delete;
  ChunkedFile& operator=(const ChunkedFile&) = delete;

  std::uint64_t size() const { return size_; }
  bool at_end() { return pos_ == end_ && !refill(); }
  char get() const { return *pos_; }
  void advance() { ++pos_; }
  // The next chunk as a whole (empty at the end), for readers that scan in place
  // (json_sax_lexer.hpp); not to be mixed with get/advance on the same file.
  std::span<const char> read_chunk() {
    refill();
    return {pos_, end_};
  }

 private:
  [[gnu::noinline]] bool refill() {
    const std::size_t n = std::fread(buffer_.data(), 1, buffer_.size(), f_);
    pos_ = buffer_.data();
    end_ = pos_ + n;
    return n > 0;
  }

  std::vector<char> buffer_;
  std::FILE* f_ = nullptr;
  std::uint64_t size_ = 0;
  const char* pos_ = nullptr;
  const char* end_ = nullptr;
};

// An input iterator over a ChunkedFile; the default-constructed one is the end.
class ByteIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  ByteIterator() = default;
  explicit ByteIterator(ChunkedFile& file) : file_(&file) {}
  char operator*() const { return file_->get(); }
  ByteIterator& operator++() {
    file_->advance();
    return *this;
  }
  ByteIterator operator++(int) {
    ByteIterator before = *this;
    file_->advance();
    return before;
  }
  // nlohmann compares a position with the end only: test the end (no file) first.
  friend bool operator==(const ByteIterator& a, const ByteIterator& b) {
    if (!b.file_) return !a.file_ || a.file_->at_end();
    if (!a.file_) return b.file_->at_end();
    return a.file_ == b.file_;
  }

 private:
  ChunkedFile* file_ = nullptr;
};

}  // namespace fg
