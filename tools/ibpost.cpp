// ibpost: strains, stresses, ParaView files and pictures from an ibsolve run (docs/ibpost.md).
//
//   ibpost NETWORK RESULTS_DIR [--frames all|last|TIME,...] [--output DIR]
//   ibpost NETWORK --positions FILE [--output DIR]
//
// Exit codes: 0 success, 1 bad input (nothing written), 2 bad command line.

#include "console_log.hpp"
#include "network/input_error.hpp"
#include "post/run_post.hpp"

#include <ibvalve/version.hpp>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// "all", "last" or a comma-separated list of times [s].
bool parse_frames(const std::string& text, fg::PostOptions& o) {
  if (text == "all") {
    o.frames = fg::FrameSelection::all;
    return true;
  }
  if (text == "last") {
    o.frames = fg::FrameSelection::last;
    return true;
  }
  o.frames = fg::FrameSelection::times;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = std::min(text.find(',', start), text.size());
    double t = 0;
    const char* b = text.data() + start;
    const char* e = text.data() + comma;
    const auto [end, ec] = std::from_chars(b, e, t);
    if (b == e || ec != std::errc() || end != e) return false;
    o.times.push_back(t);
    start = comma + 1;
  }
  return !o.times.empty();
}

// ibplot.py: installed next to the executable (the build copies it there), else the source tree.
fs::path find_plot_script() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::is_regular_file(exe.parent_path() / "ibplot.py")) return exe.parent_path() / "ibplot.py";
  return fs::path(IB_SOURCE_DIR) / "tools" / "ibplot.py";
}

// At 1e6 elements ibpost touches ~1 GB of fresh arrays; on this kind of VM a 4 KiB page
// fault is expensive (half the CPU of a first frame in perf). glibc backs large blocks
// with transparent huge pages when its hugetlb tunable is set, read only at start-up: for a
// large network, re-run once with it set (as tools/fibregen.cpp does for large meshes).
void use_huge_pages_for_large_network(const fs::path& network, char** argv) {
  std::error_code ec;
  if (std::getenv("GLIBC_TUNABLES") != nullptr || fs::file_size(network, ec) < (32u << 20) || ec) return;
  ::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: then carry on as we are
  ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ibpost: rebuild the valve surface from fibre points (Eqs. 7-8) and report "
               "surface and fibre strains, fibre stresses, ParaView files and pictures"};
  app.set_version_flag("--version", fmt::format("ibpost {} ({})", ibvalve::version, ibvalve::git_revision));
  app.failure_message(CLI::FailureMessage::help);

  fg::PostOptions o;
  std::string network, results, positions, output, frames = "last", export_network, snapshot;
  std::string compression = "none", slice_normal = "y", plot_script;
  bool no_vtk = false, no_csv = false, no_summary = false, no_plots = false, verbose = false, quiet = false;
  app.add_option("NETWORK", network, "network file (.json or .cbor) written by fibregen")->required();
  app.add_option("RESULTS_DIR", results, "ibsolve results folder (frames in RESULTS_DIR/frames)");
  app.add_option("--positions", positions,
                 "a network file whose points are the deformed positions (instead of RESULTS_DIR)");
  int structure = -1;
  auto* structure_opt = app.add_option("--structure", structure,
                 "which structure of RESULTS_DIR/run.json is NETWORK (default: the one with that file)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--frames", frames, "frames to process: all, last, or times in s (nearest frame), e.g. 0.1,0.2")
      ->capture_default_str();
  app.add_option("--output,-o", output, "output folder (default RESULTS_DIR/post, or <FILE>_post beside --positions)");
  app.add_option("--export-network", export_network,
                 "write the network with its points at the chosen (last processed) frame");
  app.add_flag("--no-vtk", no_vtk, "skip the ParaView files (.vtp, .pvd)");
  app.add_flag("--no-csv", no_csv, "skip elements.csv");
  app.add_flag("--no-summary", no_summary, "skip summary.json");
  app.add_flag("--no-plots", no_plots, "skip the PNG pictures (no Python needed then)");
  app.add_option("--vtk-compression", compression, "none or lz4")
      ->check(CLI::IsMember({"none", "lz4"}))->capture_default_str();
  app.add_option("--probe-dp", o.probe_columns.pressure_difference,
                 "probes.csv column: pressure difference across the valve [Pa]")->capture_default_str();
  app.add_option("--probe-flow", o.probe_columns.flow, "probes.csv column: flow rate [m^3/s]")
      ->capture_default_str();
  app.add_option("--probe-area", o.probe_columns.orifice_area,
                 "probes.csv column: orifice (open) area [m^2]")->capture_default_str();
  app.add_option("--open-fraction", o.probe_columns.open_fraction,
                 "the valve counts as open above this fraction of the way from its smallest orifice area to its largest")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--snapshot", snapshot, "fluid snapshot (.vti) for the velocity picture "
                 "(default: the .vti in RESULTS_DIR nearest the chosen frame's step)");
  app.add_option("--slice-normal", slice_normal, "normal of the picture's grid plane: x, y or z")
      ->check(CLI::IsMember({"x", "y", "z"}))->capture_default_str();
  app.add_option("--slice-at", o.slice_at, "coordinate of that plane [m] (default: through the tube axis of the "
                 "run's flow block, else the valve's centroid)");
  app.add_option("--python", o.python, "Python with numpy and matplotlib")->capture_default_str();
  app.add_option("--plot-script", plot_script, "ibplot.py (default: next to ibpost, else the source tree)");
  app.add_flag("--verbose,-v", verbose, "more log output");
  app.add_flag("--quiet,-q", quiet, "warnings and errors only");

  try {
    app.parse(argc, argv);
    if (results.empty() == positions.empty())
      throw CLI::ValidationError("give either RESULTS_DIR or --positions FILE (not both)");
    if (!parse_frames(frames, o))
      throw CLI::ValidationError("--frames", fmt::format("expected all, last or times like 0.1,0.2, got \"{}\"", frames));
    if (!positions.empty() && frames != "last")
      throw CLI::ValidationError("--frames applies to RESULTS_DIR, not to --positions");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  use_huge_pages_for_large_network(network, argv);
  ibvalve::use_console_logger();
  spdlog::set_level(quiet ? spdlog::level::warn : verbose ? spdlog::level::debug : spdlog::level::info);

  o.network = network;
  if (!results.empty()) o.results = fs::path(results);
  if (!positions.empty()) o.positions = fs::path(positions);
  if (!output.empty())
    o.output = output;
  else if (o.results)
    o.output = *o.results / "post";
  else
    o.output = o.positions->parent_path() / (o.positions->stem().string() + "_post");
  if (structure_opt->count() > 0) o.structure = structure;
  if (!export_network.empty()) o.export_network = fs::path(export_network);
  if (!snapshot.empty()) o.snapshot = fs::path(snapshot);
  o.vtk = !no_vtk;
  o.csv = !no_csv;
  o.summary = !no_summary;
  o.plots = !no_plots;
  o.compression = compression == "lz4" ? fg::VtkCompression::lz4 : fg::VtkCompression::none;
  o.slice_normal = slice_normal[0] - 'x';
  o.plot_script = plot_script.empty() ? find_plot_script() : fs::path(plot_script);
  o.generator = fmt::format("ibpost {} ({})", ibvalve::version, ibvalve::git_revision);

  try {
    const fg::PostReport r = fg::run_post(o);
    spdlog::info("{} frame(s) chosen, {} computed; {} file(s) in {}", r.frames, r.computed, r.written.size(),
                 o.output.string());
    return 0;
  } catch (const fg::InputError& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
