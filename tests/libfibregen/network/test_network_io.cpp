// The network file (docs/network-format.md): JSON and CBOR round trips that are exact to the
// bit, and one bad file per validation rule, each refused with a message that names the
// file and the JSON path of the offending value.
#include "network/input_error.hpp"
#include "network/network_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fg {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A fresh folder per test, removed afterwards.
class NetworkIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& ch : name)
      if (ch == '/') ch = '_';
    dir_ = fs::temp_directory_path() / ("fg_network_io_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path file(const std::string& name) const { return dir_ / name; }

  fs::path dir_;
};

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

void write_bytes(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// The message of the InputError that reading `file` throws ("" and a test failure if none).
std::string read_error(const fs::path& file) {
  try {
    read_network(file);
  } catch (const InputError& e) {
    std::printf("refused: %s\n", e.what());
    return e.what();
  }
  ADD_FAILURE() << "reading " << file << " did not throw InputError";
  return "";
}

// The example of docs/network-format.md, written by hand (not by the writer under test):
// one 1 mm square quad (points a1 a3 b1 b3 c = 0..4, segments 0..3, s = 2 E h A / l^2),
// a chord of two segments from the centre down to a papillary point, which is tethered.
json example_network() {
  return json::parse(R"({
    "format": "fibre-network", "version": 1, "units": "SI",
    "source": {"mesh": "square.msh", "sha256": "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08",
               "generator": "fibregen 0.1.0",
               "config": {"mesh": {"file": "square.msh", "unit": "mm"}, "tether_stiffness": 1.0e5}},
    "materials": [{"name": "leaflet", "E": 5.4e6, "thickness": 1.0e-4}],
    "regions": [{"name": "anterior", "material": 0}],
    "points": [[5.0e-4, 0.0, 0.0], [5.0e-4, 1.0e-3, 0.0], [0.0, 5.0e-4, 0.0], [1.0e-3, 5.0e-4, 0.0],
               [5.0e-4, 5.0e-4, 0.0], [5.0e-4, 5.0e-4, -5.0e-3], [5.0e-4, 5.0e-4, -1.0e-2]],
    "segments": [[0, 4, 1080.0, 5.0e-4], [4, 1, 1080.0, 5.0e-4], [2, 4, 1080.0, 5.0e-4],
                 [4, 3, 1080.0, 5.0e-4], [4, 5, 24000.0, 5.0e-3], [5, 6, 24000.0, 5.0e-3]],
    "elements": [{"region": 0, "points": [0, 1, 2, 3, 4], "area": 1.0e-6, "recon": [1.0, 1.0, 0.0]}],
    "chords": [{"name": "chord_1", "E": 3.0e8, "area": 4.0e-7, "points": [4, 5, 6], "segments": [4, 5]}],
    "tethers": [[6, 5.0e-4, 5.0e-4, -1.0e-2, 1.0e5]]
  })");
}

