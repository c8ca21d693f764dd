// fibregen: a quad surface mesh (gmsh .msh/.geo, STEP/IGES, or any assimp surface format)
// and a config (materials, chords, tethers, unit) to an IB fibre network file (Eq. 6 of the
// paper). docs/fibregen.md documents the command, the config and the checks.
//
//   fibregen MESH --config CONFIG.json --output NETWORK.json|.cbor
//            [--grid-spacing H] [--ibamr PREFIX] [--vtk FILE.vtp] [--quiet]
//
// Exit codes: 0 done; 1 bad input (nothing written); 2 bad command line.
#include "construct/build_network.hpp"
#include "construct/fibregen_config.hpp"
#include "checks/gap_check.hpp"
#include "checks/mesh_checks.hpp"
#include "checks/network_summary.hpp"
#include "export/ibamr_export.hpp"
#include "export/vtk_export.hpp"
#include "mesh/read_mesh.hpp"
#include "network/atomic_file.hpp"
#include "network/input_error.hpp"
#include "network/network_io.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <ibvalve/version.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace {

// Seconds since the previous call: each stage reports its own time.
class StageTimer {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

struct Options {
  std::filesystem::path mesh, config, output, ibamr, vtk;
  double grid_spacing = 0.0;  // [m]
  bool quiet = false;
};

// A 1e6-quad mesh makes ~0.5 GB of arrays, first touched page by page; on this kind of VM a
// 4 KiB page fault is expensive, and they were half of fibregen's CPU time (2.6 s of 5.0 s;
// docs/benchmarks.md). glibc backs large malloc blocks with transparent huge pages when its
// hugetlb tunable is set, which it reads only at start-up: for a large mesh, re-run once
// with it set. Small meshes skip this (the extra start-up would cost more than it saves).
//
// The re-run gets argv unchanged (argv[0] included) and the environment plus two variables.
// The marker alone stops a second exec, even where the loader drops GLIBC_TUNABLES from the
// environment (set-user-ID programs), so this never loops. A user's own GLIBC_TUNABLES is left
// alone (no re-run). If the exec fails (no /proc), fibregen carries on as it is, silently,
// with the environment as it was.
constexpr const char* huge_pages_marker = "FIBREGEN_HUGE_PAGES_RERUN";
constexpr const char* huge_pages_tunable = "glibc.malloc.hugetlb=1";

void use_huge_pages_for_large_mesh(const std::filesystem::path& mesh, char** argv) {
  if (std::getenv(huge_pages_marker) != nullptr || std::getenv("GLIBC_TUNABLES") != nullptr) return;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(mesh, ec);
  if (ec || size < (std::uintmax_t{32} << 20)) return;
  ::setenv("GLIBC_TUNABLES", huge_pages_tunable, 1);
  ::setenv(huge_pages_marker, "1", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure
  ::unsetenv("GLIBC_TUNABLES");
  ::unsetenv(huge_pages_marker);
}

// True in the re-run that use_huge_pages_for_large_mesh started (for the log).
bool rerun_with_huge_pages() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return std::getenv(huge_pages_marker) != nullptr && tunables != nullptr && std::string_view(tunables) == huge_pages_tunable;
}

void log_all(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) spdlog::warn("{}", w);
}

