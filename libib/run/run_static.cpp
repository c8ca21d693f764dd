#include "run/run_static.hpp"

#include "output/results_folder.hpp"
#include "run/run_json.hpp"
#include "run/scene_setup.hpp"
#include "run/start_from.hpp"
#include "statics/static_solver.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>

namespace ib {

RunSummary run_static(const Scene& scene, const RunOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const SceneSetup setup = setup_scene(scene);

  // The load path: the ramps rise to their final values at the longest ramp time.
  double t_end = 0.0;
  for (const auto& l : scene.loads) t_end = std::max(t_end, l.start + l.ramp);
  if (t_end == 0.0) {
    t_end = 1.0;
    if (!scene.loads.empty())
      spdlog::warn("{}: no load has a ramp, so the full load is applied in one step (give "
                   "\"ramp\" > 0 for load stepping)", scene.file.string());
  }
  StaticOptions so;
  so.t_end = t_end;
  so.tolerance = scene.statics.tolerance;
  so.max_newton_iterations = scene.statics.max_iterations;
  so.first_step = scene.statics.first_step;
  so.max_step = std::max(scene.statics.max_step, so.first_step);
  so.dynamic_relaxation = scene.statics.dynamic_relaxation;
  so.method = scene.statics.method == StaticSpec::Method::ptc ? StaticMethod::ptc : StaticMethod::newton;
  so.max_ptc_iterations = scene.statics.ptc_iterations;
  so.loaded_start = scene.statics.loaded_start;

  // Frame 0 is the structures as given; a start carried over from an earlier run
  // (static.start_from) is only where the solve begins. Made before the results folder, so
  // that a bad start_from leaves no output.
  Eigen::Matrix3Xd start = setup.X;
  if (!scene.statics.start_from.empty()) {
    std::vector<const fg::Network*> nets;
    for (const auto& p : setup.structures) nets.push_back(&p.net);
    start = start_from_results(scene.file, scene.statics.start_from, nets, setup.X);
    if (!opt.quiet)
      spdlog::info("start carried over from {} (largest displacement {:.4g} mm)", scene.statics.start_from.string(),
                   1e3 * (start - setup.X).colwise().norm().maxCoeff());
  }
  ResultsFolder folder(opt.output_dir, {});
  folder.write_frame(fg::Frame{0.0, 0, setup.X});
  // The pseudo-time steps of the ptc method, one row each as tried (docs/results-format.md),
  // and on the console a line every few seconds: a fine mesh takes minutes and ~10^3 steps.
  std::ofstream ptc_log;
  auto last_line = std::chrono::steady_clock::now();
  if (so.method == StaticMethod::ptc) {
    ptc_log.open(folder.dir() / "ptc.csv", std::ios::trunc);
    if (!ptc_log)
      throw std::runtime_error(fmt::format("{}: cannot write", (folder.dir() / "ptc.csv").string()));
    ptc_log << "attempt,accepted,dtau,residual,longest_move,fastest_point,move_limit,krylov_iterations,lu,outcome\n";
    so.on_ptc_step = [&](const PtcStep& s) {
      ptc_log << fmt::format("{},{},{:.6e},{:.6e},{:.6e},{},{:.6e},{},{},{}\n", s.attempt, s.accepted, s.dtau,
                             s.residual, s.longest_move, s.fastest_point, s.move_limit, s.krylov_iterations, s.lu ? 1 : 0,
                             to_string(s.outcome))
              << std::flush;
      const auto now = std::chrono::steady_clock::now();
      if (!opt.quiet && now - last_line > std::chrono::seconds(5)) {
        last_line = now;
        spdlog::info("pseudo-transient step {} ({} tried): ||F|| = {:.3e} N, dtau = {:.3g}", s.accepted,
                     s.attempt, s.residual, s.dtau);
      }
    };
  }
  const StaticResult r = solve_static(setup.forces, start, so);
  // Step 1 is the equilibrium (or the last converged state): ibpost's "last" frame.
  folder.write_frame(fg::Frame{r.load_factor * t_end, 1, r.X});

  RunSummary summary;
  summary.steps = 1;
  summary.time = r.load_factor * t_end;
  summary.iterations = r.iterations;
  summary.residual = r.residual;
  summary.ok = r.converged;
  if (!r.converged && so.loaded_start && !r.log.empty())  // the ptc solve from the given positions
    summary.failure = fmt::format("{}: the pseudo-transient solve from the loaded start (static.start) did not "
                                  "converge at the full load: residual {:.3e} N after {} pseudo-time steps; "
                                  "frame 1 holds the start",
                                  scene.file.string(), r.log.back().residual, r.log.back().iterations);
  else if (!r.converged)
    summary.failure = fmt::format("{}: the static solver stopped at {:.4g} % of the load with "
                                  "residual {:.3e} N after {} Newton and {} relaxation iterations; "
                                  "frame 1 holds the last converged state",
                                  scene.file.string(), 100.0 * r.load_factor, r.residual,
                                  r.iterations, r.relaxation_iterations);
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  RunTimes times;
  times.total = summary.wall_seconds;
  times.loop = summary.wall_seconds;
  auto j = run_json(RunInfo{&scene, &setup, opt.threads, std::nullopt},
                    r.converged ? "completed" : "failed", summary, times, PhaseTimes{});
  j.erase("timings");
  j["timings"] = {{"total", times.total}};
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : r.log)
    steps.push_back({{"t", s.t}, {"step", s.step}, {"iterations", s.iterations},
                     {"residual", s.residual}, {"converged", s.converged}, {"method", s.method}});
  j["static"] = {{"converged", r.converged},
                 {"load_factor", r.load_factor},
                 {"load_time", t_end},
                 {"iterations", r.iterations},
                 {"relaxation_iterations", r.relaxation_iterations},
                 {"residual", r.residual},
                 {"force_scale", r.force_scale},
                 {"load_steps", steps}};
  folder.write_run_json(j);
  if (!opt.quiet)
    spdlog::info("static equilibrium: {} at {:.4g} % of the load, {} Newton iterations, residual {:.3e} N",
                 r.converged ? "converged" : "NOT converged", 100.0 * r.load_factor, r.iterations,
                 r.residual);
  return summary;
}

}  // namespace ib
