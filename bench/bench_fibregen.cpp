// fibregen's stages on a 1000 x 1000 quad grid read from a gmsh .msh 4.1 file (1e6 quads,
// 53 MB, written on first use to $TMPDIR): import, mesh checks, network construction (Eq. 6),
// SHA-256 of the mesh, CBOR write. Each stage is timed alone, three repetitions; the whole
// command's wall time and peak memory come from `/usr/bin/time -v fibregen ...`
// (docs/benchmarks.md, "## fibregen (issue 3)").
//
//   bench_fibregen [--benchmark_filter=...] [n=1000 via FIBREGEN_BENCH_N]
#include "construct/build_network.hpp"
#include "construct/sha256.hpp"
#include "checks/mesh_checks.hpp"
#include "mesh/read_mesh.hpp"
#include "network/network_io.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace {

namespace fs = std::filesystem;

int grid_n() {
  const char* n = std::getenv("FIBREGEN_BENCH_N");
  return n ? std::atoi(n) : 1000;
}

// An n x n grid of 10 um quads (written in mm) with one physical surface, as gmsh writes it.
fs::path grid_msh() {
  const int n = grid_n(), N = n + 1;
  const fs::path file = fs::temp_directory_path() / fmt::format("bench_fibregen_grid{}.msh", n);
  if (fs::exists(file)) return file;
  const fs::path partial = fs::path(file).concat(".partial");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(partial.c_str(), "w"), &std::fclose);
  const long nn = static_cast<long>(N) * N, nq = static_cast<long>(n) * n;
  fmt::print(f.get(), "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"leaflet\"\n$EndPhysicalNames\n");
  fmt::print(f.get(), "$Entities\n0 0 1 0\n1 0 0 0 {} {} 0 1 1 0\n$EndEntities\n", 0.01 * n, 0.01 * n);
  fmt::print(f.get(), "$Nodes\n1 {} 1 {}\n2 1 0 {}\n", nn, nn, nn);
  for (long k = 1; k <= nn; ++k) fmt::print(f.get(), "{}\n", k);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) fmt::print(f.get(), "{} {} 0\n", 0.01 * i, 0.01 * j);
  fmt::print(f.get(), "$EndNodes\n$Elements\n1 {} 1 {}\n2 1 3 {}\n", nq, nq, nq);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const long a = 1 + i + static_cast<long>(N) * j;
      fmt::print(f.get(), "{} {} {} {} {}\n", 1 + i + static_cast<long>(n) * j, a, a + 1, a + 1 + N, a + N);
    }
  fmt::print(f.get(), "$EndElements\n");
  f.reset();
  fs::rename(partial, file);
  return file;
}

const fg::FibregenConfig& config() {
  static const fg::FibregenConfig c =
      fg::parse_fibregen_config(R"({"unit": "mm", "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4}}})", "bench");
  return c;
}

fg::QuadMesh imported() {
  std::vector<std::string> warnings;
  return fg::read_mesh(grid_msh(), {1e-3, 0}, warnings);
}

void BM_Import(benchmark::State& state) {
  const fs::path file = grid_msh();
  for (auto _ : state) {
    std::vector<std::string> warnings;
    benchmark::DoNotOptimize(fg::read_mesh(file, {1e-3, 0}, warnings));
  }
}

void BM_MeshChecks(benchmark::State& state) {
  const fg::QuadMesh mesh = imported();
  for (auto _ : state) {
    state.PauseTiming();
    fg::QuadMesh copy = mesh;
    state.ResumeTiming();
    std::vector<std::string> warnings;
    benchmark::DoNotOptimize(fg::check_and_repair_mesh(copy, "bench", warnings));
  }
}

void BM_BuildNetwork(benchmark::State& state) {
  const fg::QuadMesh mesh = imported();
  for (auto _ : state) {
    std::vector<std::string> warnings;
    benchmark::DoNotOptimize(fg::build_network(mesh, config(), warnings));
  }
  state.counters["quads"] = static_cast<double>(mesh.num_quads());
}

void BM_Sha256(benchmark::State& state) {
  const fs::path file = grid_msh();
  for (auto _ : state) benchmark::DoNotOptimize(fg::sha256_hex_of_file(file));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(fs::file_size(file)));
}

void BM_WriteCbor(benchmark::State& state) {
  std::vector<std::string> warnings;
  const fg::Network network = fg::build_network(imported(), config(), warnings);
  const fs::path out = fs::temp_directory_path() / "bench_fibregen.cbor";
  for (auto _ : state) fg::write_network(out, network);
  fs::remove(out);
}

}  // namespace

BENCHMARK(BM_Import)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_MeshChecks)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_BuildNetwork)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_Sha256)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_WriteCbor)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_MAIN();
