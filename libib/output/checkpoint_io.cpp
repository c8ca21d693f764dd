#include "output/checkpoint_io.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace ib {
namespace {

static_assert(std::endian::native == std::endian::little,
              "checkpoints are little-endian; add byte swapping for this platform");

constexpr std::array<char, 8> magic = {'I', 'B', 'C', 'H', 'K', 'P', 'T', '1'};
constexpr std::uint32_t checkpoint_version = 1;

// FNV-1a, 64 bit: cheap, and enough to tell a damaged file from a good one.
struct Hash {
  std::uint64_t h = 1469598103934665603ULL;
  void add(const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(p[i]);
      h *= 1099511628211ULL;
    }
  }
};

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  void bytes(const char* p, std::size_t n) {
    hash_.add(p, n);
    out_.write(p, static_cast<std::streamsize>(n));
  }
  template <class T>
  void value(T v) { bytes(reinterpret_cast<const char*>(&v), sizeof(T)); }
  std::uint64_t hash() const { return hash_.h; }

 private:
  std::ofstream& out_;
  Hash hash_;
};

class Reader {
 public:
  Reader(std::ifstream& in, const std::filesystem::path& file) : in_(in), file_(file) {}
  void bytes(char* p, std::size_t n) {
    if (!in_.read(p, static_cast<std::streamsize>(n)))
      throw fg::InputError(fmt::format("{}: checkpoint is truncated", file_.string()));
    hash_.add(p, n);
  }
  template <class T>
  T value() {
    T v;
    bytes(reinterpret_cast<char*>(&v), sizeof(T));
    return v;
  }
  std::uint64_t hash() const { return hash_.h; }

 private:
  std::ifstream& in_;
  const std::filesystem::path& file_;
  Hash hash_;
};

}  // namespace

const std::vector<double>& Checkpoint::array(const std::string& name, std::size_t expected_size,
                                             const std::filesystem::path& file) const {
  for (const auto& [n, a] : arrays) {
    if (n != name) continue;
    if (a.size() != expected_size)
      throw fg::InputError(fmt::format("{}: checkpoint array \"{}\" holds {} values, this scene needs {}",
                                       file.string(), name, a.size(), expected_size));
    return a;
  }
  throw fg::InputError(fmt::format("{}: checkpoint has no array \"{}\"", file.string(), name));
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  auto tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write checkpoint", tmp.string()));
    Writer w(out);
    w.bytes(magic.data(), magic.size());
    w.value(checkpoint_version);
    w.value(static_cast<std::uint32_t>(c.arrays.size()));
    w.value(c.step);
    w.value(c.time);
    w.value(static_cast<std::uint64_t>(c.metadata.size()));
    w.bytes(c.metadata.data(), c.metadata.size());
    for (const auto& [name, a] : c.arrays) {
      w.value(static_cast<std::uint32_t>(name.size()));
      w.bytes(name.data(), name.size());
      w.value(static_cast<std::uint64_t>(a.size()));
      w.bytes(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(double));
    }
    const auto h = w.hash();
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    if (!out.flush()) {
      out.close();
      std::filesystem::remove(tmp);
      throw std::runtime_error(fmt::format("{}: checkpoint write failed", tmp.string()));
    }
  }
  std::filesystem::rename(tmp, file);
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw fg::InputError(fmt::format("{}: cannot open checkpoint", file.string()));
  const auto file_size = std::filesystem::file_size(file);
  Reader r(in, file);
  std::array<char, 8> m{};
  r.bytes(m.data(), m.size());
  if (m != magic) throw fg::InputError(fmt::format("{}: not a checkpoint (magic \"IBCHKPT1\" expected)", file.string()));
  const auto version = r.value<std::uint32_t>();
  if (version != checkpoint_version)
    throw fg::InputError(fmt::format("{}: checkpoint version {} is not supported (expected {})",
                                     file.string(), version, checkpoint_version));
  Checkpoint c;
  const auto count = r.value<std::uint32_t>();
  c.step = r.value<std::int64_t>();
  c.time = r.value<double>();
  // Sizes are checked against the file before allocating: a damaged count must not ask
  // for terabytes.
  const auto fits = [&](std::uint64_t n) {
    if (n > file_size)
      throw fg::InputError(fmt::format("{}: checkpoint is truncated or damaged (a length of {} exceeds the file)",
                                       file.string(), n));
  };
  const auto meta_size = r.value<std::uint64_t>();
  fits(meta_size);
  c.metadata.resize(meta_size);
  r.bytes(c.metadata.data(), meta_size);
  for (std::uint32_t k = 0; k < count; ++k) {
    const auto name_size = r.value<std::uint32_t>();
    fits(name_size);
    std::string name(name_size, '\0');
    r.bytes(name.data(), name_size);
    const auto n = r.value<std::uint64_t>();
    fits(n * sizeof(double));
    std::vector<double> a(n);
    r.bytes(reinterpret_cast<char*>(a.data()), n * sizeof(double));
    c.arrays.emplace_back(std::move(name), std::move(a));
  }
  const auto expected = r.hash();
  std::uint64_t stored = 0;
  if (!in.read(reinterpret_cast<char*>(&stored), sizeof stored))
    throw fg::InputError(fmt::format("{}: checkpoint is truncated", file.string()));
  if (stored != expected)
    throw fg::InputError(fmt::format("{}: checkpoint is damaged (hash mismatch)", file.string()));
  return c;
}

}  // namespace ib
