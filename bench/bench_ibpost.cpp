// ibpost per-frame cost at 1e6 elements (a 1000 x 1000 quad grid, 3e6 points, 4e6 springs):
// the element and segment fields, the summary, and each file written. Target (issue 5): a
// frame processed and written (surface .vtp + fibres .vtp + elements.csv) in under 2 s.
//
//   build/bench/bench_ibpost --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Files go to $BENCH_IBPOST_DIR (default /tmp/bench_ibpost), removed at the end.
#include "post/elements_csv.hpp"
#include "post/fold_angle.hpp"
#include "post/frame_summary.hpp"
#include "post/vtk_output.hpp"

#include "../tests/libfibregen/post/test_networks.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

constexpr int n_side = 1000;  // 1e6 elements

struct Case {
  fg::Network net;
  fg::PostModel model;
  Eigen::Matrix3Xd X;
  fs::path dir;

  Case() {
    net = fg::testing::grid_network(n_side, n_side, [](int i, int j) {
      const double h = 1e-5;
      return Eigen::Vector3d(i * h, j * h, 1e-3 * std::sin(0.01 * i) * std::cos(0.013 * j));
    });
    model = fg::build_post_model(net, "bench");
    // A smooth non-affine deformation: stretch, shear and bulge.
    X = net.points;
    for (Eigen::Index k = 0; k < X.cols(); ++k) {
      const Eigen::Vector3d p = X.col(k);
      X.col(k) = Eigen::Vector3d(1.1 * p.x() + 0.05 * p.y(), 0.95 * p.y(), p.z() + 0.02 * std::sin(100 * p.x()) * p.y());
    }
    const char* env = std::getenv("BENCH_IBPOST_DIR");
    dir = env ? fs::path(env) : fs::temp_directory_path() / "bench_ibpost";
    fs::create_directories(dir);
  }
  ~Case() { fs::remove_all(dir); }
};

Case& the_case() {
  static Case c;  // built once (~2 s), shared by the benchmarks
  return c;
}

void elements_counter(benchmark::State& state) {
  state.counters["elements"] = static_cast<double>(the_case().net.elements.size());
}

void BM_element_fields(benchmark::State& state) {
  Case& c = the_case();
  fg::ElementFields f;
  if (state.range(0) == 1) fg::compute_element_fields(c.model, c.X, f);  // warm: a later frame
  for (auto _ : state) {
    if (state.range(0) == 0) f = fg::ElementFields();  // fresh memory (first frame)
    fg::compute_element_fields(c.model, c.X, f);
  }
  elements_counter(state);
}

// The fold angle alone (fold_angle.hpp, part of BM_element_fields): per frame, and the
// same-region neighbour list built once per network (in build_post_model).
void BM_fold_angles(benchmark::State& state) {
  Case& c = the_case();
  std::vector<Eigen::Vector3d> normal;
  std::vector<double> fold;
  fg::fold_angles_deg(c.net, c.model.neighbours, c.X, normal, fold);
  for (auto _ : state) fg::fold_angles_deg(c.net, c.model.neighbours, c.X, normal, fold);
  elements_counter(state);
}

void BM_element_neighbours(benchmark::State& state) {
  Case& c = the_case();
  for (auto _ : state) benchmark::DoNotOptimize(fg::element_neighbours(c.net));
  elements_counter(state);
}

void BM_segment_fields(benchmark::State& state) {
  Case& c = the_case();
  fg::SegmentFields f;
  for (auto _ : state) fg::compute_segment_fields(c.model, c.X, f);
}

void BM_summary(benchmark::State& state) {
  Case& c = the_case();
  const auto f = fg::compute_element_fields(c.model, c.X);
  const auto s = fg::compute_segment_fields(c.model, c.X);
  for (auto _ : state) benchmark::DoNotOptimize(fg::summarise_frame(c.model, f, s, c.X, 0, 0));
}

