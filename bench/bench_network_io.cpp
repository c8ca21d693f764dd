// Network file I/O at scale (issue 2): write and read a network of 1e6 points, 2e6 segments
// and 5e5 elements as JSON and as CBOR. Two references from nlohmann's own code run on the
// same files: its SAX parser with a handler that does nothing (the floor for any reader
// built on it) and its DOM parse (what the streaming reader replaces).
//
// Time: Google Benchmark, one iteration per repetition; run with --benchmark_repetitions=5
// and quote the medians. Peak memory: each case also runs once in a fresh child process
// (this program with --peak), whose peak resident set size (VmHWM) is the counter peak_MB;
// for the write cases that includes building the network (counter network_MB).
//
//   bench_network_io --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Files go to $FG_BENCH_DIR (default: the system temp folder), ~0.4 GB in all.
#include "network/chunked_file.hpp"  // the reader's input, for the SAX floor
#include "network/network_io.hpp"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace {

namespace fs = std::filesystem;
using fg::Index;
using fg::Network;

constexpr Index num_points = 1'000'000;
constexpr Index num_segments = 2'000'000;
constexpr Index num_elements = 500'000;

// Sizes and number lengths as fibregen makes them: coordinates within a 30 mm valve, all
// doubles carrying 16-17 significant digits, indices spread over the whole range. (The
// connectivity is random: it does not change the file's size or the parser's work.)
Network synthetic_network() {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> coord(-0.015, 0.015), factor(0.5, 1.5);
  std::uniform_int_distribution<Index> any_point(0, num_points - 1), near_point(0, num_points - 5000);
  std::uniform_int_distribution<Index> step(1, 999);
  Network net;
  net.source = {"mitral.msh", std::string(64, 'a'), "fibregen 0.1.0", R"({"mesh":{"unit":"mm"}})"};
  net.materials = {{"leaflet", 5.4e6, 1e-4}};
  net.regions = {{"anterior", 0}, {"posterior", 0}};
  net.points.resize(3, num_points);
  for (Index k = 0; k < net.points.size(); ++k) net.points.data()[k] = coord(rng);
  net.segments.resize(num_segments);
  for (auto& s : net.segments) {
    s.i = any_point(rng);
    s.j = (s.i + 1 + any_point(rng) % (num_points - 1)) % num_points;
    s.stiffness = 1080.0 * factor(rng);
    s.rest_length = 5e-4 * factor(rng);
  }
  net.elements.resize(num_elements);
  for (auto& e : net.elements) {
    e.region = any_point(rng) % 2;
    Index p = near_point(rng);
    for (auto& q : e.points) q = p += step(rng) % 1000;
    e.area = 1e-6 * factor(rng);
    e.recon = Eigen::Vector3d(factor(rng), factor(rng), 100.0 * coord(rng));
  }
  for (int c = 0; c < 100; ++c) {
    fg::Chord chord{fmt::format("chord_{}", c), 3e8, 4e-7, {}, {}};
    for (int k = 0; k < 20; ++k) chord.points.push_back(any_point(rng));
    for (int k = 0; k < 19; ++k) chord.segments.push_back(any_point(rng) % num_segments);
    net.chords.push_back(std::move(chord));
  }
  for (int t = 0; t < 1000; ++t)
    net.tethers.push_back({any_point(rng), Eigen::Vector3d(coord(rng), coord(rng), coord(rng)), 1e5});
  return net;
}

const Network& network() {
  static const Network net = synthetic_network();
  return net;
}

fs::path bench_dir() {
  const char* env = std::getenv("FG_BENCH_DIR");
  fs::path dir = env ? fs::path(env) : fs::temp_directory_path() / "fg_bench_network_io";
  fs::create_directories(dir);
  return dir;
}

// The input files, written once.
fs::path input_file(std::string_view ext) {
  static std::map<std::string, fs::path> files;
  auto& f = files[std::string(ext)];
  if (f.empty()) {
    f = bench_dir() / fmt::format("network{}", ext);
    fg::write_network(f, network());
  }
  return f;
}