// The example with two bending beams (issue 8) along its element's fibres: a1-c-a3 framed by
// b1, b1-c-b3 framed by a1; the second curved at rest.
json example_with_beams() {
  json j = example_network();
  j["beams"] = json::parse(R"([[0, 4, 1, 2, 2.5, 0.0, 0.0, 0.0], [2, 4, 3, 0, 2.5, 1.0e-4, -2.0e-4, 0.0]])");
  return j;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_same_bits(double a, double b, const std::string& what) {
  EXPECT_TRUE(same_bits(a, b)) << what << ": wrote " << a << ", read " << b;
}

void expect_identical(const Network& a, const Network& b) {
  EXPECT_EQ(a.source.mesh, b.source.mesh);
  EXPECT_EQ(a.source.sha256, b.source.sha256);
  EXPECT_EQ(a.source.generator, b.source.generator);
  EXPECT_EQ(a.source.config.empty(), b.source.config.empty());
  if (!a.source.config.empty() && !b.source.config.empty()) {
    EXPECT_EQ(json::parse(a.source.config), json::parse(b.source.config));
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t k = 0; k < a.materials.size(); ++k) {
    EXPECT_EQ(a.materials[k].name, b.materials[k].name);
    expect_same_bits(a.materials[k].E, b.materials[k].E, "materials.E");
    expect_same_bits(a.materials[k].thickness, b.materials[k].thickness, "materials.thickness");
  }
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t k = 0; k < a.regions.size(); ++k) {
    EXPECT_EQ(a.regions[k].name, b.regions[k].name);
    EXPECT_EQ(a.regions[k].material, b.regions[k].material);
  }
  ASSERT_EQ(a.points.cols(), b.points.cols());
  for (Eigen::Index k = 0; k < a.points.size(); ++k)
    expect_same_bits(a.points.data()[k], b.points.data()[k], "points");
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t k = 0; k < a.segments.size(); ++k) {
    EXPECT_EQ(a.segments[k].i, b.segments[k].i);
    EXPECT_EQ(a.segments[k].j, b.segments[k].j);
    expect_same_bits(a.segments[k].stiffness, b.segments[k].stiffness, "segments.stiffness");
    expect_same_bits(a.segments[k].rest_length, b.segments[k].rest_length, "segments.rest_length");
  }
  ASSERT_EQ(a.elements.size(), b.elements.size());
  for (std::size_t k = 0; k < a.elements.size(); ++k) {
    EXPECT_EQ(a.elements[k].region, b.elements[k].region);
    EXPECT_EQ(a.elements[k].points, b.elements[k].points);
    expect_same_bits(a.elements[k].area, b.elements[k].area, "elements.area");
    for (int m = 0; m < 3; ++m)
      expect_same_bits(a.elements[k].recon[m], b.elements[k].recon[m], "elements.recon");
  }
  ASSERT_EQ(a.chords.size(), b.chords.size());
  for (std::size_t k = 0; k < a.chords.size(); ++k) {
    EXPECT_EQ(a.chords[k].name, b.chords[k].name);
    expect_same_bits(a.chords[k].E, b.chords[k].E, "chords.E");
    expect_same_bits(a.chords[k].area, b.chords[k].area, "chords.area");
    EXPECT_EQ(a.chords[k].points, b.chords[k].points);
    EXPECT_EQ(a.chords[k].segments, b.chords[k].segments);
  }
  ASSERT_EQ(a.tethers.size(), b.tethers.size());
  for (std::size_t k = 0; k < a.tethers.size(); ++k) {
    EXPECT_EQ(a.tethers[k].point, b.tethers[k].point);
    for (int m = 0; m < 3; ++m)
      expect_same_bits(a.tethers[k].anchor[m], b.tethers[k].anchor[m], "tethers.anchor");
    expect_same_bits(a.tethers[k].stiffness, b.tethers[k].stiffness, "tethers.stiffness");
  }
  ASSERT_EQ(a.beams.size(), b.beams.size());
  for (std::size_t k = 0; k < a.beams.size(); ++k) {
    EXPECT_EQ(a.beams[k].i, b.beams[k].i);
    EXPECT_EQ(a.beams[k].k, b.beams[k].k);
    EXPECT_EQ(a.beams[k].j, b.beams[k].j);
    EXPECT_EQ(a.beams[k].frame, b.beams[k].frame);
    expect_same_bits(a.beams[k].stiffness, b.beams[k].stiffness, "beams.stiffness");
    for (int m = 0; m < 3; ++m)
      expect_same_bits(a.beams[k].rest_curvature[m], b.beams[k].rest_curvature[m], "beams.rest_curvature");
  }
}

// Values that defeat a careless number formatter: not exact in binary, the extremes of the
// normal range, denormals, negative zero, integers that print without a decimal point.
std::vector<double> awkward_doubles() {
  using limits = std::numeric_limits<double>;
  return {0.1, 1.0 / 3.0, -2.0 / 3.0, 1e-300, -0.0, 0.0, limits::denorm_min(),
          -limits::denorm_min(), 2.5e-310, limits::min(), limits::max(), -limits::max(),
          limits::epsilon(), 1.0 + limits::epsilon(), 5.4e6, 1e23, 9007199254740993.0,
          123456789012345678.0, std::nextafter(0.1, 1.0), 4.35, 0.3};
}

Network awkward_network() {
  Network net = [] {
    // One file per process: ctest -j runs this binary's tests in parallel processes.
    const fs::path tmp = fs::temp_directory_path() / ("fg_network_io_example_" + std::to_string(::getpid()) + ".json");
    write_text(tmp, example_network().dump());
    Network n = read_network(tmp);
    fs::remove(tmp);
    return n;
  }();
  const auto values = awkward_doubles();
  net.points.resize(3, static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k)
    for (int d = 0; d < 3; ++d)
      net.points(d, static_cast<Eigen::Index>(k)) = values[(k + static_cast<std::size_t>(d)) % values.size()];
  // Positive awkward values where the rules want > 0.
  net.segments[0].stiffness = 1e-300;
  net.segments[1].stiffness = std::numeric_limits<double>::denorm_min();
  net.segments[2].rest_length = 0.1;
  net.segments[3].rest_length = 1.0 / 3.0;
  net.elements[0].area = 2.5e-310;
  net.elements[0].recon = Eigen::Vector3d(-0.0, 1.0 / 3.0, 1e-300);
  net.tethers[0].anchor = Eigen::Vector3d(0.1, -0.0, std::numeric_limits<double>::denorm_min());
  net.materials[0].E = 5.4e6 + 0.1;
  net.chords[0].area = 0.1 * 0.1;
  net.source.generator = "fibregen \"quoted\" \\ tab\t ünïcode";
  // Beams with awkward numbers; the last point index (20) needs a two-byte CBOR integer.
  using limits = std::numeric_limits<double>;
  net.beams = {{0, 4, 1, 2, 1e-300, Eigen::Vector3d(-0.0, 1.0 / 3.0, -2.5e-310)},
               {2, 4, 3, 20, limits::denorm_min(), Eigen::Vector3d(0.1, 0.0, -1e23)},
               {20, 5, 6, 19, 5.4e6 + 0.1, Eigen::Vector3d(-limits::max(), limits::min(), 9007199254740993.0)}};
  return net;
}

