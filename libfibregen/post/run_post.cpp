#include "post/run_post.hpp"

#include "network/atomic_file.hpp"
#include "network/frame_io.hpp"
#include "network/input_error.hpp"
#include "network/network_io.hpp"
#include "network/run_structures.hpp"
#include "post/elements_csv.hpp"
#include "post/frame_summary.hpp"
#include "post/plot_data.hpp"
#include "post/pvd_series.hpp"
#include "post/staged_output.hpp"
#include "post/summary_json.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;

namespace fg {
namespace {

// Where the network's points sit in the frames (run.json's entry for it: columns first ..
// first + count - 1, and the placement, identity without a run.json or in one written before
// 2026-12-20), in frames that hold `total` points (several structures are concatenated).
struct PointRange : RunStructure {
  Index total = 0;
};

PointRange point_range(const PostOptions& o, const Network& net) {
  PointRange r;
  r.count = r.total = net.num_points();
  if (!o.results || !fs::is_regular_file(*o.results / "run.json")) {
    if (o.structure && *o.structure != 0)
      throw InputError(fmt::format("--structure {}: {} has no run.json listing structures",
                                   *o.structure, o.results ? o.results->string() : std::string("--positions")));
    return r;
  }
  const fs::path file = *o.results / "run.json";
  const RunStructures run = read_run_structures(file);
  const auto& list = run.list;
  int chosen = -1;
  if (o.structure) {
    chosen = *o.structure;
    if (chosen < 0 || chosen >= static_cast<int>(list.size()))
      throw InputError(fmt::format("--structure {}: {} lists {} structures", chosen, file.string(), list.size()));
  } else {
    std::error_code ec;
    for (int pass = 0; pass < 2 && chosen < 0; ++pass)  // the same file, then the same name
      for (std::size_t i = 0; i < list.size(); ++i) {
        const fs::path& p = list[i].network;
        const bool same = pass == 0 ? fs::equivalent(p, o.network, ec) : p.filename() == o.network.filename();
        if (same && chosen < 0) chosen = static_cast<int>(i);
      }
    if (chosen < 0 && list.size() == 1) chosen = 0;
    if (chosen < 0)
      throw InputError(fmt::format("{}: none of its {} structures is {}; choose one with --structure",
                                   file.string(), list.size(), o.network.string()));
  }
  static_cast<RunStructure&>(r) = list[static_cast<std::size_t>(chosen)];
  r.total = run.total_points;
  if (r.count != net.num_points())
    throw InputError(fmt::format("{}: structures[{}] has {} points from {} (of {}), but the network {} has {}",
                                 file.string(), chosen, r.count, r.first, r.total, o.network.string(),
                                 net.num_points()));
  return r;
}

// One frame to process: a frame file of the results, or the positions file.
struct FrameSource {
  fs::path file;
  double time = 0.0;
  std::int64_t step = 0;
};

std::vector<FrameInfo> all_frames(const PostOptions& o, const Network& net, const PointRange& range) {
  const auto frames = list_frames(*o.results);
  if (frames.empty())
    throw InputError(fmt::format("{}: no frame files (frames/frame_<step>.bin)", o.results->string()));
  for (const FrameInfo& f : frames)
    if (f.num_points != static_cast<std::uint64_t>(range.total))
      throw InputError(range.total == net.num_points()
                           ? fmt::format("{}: {} points, but the network {} has {}", f.path.string(),
                                         f.num_points, o.network.string(), net.num_points())
                           : fmt::format("{}: {} points, but run.json says the frames hold {}",
                                         f.path.string(), f.num_points, range.total));
  return frames;
}

std::vector<FrameSource> select_frames(const PostOptions& o, const std::vector<FrameInfo>& frames) {
  if (o.positions) return {{*o.positions, 0.0, 0}};
  std::vector<FrameInfo> chosen;
  switch (o.frames) {
    case FrameSelection::all: chosen = frames; break;
    case FrameSelection::last: chosen = {frames.back()}; break;
    case FrameSelection::times: {
      // Nearest frame; a time outside the run (by more than half the mean spacing) is an error.
      const double t0 = frames.front().time, t1 = frames.back().time;
      const double slack = frames.size() > 1 ? (t1 - t0) / (frames.size() - 1) / 2
                                             : 1e-12 * std::max(1.0, std::abs(t0));
      for (double t : o.times) {
        if (t < t0 - slack || t > t1 + slack)
          throw InputError(fmt::format("--frames: time {} s is outside the run's frames [{}, {}] s",
                                       t, t0, t1));
        const auto best = std::min_element(frames.begin(), frames.end(), [t](auto& a, auto& b) {
          return std::abs(a.time - t) < std::abs(b.time - t);
        });
        if (chosen.empty() || chosen.back().step != best->step) chosen.push_back(*best);
      }
      std::sort(chosen.begin(), chosen.end(), [](auto& a, auto& b) { return a.step < b.step; });
      chosen.erase(std::unique(chosen.begin(), chosen.end(),
                               [](auto& a, auto& b) { return a.step == b.step; }),
                   chosen.end());
      break;
    }
  }
  std::vector<FrameSource> out;
  for (const FrameInfo& f : chosen) out.push_back({f.path, f.time, f.step});
  return out;
}

Eigen::Matrix3Xd load_positions(const PostOptions& o, const FrameSource& src, const Network& net,
                                const PointRange& range) {
  Eigen::Matrix3Xd X;
  if (o.positions) {
    X = read_network(src.file).points;
  } else {
    X = read_frame(src.file).points;
    if (X.cols() == range.total && range.count != range.total)
      X = Eigen::Matrix3Xd(X.middleCols(range.first, range.count));
  }
  if (X.cols() != net.num_points())
    throw InputError(fmt::format("{}: {} points, but the network {} has {}", src.file.string(),
                                 X.cols(), o.network.string(), net.num_points()));
  if (!X.allFinite())
    throw InputError(fmt::format("{}: positions hold a NaN or infinity", src.file.string()));
  return X;
}

// The default plane of the fluid picture: through the tube axis (Fig. 15) when run.json's
// scene has a flow block whose axis lies in planes of the chosen normal, else through the
// valve's centroid at the chosen frame (X: the frame's points, where the valve sits in the
// fluid grid; the network's own points may be placed elsewhere by the scene's transform).
double default_slice_at(const PostOptions& o, const Eigen::Matrix3Xd& X) {
  const double centroid = X.cols() > 0 ? X.row(o.slice_normal).mean() : 0.0;
  if (!o.results) return centroid;
  const fs::path file = *o.results / "run.json";
  if (!fs::is_regular_file(file)) return centroid;
  try {  // run.json was read and checked before; a scene without a usable flow block is no error
    const auto j = nlohmann::json::parse(std::ifstream(file));
    const auto& flow = j.at("scene").at("flow");
    const auto axis = flow.at("axis").get<std::vector<double>>();
    const auto centre = flow.at("centre").get<std::vector<double>>();
    if (axis.size() != 3 || centre.size() != 2) return centroid;
    const int a = static_cast<int>(std::max_element(axis.begin(), axis.end(),
                                                    [](double p, double q) { return std::abs(p) < std::abs(q); }) -
                                   axis.begin());
    if (a == o.slice_normal) return centroid;  // a plane across the tube: keep the valve's
    // centre holds the other two coordinates in increasing axis order (docs/scene-format.md).
    const int other = o.slice_normal < a ? o.slice_normal : o.slice_normal - 1;
    spdlog::debug("fluid picture: plane through the tube axis, {} = {}", "xyz"[o.slice_normal], centre[other]);
    return centre[other];
  } catch (const nlohmann::json::exception&) {
    return centroid;
  }
}

// The trailing number of a file name ("fluid_000000120.vti" -> 120), or -1.
std::int64_t trailing_number(const fs::path& p) {
  const std::string s = p.stem().string();
  std::size_t end = s.size(), begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(s[begin - 1]))) --begin;
  return begin == end ? -1 : std::stoll(s.substr(begin, std::min<std::size_t>(end - begin, 18)));
}