nlohmann::json dom_read(const fs::path& file) {
  std::string bytes(fs::file_size(file), '\0');
  std::ifstream(file, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file.extension() == ".json" ? nlohmann::json::parse(bytes) : nlohmann::json::from_cbor(bytes);
}

// nlohmann's SAX parser with a handler that does nothing, fed by the reader's own chunked
// input: the floor for any reader built on nlohmann.
struct NullSax : nlohmann::json_sax<nlohmann::json> {
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};

bool sax_floor(const fs::path& file) {
  fg::ChunkedFile input(file);
  NullSax sax;
  const auto format = file.extension() == ".json" ? nlohmann::json::input_format_t::json
                                                   : nlohmann::json::input_format_t::cbor;
  return nlohmann::json::sax_parse(fg::ByteIterator(input), fg::ByteIterator(), &sax, format);
}

// ---- peak memory in a fresh process ---------------------------------------------------------

double peak_resident_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.starts_with("VmHWM:")) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

// Child mode: `--peak read|floor|dom|write FILE` runs the case once and prints its peak RSS.
int run_peak_child(std::string_view op, const fs::path& file) {
  if (op == "read") {
    benchmark::DoNotOptimize(fg::read_network(file));
  } else if (op == "dom") {
    benchmark::DoNotOptimize(dom_read(file));
  } else if (op == "floor") {
    benchmark::DoNotOptimize(sax_floor(file));
  } else if (op == "write") {
    const Network net = synthetic_network();
    std::printf("network_MB %.1f\n", peak_resident_mb());
    fg::write_network(file, net);
  } else {
    return 2;
  }
  std::printf("peak_MB %.1f\n", peak_resident_mb());
  return 0;
}

// Runs a case in a child process; returns its printed counters.
std::map<std::string, double> measure_in_child(std::string_view op, const fs::path& file) {
  const auto self = fs::read_symlink("/proc/self/exe");
  const auto command = fmt::format("'{}' --peak {} '{}'", self.string(), op, file.string());
  std::map<std::string, double> counters;
  if (std::FILE* pipe = popen(command.c_str(), "r")) {
    char name[64];
    double value;
    while (std::fscanf(pipe, "%63s %lf", name, &value) == 2) counters[name] = value;
    pclose(pipe);
  }
  return counters;
}

void add_peak_counters(benchmark::State& state, std::string_view op, const fs::path& file) {
  static std::map<std::string, std::map<std::string, double>> cache;  // once per case
  auto& counters = cache[fmt::format("{} {}", op, file.string())];
  if (counters.empty()) counters = measure_in_child(op, file);
  for (const auto& [name, value] : counters) state.counters[name] = value;
  state.counters["file_MB"] = static_cast<double>(fs::file_size(file)) / (1024.0 * 1024.0);
}

// ---- the cases ----------------------------------------------------------------------------

void BM_write(benchmark::State& state, std::string ext) {
  const Network& net = network();
  const auto file = bench_dir() / fmt::format("written{}", ext);
  for (auto _ : state) fg::write_network(file, net);
  add_peak_counters(state, "write", file);
}

void BM_read(benchmark::State& state, std::string ext) {
  const auto file = input_file(ext);
  for (auto _ : state) benchmark::DoNotOptimize(fg::read_network(file));
  add_peak_counters(state, "read", file);
}

void BM_dom_read(benchmark::State& state, std::string ext) {
  const auto file = input_file(ext);
  for (auto _ : state) benchmark::DoNotOptimize(dom_read(file));
  add_peak_counters(state, "dom", file);
}

void BM_sax_floor(benchmark::State& state, std::string ext) {
  const auto file = input_file(ext);
  for (auto _ : state)
    if (!sax_floor(file)) state.SkipWithError("parse error");
  add_peak_counters(state, "floor", file);
}

void register_all() {
  for (const std::string ext : {".json", ".cbor"}) {
    const auto name = ext.substr(1);
    for (auto* b : {benchmark::RegisterBenchmark(("write_" + name).c_str(), BM_write, ext),
                    benchmark::RegisterBenchmark(("read_" + name).c_str(), BM_read, ext),
                    benchmark::RegisterBenchmark(("nlohmann_sax_floor_" + name).c_str(), BM_sax_floor, ext),
                    benchmark::RegisterBenchmark(("nlohmann_dom_read_" + name).c_str(), BM_dom_read, ext)})
      b->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string_view(argv[1]) == "--peak") return run_peak_child(argv[2], argv[3]);
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const char* name : {"network.json", "network.cbor", "written.json", "written.cbor"})
    fs::remove(bench_dir() / name);
  return 0;
}