void run(const Options& o) {
  StageTimer timer;
  if (rerun_with_huge_pages()) spdlog::info("large mesh: running with GLIBC_TUNABLES={}", huge_pages_tunable);
  const fg::FibregenConfig config = fg::read_fibregen_config(o.config);
  // All outputs appear together or not at all: each is written to a temporary beside it, and
  // all are renamed at the end, when every one was written (a failing --vtk leaves no network).
  // Adding them now checks their directories before the work.
  fg::AtomicFileGroup outputs;
  const std::filesystem::path network_file = outputs.add(o.output);
  const std::filesystem::path ibamr_prefix = o.ibamr.empty() ? o.ibamr : outputs.add_prefix(o.ibamr, fg::ibamr_suffixes);
  const std::filesystem::path vtk_file = o.vtk.empty() ? o.vtk : outputs.add(o.vtk);
  std::vector<std::string> warnings;
  const fg::MeshImportOptions import{fg::metres_per_unit(config.unit), config.mesh_size};
  // Warnings explain later errors too (a merge before a degenerate element): print them either way.
  struct PrintWarnings {
    std::vector<std::string>& w;
    ~PrintWarnings() { log_all(w); }
  } print_warnings{warnings};
  fg::QuadMesh mesh = fg::read_mesh(o.mesh, import, warnings);
  spdlog::info("{}: {} nodes, {} quads, {} surfaces, {} curves, {} point groups (read in {:.2f} s)", o.mesh.string(),
               mesh.num_nodes(), mesh.num_quads(), mesh.surface_names.size(), mesh.curves.size(), mesh.points.size(),
               timer.lap());
  fg::check_and_repair_mesh(mesh, o.mesh.string(), warnings);
  const double check_s = timer.lap();
  fg::Network network = fg::build_network(mesh, config, warnings);
  const double build_s = timer.lap();
  network.source = fg::make_network_source(o.mesh, config);
  const double hash_s = timer.lap();
  fg::validate_network(network, o.output.string());
  spdlog::info("mesh checks {:.2f} s, network built in {:.2f} s, mesh hashed in {:.2f} s, validated in {:.2f} s",
               check_s, build_s, hash_s, timer.lap());
  log_all(warnings);
  warnings.clear();

  if (o.grid_spacing > 0) {
    const std::vector<fg::RegionGap> gaps = fg::region_gaps(network);
    if (gaps.empty()) spdlog::info("gap check: no two regions without a shared point");
    for (const fg::RegionGap& g : gaps) {
      const std::string text = fmt::format("gap between regions '{}' and '{}': {:.4g} m (points {} and {})",
                                           network.regions[static_cast<std::size_t>(g.region_a)].name,
                                           network.regions[static_cast<std::size_t>(g.region_b)].name, g.distance,
                                           g.point_a, g.point_b);
      if (g.distance < 2 * o.grid_spacing)
        spdlog::warn("{} is below 2 h = {:.4g} m: the leaflets may stick together in the fluid", text, 2 * o.grid_spacing);
      else
        spdlog::info("{}", text);
    }
  }

  timer.lap();
  fg::write_network(network_file, network);
  const double write_s = timer.lap();
  if (!o.ibamr.empty()) fg::write_ibamr_structure(ibamr_prefix, network);
  if (!o.vtk.empty()) fg::write_network_vtp(vtk_file, network);
  outputs.commit();
  for (const auto& line : fg::summary_lines(network, fg::summarize_network(network))) spdlog::info("{}", line);
  spdlog::info("wrote {} in {:.2f} s", o.output.string(), write_s);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fibregen: quad surface mesh + config -> immersed-boundary fibre network (Eq. 6)", "fibregen"};
  app.set_version_flag("--version", fmt::format("fibregen {} ({})", ibvalve::version, ibvalve::git_revision));
  Options o;
  app.add_option("mesh", o.mesh, "surface mesh: .msh, .geo, .step/.stp, .iges/.igs, .stl, .obj, .ply, .gltf, ...")
      ->required();
  app.add_option("-c,--config", o.config, "fibregen config (JSON): unit, mesh_size, surfaces, chords, tethers")
      ->required();
  app.add_option("-o,--output", o.output, "network file to write (.json or .cbor)")
      ->required()
      ->check([](const std::string& s) {
        const std::string ext = std::filesystem::path(s).extension().string();
        return ext == ".json" || ext == ".cbor" ? std::string() : "the output must end in .json or .cbor";
      });
  app.add_option("--grid-spacing", o.grid_spacing, "fluid grid spacing h [m]: warn where regions come closer than 2h")
      ->check(CLI::PositiveNumber);
  app.add_option("--ibamr", o.ibamr, "also write IBAMR PREFIX.vertex, .spring, .target");
  app.add_option("--vtk", o.vtk, "also write the network for ParaView (.vtp)")->check([](const std::string& s) {
    return std::filesystem::path(s).extension() == ".vtp" ? std::string() : "the VTK file must end in .vtp";
  });
  app.add_flag("-q,--quiet", o.quiet, "print warnings and errors only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  use_huge_pages_for_large_mesh(o.mesh, argv);
  spdlog::set_default_logger(spdlog::stderr_color_mt("fibregen"));  // stdout stays free
  spdlog::set_pattern("%^%l%$: %v");
  spdlog::set_level(o.quiet ? spdlog::level::warn : spdlog::level::info);
  try {
    run(o);
  } catch (const fg::InputError& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
    return 1;
  }
  return 0;
}