// The fluid snapshot for the chosen frame: the one whose step is nearest.
std::optional<fs::path> find_snapshot(const fs::path& results, std::int64_t step) {
  std::vector<fs::path> found;
  for (auto it = fs::recursive_directory_iterator(results); it != fs::recursive_directory_iterator(); ++it) {
    if (it.depth() > 2) it.disable_recursion_pending();
    if (it->is_regular_file() && it->path().extension() == ".vti") found.push_back(it->path());
  }
  if (found.empty()) return std::nullopt;
  std::sort(found.begin(), found.end());
  return *std::min_element(found.begin(), found.end(), [step](auto& a, auto& b) {
    return std::abs(trailing_number(a) - step) < std::abs(trailing_number(b) - step);
  });
}

std::string shell_quote(const std::string& s) {
  std::string q(1, '\'');
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

bool python_has_matplotlib(const std::string& python) {
  const auto cmd = fmt::format("{} -c 'import numpy, matplotlib' >/dev/null 2>&1", shell_quote(python));
  return std::system(cmd.c_str()) == 0;
}

// Runs ibplot.py once for all the pictures (`batch`: one line of JSON arguments each): a
// Python start-up with the matplotlib imports costs about 1 s here, more than a picture.
// A failed plot is a warning, not an error (the numbers are written already).
void run_plots(const PostOptions& o, const std::vector<std::vector<std::string>>& jobs, const fs::path& jobs_file,
               PostReport& report) {
  if (jobs.empty()) return;
  {
    std::ofstream f(jobs_file);
    for (const auto& args : jobs) {
      f << nlohmann::json(args).dump() << '\n';
      spdlog::debug("plot: {}", nlohmann::json(args).dump());
    }
    if (!f) throw std::runtime_error(fmt::format("{}: cannot write the plot jobs", jobs_file.string()));
  }
  const std::string cmd = fmt::format("{} {} batch {}", shell_quote(o.python), shell_quote(o.plot_script.string()),
                                      shell_quote(jobs_file.string()));
  spdlog::debug("plots: {}", cmd);
  if (std::system(cmd.c_str()) != 0)
    report.warnings.push_back(fmt::format("plot failed: {} (jobs: {})", cmd, nlohmann::json(jobs).dump()));
}

struct PlotInputs {
  const std::vector<QuadNodes>* nodes = nullptr;
  const ElementFields* fields = nullptr;
  double time = 0.0;
  std::optional<fs::path> probes, snapshot;
  double slice_at = NAN;  // the picture's plane coordinate [m]
};

void make_plots(const PostOptions& o, const PlotInputs& in, const fs::path& dir, PostReport& report) {
  if (!python_has_matplotlib(o.python)) {
    report.warnings.push_back(fmt::format(
        "{} lacks numpy or matplotlib (Debian: python3-numpy, python3-matplotlib; "
        "scripts/install-deps.sh installs them): plots skipped",
        o.python));
    return;
  }
  if (o.plot_script.empty() || !fs::is_regular_file(o.plot_script)) {
    report.warnings.push_back(fmt::format("plot script ibplot.py not found (\"{}\"): plots skipped",
                                          o.plot_script.string()));
    return;
  }
  const fs::path data = dir / ".plotdata", plots = dir / "plots";
  fs::create_directories(data);
  fs::create_directories(plots);

  const ElementFields& f = *in.fields;
  const std::size_t n = f.size();
  write_npy(data / "quads.npy", n ? f.nodes[0][0].data() : nullptr, {n, 4, 3});
  write_npy(data / "principal_green_strain.npy", f.principal_green_strain.data(), {n});
  std::vector<double> fibre(n);
  for (std::size_t k = 0; k < n; ++k) fibre[k] = std::max(f.fibre_strain[0][k], f.fibre_strain[1][k]);
  write_npy(data / "fibre_strain.npy", fibre.data(), {n});
  const std::string t = fmt::format("{:.6g}", in.time);
  std::vector<std::vector<std::string>> jobs;
  jobs.push_back({"valve", "--quads", (data / "quads.npy").string(), "--values",
               (data / "principal_green_strain.npy").string(), "--label",
               "first principal Green-Lagrange strain", "--time", t, "--out",
               (plots / "valve_principal_green_strain.png").string()});
  jobs.push_back({"valve", "--quads", (data / "quads.npy").string(), "--values",
               (data / "fibre_strain.npy").string(), "--label", "max fibre strain (whole fibre)",
               "--time", t, "--out", (plots / "valve_fibre_strain.png").string()});

  if (in.probes)
    jobs.push_back({"probes", "--csv", in.probes->string(), "--dp", o.probe_columns.pressure_difference,
                    "--flow", o.probe_columns.flow, "--out", (plots / "probes.png").string()});

  if (in.snapshot) {
    const FluidSlice s = read_fluid_slice(*in.snapshot, o.slice_normal, in.slice_at);
    spdlog::info("fluid picture: |u| on the grid plane {} = {:.6g} m of {}", "xyz"[s.normal_axis], s.at,
                 in.snapshot->string());
    write_npy(data / "speed.npy", s.speed.data(), {static_cast<std::size_t>(s.nv), static_cast<std::size_t>(s.nu)});
    const auto trace = plane_trace(*in.nodes, s.normal_axis, s.at);
    write_npy(data / "trace.npy", trace.empty() ? nullptr : trace[0].data(), {trace.size(), 4});
    static constexpr const char* axis = "xyz";
    jobs.push_back({"slice", "--speed", (data / "speed.npy").string(), "--trace",
                 (data / "trace.npy").string(), 
                 fmt::format("--extent={},{},{},{}", s.u0, s.u1, s.v0, s.v1),  // '=': values may start with '-'
 "--axes",
                 fmt::format("{},{}", axis[s.u_axis], axis[s.v_axis]), "--title",
                 fmt::format("|u| on {} = {:.4g} m ({})", axis[s.normal_axis], s.at,
                             in.snapshot->filename().string()),
                 "--out", (plots / "fluid_slice.png").string()});
  }
  run_plots(o, jobs, data / "jobs.txt", report);
  fs::remove_all(data);
}

void list_written(const fs::path& root, PostReport& report) {
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) report.written.push_back(fs::relative(e.path(), root));
  std::sort(report.written.begin(), report.written.end());
}

}  // namespace

