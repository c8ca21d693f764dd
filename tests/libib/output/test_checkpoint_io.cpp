// Checkpoints read back bit for bit; truncated, damaged or foreign files are refused with
// a message naming the file; a write leaves no temporary file behind.

#include "output/checkpoint_io.hpp"

#include "network/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::path(IB_BINARY_DIR) / "test_checkpoint_files" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

ib::Checkpoint sample() {
  ib::Checkpoint c;
  c.step = 123456789012;
  c.time = 0.1 + 0.2;  // not representable exactly: must come back bit for bit
  c.metadata = R"({"grid":[8,8,8]})";
  std::vector<double> a(1000);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::sin(double(i)) * 1e-7;
  a[3] = -0.0;
  a[4] = std::numeric_limits<double>::denorm_min();
  c.arrays.emplace_back("X", a);
  c.arrays.emplace_back("empty", std::vector<double>{});
  return c;
}

TEST(CheckpointIo, RoundTripIsBitExact) {
  const auto file = fresh_dir("roundtrip") / "checkpoint.bin";
  const auto c = sample();
  ib::write_checkpoint(file, c);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const auto r = ib::read_checkpoint(file);
  EXPECT_EQ(r.step, c.step);
  EXPECT_EQ(std::memcmp(&r.time, &c.time, sizeof(double)), 0);
  EXPECT_EQ(r.metadata, c.metadata);
  ASSERT_EQ(r.arrays.size(), 2u);
  const auto& x = r.array("X", 1000, file);
  EXPECT_EQ(std::memcmp(x.data(), c.arrays[0].second.data(), 1000 * sizeof(double)), 0);
  EXPECT_TRUE(r.array("empty", 0, file).empty());
  EXPECT_THROW(r.array("X", 999, file), fg::InputError);
  EXPECT_THROW(r.array("u", 0, file), fg::InputError);
}

TEST(CheckpointIo, TruncatedDamagedAndForeignFilesAreRefused) {
  const auto dir = fresh_dir("bad");
  const auto good = dir / "good.bin";
  ib::write_checkpoint(good, sample());
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto expect_refused = [&](const std::string& name, const std::string& content, const std::string& what) {
    const auto f = dir / name;
    std::ofstream(f, std::ios::binary) << content;
    try {
      ib::read_checkpoint(f);
      ADD_FAILURE() << name << " was accepted";
    } catch (const fg::InputError& e) {
      std::cout << "    " << e.what() << "\n";
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos);
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_refused("truncated.bin", bytes.substr(0, bytes.size() / 2), "is truncated or damaged");
  auto flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  expect_refused("damaged.bin", flipped, "hash mismatch");
  expect_refused("foreign.bin", "IBFRAME1" + bytes.substr(8), "not a checkpoint");
  EXPECT_THROW(ib::read_checkpoint(dir / "absent.bin"), fg::InputError);
}

}  // namespace