// Arg 0: uncompressed / LZ4. The writer is kept from frame to frame (its first frame pays
// for building the topology and fresh arrays: BM_frame_first_written).
void BM_write_surface_vtp(benchmark::State& state) {
  Case& c = the_case();
  const auto f = fg::compute_element_fields(c.model, c.X);
  const auto comp = state.range(0) ? fg::VtkCompression::lz4 : fg::VtkCompression::none;
  fg::VtpSeriesWriter w(c.model, comp);
  w.write_surface(c.dir / "surface.vtp", f);
  for (auto _ : state) w.write_surface(c.dir / "surface.vtp", f);
  state.counters["MB"] = static_cast<double>(fs::file_size(c.dir / "surface.vtp")) / 1e6;
}

void BM_write_fibres_vtp(benchmark::State& state) {
  Case& c = the_case();
  const auto s = fg::compute_segment_fields(c.model, c.X);
  const auto comp = state.range(0) ? fg::VtkCompression::lz4 : fg::VtkCompression::none;
  fg::VtpSeriesWriter w(c.model, comp);
  w.write_fibres(c.dir / "fibres.vtp", c.X, s);
  for (auto _ : state) w.write_fibres(c.dir / "fibres.vtp", c.X, s);
  state.counters["MB"] = static_cast<double>(fs::file_size(c.dir / "fibres.vtp")) / 1e6;
}

void BM_write_elements_csv(benchmark::State& state) {
  Case& c = the_case();
  const auto f = fg::compute_element_fields(c.model, c.X);
  for (auto _ : state) fg::write_elements_csv(c.dir / "elements.csv", c.model, f);
  state.counters["MB"] = static_cast<double>(fs::file_size(c.dir / "elements.csv")) / 1e6;
}

// One whole frame as ibpost does it: fields, summary, both .vtp files and elements.csv.
// Steady state of a series: buffers and VTK datasets kept from the previous frame.
void BM_frame_processed_and_written(benchmark::State& state) {
  Case& c = the_case();
  const auto comp = state.range(0) ? fg::VtkCompression::lz4 : fg::VtkCompression::none;
  fg::ElementFields f;
  fg::SegmentFields s;
  fg::VtpSeriesWriter w(c.model, comp);
  auto frame = [&] {
    fg::compute_element_fields(c.model, c.X, f);
    fg::compute_segment_fields(c.model, c.X, s);
    benchmark::DoNotOptimize(fg::summarise_frame(c.model, f, s, c.X, 0, 0));
    w.write_surface(c.dir / "surface.vtp", f);
    w.write_fibres(c.dir / "fibres.vtp", c.X, s);
    fg::write_elements_csv(c.dir / "elements.csv", c.model, f);
  };
  frame();  // warm
  for (auto _ : state) frame();
  elements_counter(state);
}

// The first (or only) frame of a run: every buffer and VTK array is fresh memory.
void BM_frame_first_written(benchmark::State& state) {
  Case& c = the_case();
  const auto comp = state.range(0) ? fg::VtkCompression::lz4 : fg::VtkCompression::none;
  for (auto _ : state) {
    fg::ElementFields f;
    fg::SegmentFields s;
    fg::VtpSeriesWriter w(c.model, comp);
    fg::compute_element_fields(c.model, c.X, f);
    fg::compute_segment_fields(c.model, c.X, s);
    benchmark::DoNotOptimize(fg::summarise_frame(c.model, f, s, c.X, 0, 0));
    w.write_surface(c.dir / "surface.vtp", f);
    w.write_fibres(c.dir / "fibres.vtp", c.X, s);
    fg::write_elements_csv(c.dir / "elements.csv", c.model, f);
  }
  elements_counter(state);
}

}  // namespace

BENCHMARK(BM_element_fields)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_fold_angles)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_element_neighbours)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_segment_fields)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_summary)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_surface_vtp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_fibres_vtp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_write_elements_csv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_frame_processed_and_written)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_frame_first_written)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