TEST_F(NetworkIo, ReadsTheDocumentedExample) {
  write_text(file("example.json"), example_network().dump(2));
  const Network net = read_network(file("example.json"));
  EXPECT_EQ(net.num_points(), 7);
  EXPECT_EQ(net.segments.size(), 6u);
  ASSERT_EQ(net.elements.size(), 1u);
  EXPECT_EQ(net.elements[0].points, (std::array<Index, 5>{0, 1, 2, 3, 4}));
  ASSERT_EQ(net.chords.size(), 1u);
  EXPECT_EQ(net.chords[0].segments, (std::vector<Index>{4, 5}));
  ASSERT_EQ(net.tethers.size(), 1u);
  EXPECT_EQ(net.tethers[0].point, 6);
  EXPECT_EQ(json::parse(net.source.config), example_network()["source"]["config"]);
  EXPECT_TRUE(net.beams.empty());  // "beams" is optional: absent = no bending
  // The example obeys the leaflet invariant sum s r^2 = 2 E h A_E over its element's segments.
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += net.segments[k].stiffness * std::pow(net.segments[k].rest_length, 2);
  EXPECT_NEAR(sum, 2 * 5.4e6 * 1e-4 * 1e-6, 1e-15);
}

// docs/network-format.md shows the example as the writer lays it out; keep the two in step.
TEST_F(NetworkIo, DocumentedExampleIsTheWritersOutput) {
  std::ifstream in(fs::path(IB_SOURCE_DIR) / "docs" / "network-format.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), {});
  const auto begin = doc.find("```json\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = doc.find("```", begin + 8);
  const std::string documented = doc.substr(begin + 8, end - begin - 8);
  write_text(file("doc.json"), documented);
  write_network(file("net.json"), read_network(file("doc.json")));
  std::ifstream written(file("net.json"));
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(written)), {}), documented);
  EXPECT_EQ(json::parse(documented), example_network());
}

TEST_F(NetworkIo, JsonRoundTripIsBitExact) {
  const Network net = awkward_network();
  write_network(file("net.json"), net);
  expect_identical(net, read_network(file("net.json")));
  EXPECT_FALSE(fs::exists(file("net.json.tmp")));
}

TEST_F(NetworkIo, CborRoundTripIsBitExact) {
  const Network net = awkward_network();
  write_network(file("net.cbor"), net);
  expect_identical(net, read_network(file("net.cbor")));
}

TEST_F(NetworkIo, JsonAndCborHoldTheSameStructure) {
  const Network net = awkward_network();
  write_network(file("net.json"), net);
  write_network(file("net.cbor"), net);
  std::ifstream cbor(file("net.cbor"), std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(cbor)), {});
  std::ifstream text(file("net.json"));
  // Compare as numbers of one type: CBOR stores some doubles as exact float32.
  const json from_cbor = json::parse(json::from_cbor(bytes).dump());
  const json from_json = json::parse(text);
  EXPECT_EQ(from_cbor, from_json);
}

TEST_F(NetworkIo, RandomBitPatternsRoundTripExactly) {
  std::mt19937_64 rng(12345);
  Network net = awkward_network();
  net.points.resize(3, 2000);
  for (Eigen::Index k = 0; k < net.points.size(); ++k) {
    double x;
    do x = std::bit_cast<double>(rng());
    while (!std::isfinite(x));
    net.points.data()[k] = x;
  }
  for (const char* name : {"net.json", "net.cbor"}) {
    write_network(file(name), net);
    const Network back = read_network(file(name));
    ASSERT_EQ(back.points.cols(), net.points.cols());
    int mismatches = 0;
    for (Eigen::Index k = 0; k < net.points.size(); ++k)
      mismatches += !same_bits(net.points.data()[k], back.points.data()[k]);
    EXPECT_EQ(mismatches, 0) << name;
  }
}

TEST_F(NetworkIo, EmptyConfigIsOmittedAndReadBackEmpty) {
  Network net = awkward_network();
  net.source.config.clear();
  write_network(file("net.json"), net);
  std::ifstream in(file("net.json"));
  EXPECT_FALSE(json::parse(in)["source"].contains("config"));
  EXPECT_EQ(read_network(file("net.json")).source.config, "");
}

// ---- beams (issue 8): optional, written only when there are any ---------------------------

TEST_F(NetworkIo, FileWithoutBeamsReadsAsNoBeams) {
  write_text(file("net.json"), example_network().dump());
  EXPECT_TRUE(read_network(file("net.json")).beams.empty());
  write_bytes(file("net.cbor"), json::to_cbor(example_network()));
  EXPECT_TRUE(read_network(file("net.cbor")).beams.empty());
}

TEST_F(NetworkIo, ReadsBeams) {
  for (const char* name : {"net.json", "net.cbor"}) {
    if (std::string(name) == "net.json")
      write_text(file(name), example_with_beams().dump());
    else
      write_bytes(file(name), json::to_cbor(example_with_beams()));
    const Network net = read_network(file(name));
    ASSERT_EQ(net.beams.size(), 2u) << name;
    const Beam& b = net.beams[1];
    EXPECT_EQ((std::array<Index, 4>{b.i, b.k, b.j, b.frame}), (std::array<Index, 4>{2, 4, 3, 0})) << name;
    EXPECT_EQ(b.stiffness, 2.5) << name;
    EXPECT_EQ(b.rest_curvature, Eigen::Vector3d(1.0e-4, -2.0e-4, 0.0)) << name;
  }
}

TEST_F(NetworkIo, NoBeamsWritesNoBeamsField) {
  Network net = awkward_network();
  net.beams.clear();
  write_network(file("net.json"), net);
  write_network(file("net.cbor"), net);
  std::ifstream text(file("net.json"));
  EXPECT_FALSE(json::parse(text).contains("beams"));
  std::ifstream cbor(file("net.cbor"), std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(cbor)), {});
  EXPECT_EQ(bytes.at(0), 0xa0 + 11);  // a map of the 11 required fields
  EXPECT_FALSE(json::from_cbor(bytes).contains("beams"));
  EXPECT_TRUE(read_network(file("net.cbor")).beams.empty());
}

TEST_F(NetworkIo, BeamsAreWrittenOnePerLineAfterTheTethers) {
  write_text(file("in.json"), example_with_beams().dump());
  write_network(file("net.json"), read_network(file("in.json")));
  std::ifstream in(file("net.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string tail =
      "  \"tethers\": [\n"
      "    [6, 5e-04, 5e-04, -0.01, 1e+05]\n"
      "  ],\n"
      "  \"beams\": [\n"
      "    [0, 4, 1, 2, 2.5, 0.0, 0.0, 0.0],\n"
      "    [2, 4, 3, 0, 2.5, 1e-04, -2e-04, 0.0]\n"
      "  ]\n"
      "}\n";
  ASSERT_GE(text.size(), tail.size());
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
}

TEST_F(NetworkIo, DuplicateBeamsFieldIsRefused) {
  std::string text = example_with_beams().dump();
  text.insert(1, R"("beams": [], )");
  write_text(file("net.json"), text);
  const auto msg = read_error(file("net.json"));
  EXPECT_EQ(msg, file("net.json").string() + ": beams: this field appears more than once");
}

TEST_F(NetworkIo, NonFiniteBeamNumbersAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::string pointer;
    double value;
    std::string says;
  };
  for (const Case& c : std::vector<Case>{{"/beams/1/4", inf, "beams[1][4]: stiffness must be finite, got inf"},
                                         {"/beams/1/4", nan, "beams[1][4]: stiffness must be finite, got nan"},
                                         {"/beams/0/5", nan, "beams[0][5]: rest curvature component must be finite, got nan"},
                                         {"/beams/1/7", -inf, "beams[1][7]: rest curvature component must be finite, got -inf"}}) {
    json j = example_with_beams();
    j[json::json_pointer(c.pointer)] = c.value;
    write_bytes(file("net.cbor"), json::to_cbor(j));
    EXPECT_EQ(read_error(file("net.cbor")), file("net.cbor").string() + ": " + c.says);
  }
}

// The example's CBOR with "beams" appended as an array header claiming `claimed` entries
// (0x9b + uint64) followed by the bytes of one beam.
std::vector<std::uint8_t> cbor_with_beams_claiming(std::uint64_t claimed) {
  auto bytes = json::to_cbor(example_network());
  bytes[0] = static_cast<std::uint8_t>(bytes[0] + 1);  // map of n+1 entries (n < 23)
  const std::string key = "beams";
  bytes.push_back(static_cast<std::uint8_t>(0x60 + key.size()));
  bytes.insert(bytes.end(), key.begin(), key.end());
  bytes.push_back(0x9b);
  for (int shift = 56; shift >= 0; shift -= 8) bytes.push_back(static_cast<std::uint8_t>(claimed >> shift));
  const auto beam = json::to_cbor(example_with_beams()["beams"][0]);
  bytes.insert(bytes.end(), beam.begin(), beam.end());
  return bytes;
}

TEST_F(NetworkIo, HugeCborBeamsHeaderIsRefusedBeforeAllocating) {
  // 1e12 beams would be 72 TB: believing the header would throw bad_alloc, not this.
  write_bytes(file("net.cbor"), cbor_with_beams_claiming(1'000'000'000'000));
  const auto msg = read_error(file("net.cbor"));
  EXPECT_EQ(msg.rfind(file("net.cbor").string() + ": beams: claims 1000000000000 entries, more than the file's ", 0), 0u)
      << msg;
}

TEST_F(NetworkIo, TruncatedCborBeamsAreRefused) {
  // A claim the file's size allows but its bytes do not hold: the reserve is capped by the
  // file size (9 bytes per beam at least), then the parse runs out of input.
  const auto probe = cbor_with_beams_claiming(0);
  write_bytes(file("net.cbor"), cbor_with_beams_claiming(probe.size() - 1));
  const auto msg = read_error(file("net.cbor"));
  EXPECT_EQ(msg.rfind(file("net.cbor").string() + ": beams[1]: not valid CBOR: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("unexpected end of input"), std::string::npos) << msg;
  // And a beam cut short inside its last number (c_n, a float32: 0.0).
  auto bytes = cbor_with_beams_claiming(1);
  bytes.resize(bytes.size() - 3);
  write_bytes(file("short.cbor"), bytes);
  const auto short_msg = read_error(file("short.cbor"));
  EXPECT_EQ(short_msg.rfind(file("short.cbor").string() + ": beams[0][7]: not valid CBOR: ", 0), 0u) << short_msg;
  EXPECT_NE(short_msg.find("unexpected end of input"), std::string::npos) << short_msg;
}

TEST_F(NetworkIo, WriteRefusesAnInvalidBeam) {
  Network net = awkward_network();
  net.beams[2].stiffness = 0.0;
  try {
    write_network(file("net.json"), net);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beams[2][4]: stiffness must be > 0, got 0"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file("net.json")));
}

TEST_F(NetworkIo, IntegersAreAcceptedWhereNumbersAreExpected) {
  json j = example_network();
  j["segments"][0][2] = 1080;
  j["materials"][0]["E"] = 5400000;
  write_text(file("net.json"), j.dump());
  const Network net = read_network(file("net.json"));
  EXPECT_EQ(net.segments[0].stiffness, 1080.0);
  EXPECT_EQ(net.materials[0].E, 5.4e6);
}

TEST_F(NetworkIo, UnknownFieldsAreIgnored) {
  // "More fields may be added" (DESIGN.md): a version-1 reader skips what it does not know,
  // at any level, however deeply nested.
  json j = example_network();
  j["comment"] = {{"nested", {1, 2, {{"deep", json::array({json::object()})}}}}};
  j["elements"][0]["quality"] = 0.93;
  j["source"]["host"] = "lab-7";
  write_text(file("net.json"), j.dump());
  const Network net = read_network(file("net.json"));
  EXPECT_EQ(net.elements.size(), 1u);
  write_bytes(file("net.cbor"), json::to_cbor(j));
  EXPECT_EQ(read_network(file("net.cbor")).segments.size(), 6u);
}

TEST_F(NetworkIo, WriteRefusesAnInvalidNetworkAndLeavesNothing) {
  Network net = awkward_network();
  net.segments[2].stiffness = -3;
  EXPECT_THROW(write_network(file("net.json"), net), InputError);
  EXPECT_FALSE(fs::exists(file("net.json")));
  EXPECT_FALSE(fs::exists(file("net.json.tmp")));
}

TEST_F(NetworkIo, WriteIntoAMissingFolderFailsNamingTheFile) {
  const fs::path target = file("no/such/folder/net.cbor");
  try {
    write_network(target, awkward_network());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(target));
}

TEST_F(NetworkIo, WriteReplacesAnExistingFile) {
  write_text(file("net.json"), "old");
  write_network(file("net.json"), awkward_network());
  EXPECT_EQ(read_network(file("net.json")).segments.size(), 6u);
}

// ---- files that are not network files ------------------------------------------------------

TEST_F(NetworkIo, UnknownExtensionIsRefused) {
  write_text(file("net.txt"), example_network().dump());
  const auto msg = read_error(file("net.txt"));
  EXPECT_NE(msg.find("net.txt"), std::string::npos) << msg;
  EXPECT_NE(msg.find(".json or .cbor"), std::string::npos) << msg;
  EXPECT_THROW(write_network(file("net.yaml"), awkward_network()), InputError);
}

TEST_F(NetworkIo, MissingFileIsRefused) {
  const auto msg = read_error(file("absent.json"));
  EXPECT_EQ(msg.rfind(file("absent.json").string() + ": ", 0), 0u) << msg;
}

TEST_F(NetworkIo, SyntaxErrorNamesFileAndPath) {
  std::string text = example_network().dump();
  text.replace(text.find("1080.0"), 6, "NaN");  // first segment's stiffness: JSON has no NaN
  write_text(file("net.json"), text);
  const auto msg = read_error(file("net.json"));
  EXPECT_EQ(msg.rfind(file("net.json").string() + ": segments[0][2]: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
}

TEST_F(NetworkIo, TruncatedCborIsRefused) {
  auto bytes = json::to_cbor(example_network());
  bytes.resize(bytes.size() / 2);
  write_bytes(file("net.cbor"), bytes);
  const auto msg = read_error(file("net.cbor"));
  EXPECT_EQ(msg.rfind(file("net.cbor").string() + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find("not valid CBOR"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unexpected end of input"), std::string::npos) << msg;
}

TEST_F(NetworkIo, TopLevelMustBeAnObject) {
  write_text(file("net.json"), "[1, 2, 3]");
  const auto msg = read_error(file("net.json"));
  EXPECT_EQ(msg.rfind(file("net.json").string() + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find("expected an object"), std::string::npos) << msg;
}

TEST_F(NetworkIo, DuplicateFieldIsRefused) {
  std::string text = example_network().dump();
  text.insert(1, R"("units": "SI", )");
  write_text(file("net.json"), text);
  const auto msg = read_error(file("net.json"));
  EXPECT_EQ(msg.rfind(file("net.json").string() + ": units: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("more than once"), std::string::npos) << msg;
}

// A CBOR array header may claim any length; the reader must not believe it before the file
// could possibly hold that many entries.
TEST_F(NetworkIo, HugeCborArrayHeaderIsRefusedBeforeAllocating) {
  json j = example_network();
  j.erase("points");
  auto bytes = json::to_cbor(j);
  // Append the key "points" and an array header claiming 1e12 entries (0x9b + uint64).
  bytes[0] = static_cast<std::uint8_t>(bytes[0] + 1);  // map of n+1 entries (n < 23)
  const std::string key = "points";
  bytes.push_back(static_cast<std::uint8_t>(0x60 + key.size()));
  bytes.insert(bytes.end(), key.begin(), key.end());
  bytes.push_back(0x9b);
  const std::uint64_t n = 1'000'000'000'000;
  for (int shift = 56; shift >= 0; shift -= 8) bytes.push_back(static_cast<std::uint8_t>(n >> shift));
  bytes.insert(bytes.end(), {0x83, 0x01, 0x02, 0x03});
  write_bytes(file("net.cbor"), bytes);
  const auto msg = read_error(file("net.cbor"));
  EXPECT_EQ(msg.rfind(file("net.cbor").string() + ": points: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("1000000000000"), std::string::npos) << msg;
}

// An unknown field may nest, but not without bound: the CBOR parser recurses per level.
TEST_F(NetworkIo, DeeplyNestedFieldIsRefusedWithoutCrashing) {
  json j = example_network();
  j["extra"] = nullptr;
  auto bytes = json::to_cbor(j);
  // Replace the null (0xf6) of "extra" by 100000 nested one-entry arrays.
  const std::string key = "extra";
  const auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end()) + 5;
  ASSERT_EQ(*at, 0xf6);
  std::vector<std::uint8_t> nested(100000, 0x81);
  nested.push_back(0xf6);
  bytes.erase(at);
  bytes.insert(std::search(bytes.begin(), bytes.end(), key.begin(), key.end()) + 5, nested.begin(), nested.end());
  write_bytes(file("net.cbor"), bytes);
  const auto msg = read_error(file("net.cbor"));
  EXPECT_EQ(msg.rfind(file("net.cbor").string() + ": extra: nested more than 256 levels deep", 0), 0u) << msg;
}

TEST_F(NetworkIo, NonFiniteCborNumbersAreRefused) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    json j = example_network();
    j["points"][3][1] = bad;
    write_bytes(file("net.cbor"), json::to_cbor(j));
    const auto msg = read_error(file("net.cbor"));
    EXPECT_EQ(msg.rfind(file("net.cbor").string() + ": points[3][1]: coordinate must be finite", 0), 0u) << msg;
  }
}

TEST_F(NetworkIo, OverflowingJsonNumberIsRefused) {
  std::string text = example_network().dump();
  text.replace(text.find("24000.0"), 7, "1e999");  // segments[4][2]
  write_text(file("net.json"), text);
  const auto msg = read_error(file("net.json"));
  EXPECT_EQ(msg.rfind(file("net.json").string() + ": segments[4][2]: ", 0), 0u) << msg;
}

TEST_F(NetworkIo, ValidateNetworkGivesTheSameMessages) {
  Network net = awkward_network();
  net.segments[4].stiffness = -3;
  try {
    validate_network(net, "net.json");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "net.json: segments[4][2]: stiffness must be > 0, got -3");
  }
  try {
    validate_network(net, "");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "segments[4][2]: stiffness must be > 0, got -3");
  }
  EXPECT_NO_THROW(validate_network(awkward_network(), "in memory"));
}

// ---- one bad file per rule: the example with one value changed ------------------------------

struct BadCase {
  std::string name;
  std::string pointer;  // JSON pointer of the value to change
  enum Op { set, erase, rename } op;
  json value;           // new value (set) or new key (rename)
  std::string path;     // the path the message must name ("" for the top level)
  std::string says;     // and a phrase it must contain
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.name; }

class BadNetworkFile : public NetworkIo, public ::testing::WithParamInterface<BadCase> {};

// Writes `j` with the change of case `c` as JSON and as CBOR and checks that both are refused
// with a message that starts with the file and the path and contains the phrase.
void expect_refused(const std::array<fs::path, 2>& files, json j, const BadCase& c);

TEST_P(BadNetworkFile, IsRefusedNamingFileAndPath) {
  expect_refused({file("net.json"), file("net.cbor")}, example_network(), GetParam());
}

// The same for the rules of "beams", on the example with two beams.
class BadBeamsFile : public BadNetworkFile {};

TEST_P(BadBeamsFile, IsRefusedNamingFileAndPath) {
  expect_refused({file("net.json"), file("net.cbor")}, example_with_beams(), GetParam());
}

void expect_refused(const std::array<fs::path, 2>& files, json j, const BadCase& c) {
  const json::json_pointer ptr(c.pointer);
  switch (c.op) {
    case BadCase::set: j[ptr] = c.value; break;
    case BadCase::erase: j[ptr.parent_pointer()].erase(ptr.back()); break;
    case BadCase::rename: {
      json v = j[ptr];
      j[ptr.parent_pointer()].erase(ptr.back());
      j[ptr.parent_pointer()][c.value.get<std::string>()] = v;
      break;
    }
  }
  const std::string prefix = c.path.empty() ? ": " : ": " + c.path + ": ";
  for (const fs::path& f : files) {
    if (f.extension() == ".json")
      write_text(f, j.dump());
    else
      write_bytes(f, json::to_cbor(j));
    const auto msg = read_error(f);
    EXPECT_EQ(msg.rfind(f.string() + prefix, 0), 0u) << "message: " << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << "message: " << msg;
  }
}

std::vector<BadCase> bad_cases() {
  using B = BadCase;
  return {
      // format and version
      {"WrongFormat", "/format", B::set, "fibre-netwerk", "format", "expected \"fibre-network\""},
      {"WrongVersion", "/version", B::set, 2, "version", "version 2 is not supported"},
      {"WrongUnits", "/units", B::set, "mm", "units", "expected \"SI\""},
      // shapes
      {"PointWithTwoCoordinates", "/points/2", B::set, {1.0, 2.0}, "points[2]", "3 numbers"},
      {"PointWithFourCoordinates", "/points/2", B::set, {1.0, 2.0, 3.0, 4.0}, "points[2]", "3 numbers"},
      {"SegmentWithThreeEntries", "/segments/1", B::set, {0, 4, 1.0}, "segments[1]", "4 entries"},
      {"ElementWithFourPoints", "/elements/0/points", B::set, {0, 1, 2, 3}, "elements[0].points", "5 point indices"},
      {"ReconWithTwoEntries", "/elements/0/recon", B::set, {1.0, 1.0}, "elements[0].recon", "3 numbers"},
      {"TetherWithFourEntries", "/tethers/0", B::set, {6, 0.0, 0.0, 1.0}, "tethers[0]", "5 entries"},
      // indices out of range
      {"SegmentPointOutOfRange", "/segments/3/1", B::set, 7, "segments[3][1]", "must be in [0, 7), got 7"},
      {"SegmentPointNegative", "/segments/3/0", B::set, -1, "segments[3][0]", "must be in [0, 7), got -1"},
      {"SegmentPointHuge", "/segments/3/0", B::set, std::uint64_t{1} << 63, "segments[3][0]", "9223372036854775808"},
      {"ElementPointOutOfRange", "/elements/0/points/4", B::set, 70, "elements[0].points[4]", "got 70"},
      {"ElementRegionOutOfRange", "/elements/0/region", B::set, 1, "elements[0].region", "must be in [0, 1)"},
      {"RegionMaterialOutOfRange", "/regions/0/material", B::set, 3, "regions[0].material", "must be in [0, 1)"},
      {"ChordPointOutOfRange", "/chords/0/points/2", B::set, 9, "chords[0].points[2]", "must be in [0, 7)"},
      {"ChordSegmentOutOfRange", "/chords/0/segments/1", B::set, 6, "chords[0].segments[1]", "must be in [0, 6)"},
      {"TetherPointOutOfRange", "/tethers/0/0", B::set, 7, "tethers[0][0]", "must be in [0, 7)"},
      // non-positive stiffness, rest length and other positive quantities
      {"NegativeStiffness", "/segments/2/2", B::set, -3, "segments[2][2]", "stiffness must be > 0, got -3"},
      {"ZeroStiffness", "/segments/2/2", B::set, 0.0, "segments[2][2]", "stiffness must be > 0, got 0"},
      {"ZeroRestLength", "/segments/5/3", B::set, 0.0, "segments[5][3]", "rest length must be > 0"},
      {"NegativeRestLength", "/segments/5/3", B::set, -1e-3, "segments[5][3]", "rest length must be > 0"},
      {"NegativeTetherStiffness", "/tethers/0/4", B::set, -1.0, "tethers[0][4]", "stiffness must be > 0"},
      {"ZeroYoungsModulus", "/materials/0/E", B::set, 0.0, "materials[0].E", "must be > 0"},
      {"NegativeThickness", "/materials/0/thickness", B::set, -1e-4, "materials[0].thickness", "must be > 0"},
      {"ZeroElementArea", "/elements/0/area", B::set, 0.0, "elements[0].area", "area must be > 0"},
      {"ZeroChordArea", "/chords/0/area", B::set, 0.0, "chords[0].area", "must be > 0"},
      {"NegativeChordModulus", "/chords/0/E", B::set, -3e8, "chords[0].E", "must be > 0"},
      // degenerate topology
      {"ElementPointsNotDistinct", "/elements/0/points/3", B::set, 0, "elements[0].points", "must be distinct"},
      {"SegmentJoinsPointToItself", "/segments/1/1", B::set, 4, "segments[1]", "two different points"},
      // wrong types
      {"FormatNotAString", "/format", B::set, 1, "format", "expected a string"},
      {"VersionNotAnInteger", "/version", B::set, 1.5, "version", "expected an integer"},
      {"VersionIsAFloat", "/version", B::set, 1.0, "version", "expected an integer, got 1.0"},
      {"CoordinateIsAString", "/points/0/1", B::set, "0.0", "points[0][1]", "expected a number"},
      {"CoordinateIsNull", "/points/0/1", B::set, nullptr, "points[0][1]", "expected a number"},
      {"IndexIsFractional", "/segments/0/0", B::set, 1.5, "segments[0][0]", "expected an integer"},
      {"PointIsANumber", "/points/1", B::set, 3.0, "points[1]", "expected an array"},
      {"PointsIsAnObject", "/points", B::set, json::object(), "points", "expected an array"},
      {"MaterialsIsAnArrayOfArrays", "/materials/0", B::set, {1, 2}, "materials[0]", "expected an object"},
      {"SourceIsAString", "/source", B::set, "square.msh", "source", "expected an object"},
      {"ConfigIsAString", "/source/config", B::set, "{}", "source.config", "expected an object"},
      {"NameIsANumber", "/regions/0/name", B::set, 7, "regions[0].name", "expected a string"},
      {"ChordSegmentsIsANumber", "/chords/0/segments", B::set, 4, "chords[0].segments", "expected an array"},
      {"ElementRegionIsBool", "/elements/0/region", B::set, true, "elements[0].region", "expected an integer"},
      // missing required fields (a misspelt field is a missing one)
      {"MissingSegments", "/segments", B::erase, nullptr, "", "missing required field \"segments\""},
      {"MisspeltSegments", "/segments", B::rename, "segmnets", "", "missing required field \"segments\""},
      {"MissingFormat", "/format", B::erase, nullptr, "", "missing required field \"format\""},
      {"MissingTethers", "/tethers", B::erase, nullptr, "", "missing required field \"tethers\""},
      {"MissingElementArea", "/elements/0/area", B::erase, nullptr, "elements[0]", "missing required field \"area\""},
      {"MissingSourceSha", "/source/sha256", B::erase, nullptr, "source", "missing required field \"sha256\""},
      {"MisspeltThickness", "/materials/0/thickness", B::rename, "thicknes", "materials[0]", "missing required field \"thickness\""},
      {"MissingChordPoints", "/chords/0/points", B::erase, nullptr, "chords[0]", "missing required field \"points\""},
  };
}

INSTANTIATE_TEST_SUITE_P(Rules, BadNetworkFile, ::testing::ValuesIn(bad_cases()),
                         [](const auto& info) { return info.param.name; });

std::vector<BadCase> bad_beam_cases() {
  using B = BadCase;
  const std::string shape = "expected an array of 8 values [i, k, j, frame, stiffness, c_t, c_w, c_n], ";
  return {
      // shapes and types
      {"BeamWithSevenEntries", "/beams/1", B::set, {2, 4, 3, 0, 2.5, 0.0, 0.0}, "beams[1]", shape + "got 7 entries"},
      {"BeamWithNineEntries", "/beams/0", B::set, {0, 4, 1, 2, 2.5, 0.0, 0.0, 0.0, 0.0}, "beams[0]", shape + "got "},
      {"BeamIsANumber", "/beams/1", B::set, 3.0, "beams[1]", "expected an array of 8 values"},
      {"BeamsIsAnObject", "/beams", B::set, json::object(), "beams", "expected an array, got an object"},
      {"BeamIndexIsFractional", "/beams/0/1", B::set, 4.5, "beams[0][1]", "expected an integer index, got 4.5"},
      {"BeamFrameIsNull", "/beams/1/3", B::set, nullptr, "beams[1][3]", "expected an integer index, got null"},
      {"BeamStiffnessIsAString", "/beams/1/4", B::set, "2.5", "beams[1][4]", "expected a number, got the string \"2.5\""},
      {"BeamCurvatureIsBool", "/beams/0/6", B::set, false, "beams[0][6]", "expected a number, got false"},
      // indices in range, each of the four
      {"BeamIOutOfRange", "/beams/1/0", B::set, 7, "beams[1][0]", "point index must be in [0, 7), got 7"},
      {"BeamKOutOfRange", "/beams/1/1", B::set, 70, "beams[1][1]", "point index must be in [0, 7), got 70"},
      {"BeamJNegative", "/beams/0/2", B::set, -1, "beams[0][2]", "point index must be in [0, 7), got -1"},
      {"BeamFrameOutOfRange", "/beams/0/3", B::set, 7, "beams[0][3]", "point index must be in [0, 7), got 7"},
      {"BeamPointHuge", "/beams/0/0", B::set, std::uint64_t{1} << 63, "beams[0][0]", "integer 9223372036854775808 is too large"},
      // four distinct points
      {"BeamFrameOnAnEnd", "/beams/0/3", B::set, 0, "beams[0]",
       "the 4 points [i, k, j, frame] must be distinct, got [0, 4, 1, 0]"},
      {"BeamEndsEqual", "/beams/1/2", B::set, 2, "beams[1]",
       "the 4 points [i, k, j, frame] must be distinct, got [2, 4, 2, 0]"},
      // stiffness > 0 (curvature may be zero or negative: example_with_beams has both)
      {"BeamZeroStiffness", "/beams/1/4", B::set, 0.0, "beams[1][4]", "stiffness must be > 0, got 0"},
      {"BeamNegativeStiffness", "/beams/0/4", B::set, -2.5, "beams[0][4]", "stiffness must be > 0, got -2.5"},
  };
}

INSTANTIATE_TEST_SUITE_P(Rules, BadBeamsFile, ::testing::ValuesIn(bad_beam_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace fg