PostReport run_post(const PostOptions& o) {
  if (o.results.has_value() == o.positions.has_value())
    throw InputError("give either a results folder or --positions FILE");

  // ---- inputs, all validated before anything is written ----
  const Network net = read_network(o.network);
  PostModel model = build_post_model(net, o.network.string());
  const PointRange range = point_range(o, net);
  const std::vector<FrameInfo> run_frames = o.results ? all_frames(o, net, range) : std::vector<FrameInfo>{};
  const std::vector<FrameSource> frames = select_frames(o, run_frames);
  // Displacements from the run's first frame: the network as ibsolve placed it.
  if (o.results)
    set_displacement_origin(model, load_positions(o, {run_frames.front().path, 0, 0}, net, range));

  std::optional<fs::path> probe_file;
  std::optional<ProbeSeries> probes;
  // Only summary.json (the valve's events) and the pictures use the probes.
  if ((o.summary || o.plots) && o.results && fs::is_regular_file(*o.results / "probes.csv")) {
    probe_file = *o.results / "probes.csv";
    probes = read_probes(*probe_file);
  }
  std::optional<fs::path> snapshot = o.snapshot;
  if (snapshot && !fs::is_regular_file(*snapshot))
    throw InputError(fmt::format("{}: no such fluid snapshot", snapshot->string()));
  if (o.plots && !snapshot && o.results) snapshot = find_snapshot(*o.results, frames.back().step);

  PostReport report;
  const bool any_output = o.vtk || o.csv || o.summary || o.plots;
  std::optional<StagedOutput> out;
  if (any_output) out.emplace(o.output);

  // ---- per frame ----
  std::vector<PvdEntry> surface_series, fibre_series;
  std::vector<FrameSummary> summaries;
  ElementFields last;  // reused from frame to frame; holds the last frame at the end
  SegmentFields segments;
  Eigen::Matrix3Xd last_X;
  VtpSeriesWriter vtp(model, o.compression);
  // Each stage runs only for the outputs asked for: the .vtp series and summary.json need
  // every chosen frame, elements.csv, the pictures and --export-network the last one only;
  // the fibre (segment) fields feed the fibres .vtp and the summary alone.
  const bool every_frame = o.vtk || o.summary;
  const bool need_segments = o.vtk || o.summary;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameSource& src = frames[i];
    if (!every_frame && i + 1 < frames.size()) continue;
    last_X = load_positions(o, src, net, range);
    compute_element_fields(model, last_X, last);
    ++report.computed;
    if (need_segments) compute_segment_fields(model, last_X, segments);
    if (o.summary) summaries.push_back(summarise_frame(model, last, segments, last_X, src.time, src.step));
    if (o.vtk) {
      const auto surface = fs::path("surface") / fmt::format("surface_{:09d}.vtp", src.step);
      const auto fibres = fs::path("fibres") / fmt::format("fibres_{:09d}.vtp", src.step);
      fs::create_directories(out->dir() / "surface");
      fs::create_directories(out->dir() / "fibres");
      vtp.write_surface(out->dir() / surface, last);
      vtp.write_fibres(out->dir() / fibres, last_X, segments);
      surface_series.push_back({src.time, surface.generic_string()});
      fibre_series.push_back({src.time, fibres.generic_string()});
    }
    spdlog::info("frame step {} t = {:.6g} s: {} elements", src.step, src.time, last.size());
  }
  report.frames = frames.size();

  // ---- the chosen (last) frame and the series ----
  if (o.vtk) {
    write_pvd(out->dir() / "surface.pvd", surface_series);
    write_pvd(out->dir() / "fibres.pvd", fibre_series);
  }
  if (o.csv) write_elements_csv(out->dir() / "elements.csv", model, last);
  if (o.summary) {
    SummaryInput s;
    s.generator = o.generator;
    s.network_file = o.network.string();
    s.source = (o.results ? *o.results : *o.positions).string();
    s.chosen = summaries.back();
    s.frames = summaries;
    if (probes) {
      s.probe_file = probe_file->string();
      s.valve = valve_events(*probes, o.probe_columns);
      s.probe_names = probes->names;
    }
    write_file_atomically(out->dir() / "summary.json", summary_json_text(s));
  }
  if (o.plots) {
    PlotInputs in;
    in.nodes = &last.nodes;
    in.fields = &last;
    in.time = frames.back().time;
    // A run without probes (a static solve) writes a header only: nothing to plot.
    if (probes && !probes->time.empty()) in.probes = probe_file;
    in.snapshot = snapshot;
    in.slice_at = std::isfinite(o.slice_at) ? o.slice_at : default_slice_at(o, last_X);
    make_plots(o, in, out->dir(), report);
  }
  if (o.export_network) {
    // In the network's own coordinates, like its tether anchors: the export can replace the
    // network in the same scene (same translate and rotate) as a deformed start.
    Network moved = net;
    moved.points = range.rotation.transpose() * (last_X.colwise() - range.translate);
    if (o.results && !range.placement_known)
      report.warnings.push_back(fmt::format(
          "--export-network: {} does not record the structures' placement (a run before 2026-12-20); the "
          "points are written as in the frames, which differs from the network's coordinates if the scene "
          "translated or rotated it", (*o.results / "run.json").string()));
    write_network(*o.export_network, moved);
  }
  if (out) {
    list_written(out->dir(), report);
    out->commit();
  }
  for (const auto& w : report.warnings) spdlog::warn("{}", w);
  return report;
}

}  // namespace fg
