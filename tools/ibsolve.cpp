// ibsolve: fibre networks in a viscous incompressible fluid, the immersed boundary method
// of Sections 2.1 and 2.5 of the paper (docs/scene-format.md, docs/results-format.md).
//
//   ibsolve SCENE.json [--output DIR] [--resume DIR] [--threads N] [--quiet]
//
// Exit codes: 0 success, 1 bad input or a run that blew up, 2 bad command line, 128 + the
// signal's number when SIGINT or SIGTERM stopped the run (130, 143: its last step is then
// checkpointed, so --resume goes on from it).

#include "console_log.hpp"
#include "network/input_error.hpp"
#include "run/run_simulation.hpp"
#include "scene/scene.hpp"

#include <ibvalve/version.hpp>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

namespace fs = std::filesystem;

namespace {

// The signal that asked the run to stop (0: none). A signal handler can reach only state with
// static storage, so this flag is the one file-level variable: the handler writes it, the run
// reads it through RunOptions::stop_requested after every step.
volatile std::sig_atomic_t stop_signal = 0;

void request_stop(int sig) {
  stop_signal = sig;
  std::signal(sig, SIG_DFL);  // a second one ends the process at once
}

// FFTW wisdom shared by all runs of this user: plans are measured once per grid size.
std::string default_wisdom_path() {
  const char* cache = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  fs::path dir;
  if (cache && *cache) dir = fs::path(cache) / "ibvalve";
  else if (home && *home) dir = fs::path(home) / ".cache" / "ibvalve";
  else return "";
  std::error_code ec;
  fs::create_directories(dir, ec);
  return ec ? "" : (dir / "fftw-wisdom").string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ibsolve: elastic fibre networks in a viscous incompressible fluid on a periodic "
               "grid (immersed boundary method), or their static equilibrium (mode \"static\": the "
               "structure alone; mode \"static-ib\": in fluid at rest, run until it settles)"};
  app.set_version_flag("--version", fmt::format("ibsolve {} ({})", ibvalve::version, ibvalve::git_revision));
  app.failure_message(CLI::FailureMessage::help);

  std::string scene_file, output, resume, wisdom = "default", planning = "measure";
  ib::RunOptions opt;
  std::int64_t stop_after = -1;
  app.add_option("SCENE", scene_file, "scene file (JSON, docs/scene-format.md)")->required();
  app.add_option("--output,-o", output,
                 "results folder (default: <scene stem>.results next to the scene, or DIR of --resume)");
  app.add_option("--resume", resume,
                 "continue the run in this results folder from its checkpoint.bin (bit-identical "
                 "to an uninterrupted run with the same scene, threads and FFT plans)");
  app.add_option("--threads,-t", opt.threads, "worker threads")->check(CLI::Range(1, 1024))->capture_default_str();
  app.add_option("--fft-planning", planning, "FFTW planning effort: estimate, measure or patient")
      ->check(CLI::IsMember({"estimate", "measure", "patient"}))->capture_default_str();
  app.add_option("--wisdom", wisdom,
                 "FFTW wisdom file (\"default\": $XDG_CACHE_HOME/ibvalve/fftw-wisdom, \"none\": no file)")
      ->capture_default_str();
  app.add_option("--stop-after", stop_after,
                 "stop after this step as if interrupted (continue later with --resume)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet,-q", opt.quiet, "warnings and errors only, no progress line");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  ibvalve::use_console_logger();
  spdlog::set_level(opt.quiet ? spdlog::level::warn : spdlog::level::info);
  spdlog::set_pattern("%v");

  const std::map<std::string, ib::FftPlanning> plannings = {
      {"estimate", ib::FftPlanning::estimate}, {"measure", ib::FftPlanning::measure},
      {"patient", ib::FftPlanning::patient}};
  opt.fft_planning = plannings.at(planning);
  opt.wisdom_path = wisdom == "default" ? default_wisdom_path() : wisdom == "none" ? "" : wisdom;
  opt.stop_after_step = stop_after;
  opt.stop_requested = [] { return stop_signal != 0; };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  try {
    const ib::Scene scene = ib::read_scene(scene_file);
    if (!resume.empty()) {
      opt.resume_dir = fs::path(resume);
      if (!fs::is_regular_file(*opt.resume_dir / "checkpoint.bin"))
        throw fg::InputError(fmt::format("--resume {}: no checkpoint.bin in that folder", resume));
    }
    const fs::path scene_path(scene_file);
    opt.output_dir = !output.empty() ? fs::path(output)
                     : opt.resume_dir ? *opt.resume_dir
                                      : scene_path.parent_path() / (scene_path.stem().string() + ".results");
    spdlog::info("ibsolve {}: {} -> {}", ibvalve::version, scene_file, opt.output_dir.string());
    const auto summary = ib::run_simulation(scene, opt);
    if (!summary.ok) {
      spdlog::error("{}", summary.failure);
      return 1;
    }
    if (summary.interrupted && stop_signal != 0) {
      spdlog::warn("ibsolve: stopped by signal {} after step {} (t = {:.6g} s), checkpointed in {}: continue with "
                   "--resume {}", static_cast<int>(stop_signal), summary.steps, summary.time,
                   (opt.output_dir / "checkpoint.bin").string(), opt.output_dir.string());
      return 128 + stop_signal;
    }
    spdlog::info("done: {} steps, t = {:.6g} s, {:.1f} s wall", summary.steps, summary.time, summary.wall_seconds);
    return 0;
  } catch (const fg::InputError& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("ibsolve failed: {}", e.what());
    return 1;
  }
}
