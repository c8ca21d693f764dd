#include "run/run_simulation.hpp"

#include "flow/flow_forcing.hpp"
#include "integrators/ib_integrator.hpp"
#include "network/input_error.hpp"
#include "output/progress_line.hpp"
#include "output/results_folder.hpp"
#include "output/vti_writer.hpp"
#include "probes/flow_probes.hpp"
#include "run/blowup_guard.hpp"
#include "run/run_json.hpp"
#include "run/run_static.hpp"
#include "run/scene_setup.hpp"
#include "run/state_checkpoint.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

namespace ib {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Grid grid_of(const FluidSpec& f) { return Grid({f.box[0], f.box[1], f.box[2]}, f.grid); }

// u = A sin(kx x) cos(ky y), v = -A (kx/ky) cos(kx x) sin(ky y), w = 0 on the nodes:
// divergence-free in the continuum, and for the discrete central divergence when nx = ny
// (otherwise the first projection removes an O(h^2) remainder).
void set_taylor_green(const Grid& g, double A, VectorField& u) {
  const double kx = 2.0 * std::numbers::pi / g.L[0], ky = 2.0 * std::numbers::pi / g.L[1];
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Eigen::Vector3d x = g.node(i, j, k);
        u[0](i, j, k) = A * std::sin(kx * x[0]) * std::cos(ky * x[1]);
        u[1](i, j, k) = -A * (kx / ky) * std::cos(kx * x[0]) * std::sin(ky * x[1]);
        u[2](i, j, k) = 0.0;
      }
}

std::vector<std::string> probe_columns(const Scene& scene) {
  std::vector<std::string> cols;
  for (const auto& p : scene.probes) {
    if (p.type == ProbeType::pressure) cols.push_back(p.name);
    else
      for (const char* c : {"_u", "_v", "_w"}) cols.push_back(p.name + c);
  }
  for (auto& c : flow_probe_columns(scene.flow_probes)) cols.push_back(std::move(c));
  return cols;
}

// What the checkpoint must match on resume, and the guard's reference energy.
json checkpoint_metadata(const Scene& scene, const Grid& grid, Index num_points, double initial_energy) {
  return {{"grid", grid.n}, {"points", num_points}, {"dt", scene.time.dt},
          {"initial_energy", initial_energy}};
}

// The state's checkpoint, with the flow forcing's integral term where there is one (a resumed
// run must continue with it to be bit-identical).
Checkpoint checkpoint_with(const IbState& state, const std::string& meta, const FlowForcing* forcing) {
  Checkpoint c = checkpoint_of(state, meta);
  if (forcing && !forcing->integral().empty()) c.arrays.emplace_back("flow_integral", forcing->integral());
  return c;
}

class Outputs {
 public:
  Outputs(const Scene& scene, ResultsFolder& folder, IbIntegrator& integ, FlowProbes* flow)
      : scene_(scene), folder_(folder), integ_(integ), flow_(flow) {
    for (const auto& p : scene.probes) {
      auto& at = p.type == ProbeType::pressure ? pressure_at_ : velocity_at_;
      at.conservativeResize(3, at.cols() + 1);
      at.col(at.cols() - 1) = p.at;
    }
  }

  void write(const IbState& s, const GuardSample& g, bool snapshot) {
    folder_.write_frame(fg::Frame{s.t, s.step, s.X});
    const bool need_pressure = pressure_at_.cols() > 0 || (snapshot && scene_.snapshots.pressure) ||
                               (flow_ && flow_->needs_pressure());
    ScalarField p;
    if (need_pressure) p = integ_.pressure(s);  // 4 FFTs: only when something reads it
    if (!scene_.probes.empty() || flow_) {
      const Eigen::VectorXd pv = pressure_at_.cols() > 0 ? integ_.interpolate(p, pressure_at_) : Eigen::VectorXd();
      const Eigen::Matrix3Xd uv = velocity_at_.cols() > 0 ? integ_.interpolate(s.u, velocity_at_) : Eigen::Matrix3Xd();
      std::vector<double> row;
      Eigen::Index ip = 0, iv = 0;
      for (const auto& probe : scene_.probes) {
        if (probe.type == ProbeType::pressure) row.push_back(pv[ip++]);
        else {
          for (int d = 0; d < 3; ++d) row.push_back(uv(d, iv));
          ++iv;
        }
      }
      if (flow_) flow_->append(s.t, &p, s.u, s.X, row);
      folder_.add_probe_row(s.t, row);
    }
    folder_.add_log_row({g.step, g.time, g.max_speed, g.cfl, g.kinetic, g.elastic});
    if (snapshot) write_snapshot(s, p);
  }

 private:
  void write_snapshot(const IbState& s, const ScalarField& p) const {
    const Grid& grid = integ_.grid();
    VtiGrid vg{grid.n, Eigen::Vector3d::Zero(), grid.spacing()};
    std::vector<VtiField> fields;
    if (scene_.snapshots.velocity) {
      VtiField u{"velocity", 3, std::vector<double>(std::size_t(3 * grid.size()))};
      for (Index c = 0; c < grid.size(); ++c)
        for (int d = 0; d < 3; ++d) u.data[std::size_t(3 * c + d)] = s.u[d][c];
      fields.push_back(std::move(u));
    }
    if (scene_.snapshots.pressure)
      fields.push_back({"pressure", 1, std::vector<double>(p.data(), p.data() + p.size())});
    write_vti(folder_.snapshot_path(s.step), vg, fields);
  }

  const Scene& scene_;
  ResultsFolder& folder_;
  IbIntegrator& integ_;
  FlowProbes* flow_ = nullptr;  // the flow probes (issue 7), null without
  Eigen::Matrix3Xd pressure_at_, velocity_at_;
};

GuardSample sample_of(const IbState& s, IbIntegrator& integ, double dt) {
  const Grid& g = integ.grid();
  const double h = std::min({g.h(0), g.h(1), g.h(2)});
  const double speed = integ.max_speed(s);
  return {s.step, s.t, speed, speed * dt / h, integ.kinetic_energy(s), integ.elastic_energy(s)};
}

std::string blowup_message(const GuardSample& g, const std::string& what, const SceneSetup& setup,
                           const Scene& scene, const Grid& grid, const std::string& checkpoint) {
  std::string msg = fmt::format("blow-up at step {}, t = {:.6g} s: {}", g.step, g.time, what);
  const StiffSpring& stiffest = stiffest_spring(setup.springs);
  if (stiffest.stiffness > 0.0) {
    // An IB point moves with about a grid cell of fluid; a spring s on that mass has the
    // period 2 pi sqrt(m / s), which an explicit step must resolve (an estimate only).
    const double h = std::min({grid.h(0), grid.h(1), grid.h(2)});
    const double t_spring = std::sqrt(scene.fluid.density * h * h * h / stiffest.stiffness);
    msg += fmt::format(". The stiffest spring is {} with stiffness {:.4g} N/m; its time scale "
                       "sqrt(rho h^3 / s) = {:.3g} s against dt = {:.3g} s",
                       stiffest.what, stiffest.stiffness, t_spring, scene.time.dt);
    const StableDt e = stable_dt_of(scene, setup);
    if (std::isfinite(e.dt))
      msg += fmt::format("; the stable estimate is {:.3g} s (set by {}; docs/stability.md): try dt <= {:.3g} s "
                         "or \"dt\": \"auto\"", e.dt, e.limiting.what, 0.5 * e.dt);
  }
  msg += checkpoint.empty() ? ". No checkpoint was written."
                            : fmt::format(". The last good checkpoint is {}.", checkpoint);
  return msg;
}

// Mode "static-ib" (the paper's quasi-static analysis, Section 2.5.1): the dynamic run with
// its loads ramped, stopped once the system has come to rest under the full load.
struct SettleCheck {
  bool active = false;
  double load_time = 0.0;       // the longest ramp: every load is final from here on [s]
  StaticIbSpec tol;
  Eigen::Matrix3Xd X_ref;       // the points at the previous output
  bool have_ref = false;
  bool settled = false;
  double max_speed = 0.0;       // max |u| over the nodes at the last check [m/s]
  double max_dx = 0.0;          // max |X - X_ref| over the points at the last check [m]

  // At an output time: the fluid at rest (max |u|) and the points no longer moving (max
  // |dX| over the output interval), both under the final loads.
  bool check(const IbState& s, double speed) {
    max_speed = speed;
    max_dx = !have_ref ? HUGE_VAL : s.X.cols() > 0 ? (s.X - X_ref).colwise().norm().maxCoeff() : 0.0;
    X_ref = s.X;
    have_ref = true;
    settled = s.t >= load_time * (1.0 - 1e-12) && max_speed < tol.velocity_tolerance &&
              max_dx < tol.displacement_tolerance;
    return settled;
  }
};

// The net structural force at the end of a static-ib run: at rest, the fluid exerts no
// force on the points (u = 0 makes the viscous stress vanish and, for an open surface, the
// pressure cannot jump across it), so the force models must balance pointwise up to what
// the kernel cannot see: ||F||_2, and relative to the largest model's ||F_m||_2.
// Held points (structures[i].hold) are left out: their loads go to the ground.
std::pair<double, double> structural_residual(const ForceSum& forces, const Eigen::Matrix3Xd& X, double t,
                                              const std::vector<fg::Index>& held) {
  if (forces.empty() || X.cols() == 0) return {0.0, 0.0};
  const auto free_norm = [&](Eigen::Matrix3Xd F) {
    for (fg::Index p : held) F.col(p).setZero();
    return F.norm();
  };
  const double r = free_norm(total_force(forces, X, t));
  double scale = 0.0;
  for (const auto& m : forces.models()) scale = std::max(scale, free_norm(total_force(*m, X, t)));
  return {r, scale > 0.0 ? r / scale : 0.0};
}

RunSummary run_dynamic(const Scene& scene, const RunOptions& opt) {
  const auto t_start = Clock::now();
  RunTimes times;

  // ---- setup -----------------------------------------------------------------------------
  SceneSetup setup = setup_scene(scene);
  const Grid grid = grid_of(scene.fluid);
  IbParams params;
  params.density = scene.fluid.density;
  params.viscosity = scene.fluid.viscosity;
  params.convection = scene.fluid.convection;
  params.kernel = scene.kernel;
  params.threads = opt.threads;
  params.fft_planning = opt.fft_planning;
  // Held points (structures[i].hold): fixed, and holding the fluid by direct forcing.
  params.fixed_points.assign(setup.held_points.begin(), setup.held_points.end());
  params.direct_forcing = !setup.held_points.empty();
  params.direct_forcing_iterations = scene.hold_iterations;
  params.predictor = scene.predictor;
  params.stiff_springs = setup.stiff;
  // What sets the step (docs/stability.md): said for "auto", warned about above the estimate.
  const StableDt stable = stable_dt_of(scene, setup);
  if (scene.time.dt_auto) {
    if (!opt.quiet)
      spdlog::info("time.dt = \"auto\": dt = {:.4g} s = {:.3g} x the stable estimate {:.4g} s (time.dt_safety = {}), set by {}",
                   scene.time.dt, scene.time.dt / scene.time.dt_estimate, scene.time.dt_estimate,
                   scene.time.dt_safety, scene.time.dt_set_by);
  } else if (scene.time.dt > stable.dt) {
    spdlog::warn("{}: time.dt = {:.4g} s is above the stable estimate {:.4g} s (x {:.3g}) set by {}: {}, "
                 "s = {:.6g} N/m ({}); the run may blow up: use a smaller dt or \"dt\": \"auto\" (docs/stability.md)",
                 scene.file.string(), scene.time.dt, stable.dt, scene.time.dt / stable.dt, stable.label,
                 stable.limiting.what, stable.limiting.stiffness, stable.formula);
  }
  std::vector<const ForceModel*> forces;
  if (!setup.forces.empty()) forces.push_back(&setup.forces);
  IbIntegrator integ(grid, params, forces, opt.wisdom_path);
  // Flow driving in a tube and its probes (scene "flow" block, flow/flow_forcing.hpp).
  std::optional<FlowForcing> forcing;
  if (scene.flow) {
    forcing.emplace(grid, *scene.flow, params.density, scene.time.dt);
    integ.set_body_force(
        [&f = *forcing](double t, const VectorField& u, double scale, VectorField& out) { f.add(t, u, out, scale); });
  }
  std::optional<FlowProbes> flow_probes;
  if (!scene.flow_probes.empty()) {
    std::vector<PlacedNetwork> nets;
    for (const auto& p : setup.structures) nets.push_back({&p.net, p.offset});
    flow_probes.emplace(grid, scene.flow.value_or(FlowSpec{}), scene.flow_probes, nets, setup.X);
  }

  IbState state;
  double initial_energy = 0.0;
  std::optional<std::int64_t> resume_step;
  if (opt.resume_dir) {
    const auto file = *opt.resume_dir / "checkpoint.bin";
    const Checkpoint c = read_checkpoint(file);
    state = state_of(c, grid, setup.X.cols(), file);
    const auto meta = json::parse(c.metadata, nullptr, false);
    if (meta.is_discarded() || !meta.contains("initial_energy"))
      throw fg::InputError(fmt::format("{}: checkpoint metadata is not valid", file.string()));
    initial_energy = meta["initial_energy"].get<double>();
    if (meta.value("grid", grid.n) != grid.n)
      throw fg::InputError(fmt::format("{}: the checkpoint is of a {} grid, the scene has {}",
                                       file.string(), meta["grid"].dump(), json(grid.n).dump()));
    if (meta.value("dt", scene.time.dt) != scene.time.dt)
      spdlog::warn("{}: the checkpoint was written with dt = {} s, the scene has {} s: the "
                   "continuation will not match an uninterrupted run", file.string(),
                   meta["dt"].get<double>(), scene.time.dt);
    if (forcing && !forcing->integral().empty()) {
      // Absent in a checkpoint of a run without integral control: it starts from zero then.
      const auto it = std::find_if(c.arrays.begin(), c.arrays.end(), [](const auto& a) { return a.first == "flow_integral"; });
      if (it != c.arrays.end())
        forcing->restore(c.array("flow_integral", forcing->integral().size(), file));
      else
        spdlog::warn("{}: the checkpoint has no flow_integral (a run without flow.integral_control): the "
                     "integral term starts from zero, so the continuation will not match an uninterrupted run",
                     file.string());
    }
    resume_step = state.step;
  } else {
    state = make_state(grid, setup.X);
    if (scene.initial_velocity.type == InitialVelocity::taylor_green)
      set_taylor_green(grid, scene.initial_velocity.amplitude, state.u);
    initial_energy = integ.kinetic_energy(state) + integ.elastic_energy(state);
  }
  SettleCheck settle;
  if (scene.mode == RunMode::static_ib) {
    settle.active = true;
    settle.tol = scene.static_ib;
    for (const auto& l : scene.loads) settle.load_time = std::max(settle.load_time, l.start + l.ramp);
    // After a resume from a checkpoint between outputs the first interval would be short.
    settle.X_ref = state.X;
    settle.have_ref = !resume_step || *resume_step % scene.time.output_stride == 0;
  }
  const auto columns = probe_columns(scene);
  ResultsFolder folder(opt.output_dir, columns, resume_step, state.t);
  // The opening times at the end cover the whole run, not only its resumed part.
  if (resume_step && flow_probes) flow_probes->restore_series(columns, folder.kept_probe_rows());
  Outputs outputs(scene, folder, integ, flow_probes ? &*flow_probes : nullptr);
  // Loads and flow driving do work on the system: its energy may then grow legitimately.
  BlowupGuard guard(scene.guard, !scene.loads.empty() || scene.flow.has_value(), initial_energy);
  const auto meta = checkpoint_metadata(scene, grid, setup.X.cols(), initial_energy).dump();

  RunInfo info{&scene, &setup, opt.threads, resume_step};
  folder.write_run_json(run_json(info, "running", RunSummary{}, times, integ.timings()));

  const double dt = scene.time.dt;
  const auto& T = scene.time;
  const auto due = [](std::int64_t n, std::int64_t every) { return every > 0 && n % every == 0; };
  const bool log_to_console = !opt.quiet && !stderr_is_terminal();  // else the progress line
  RunSummary summary;
  std::string last_checkpoint;
  ProgressLine progress(opt.progress && !opt.quiet && stderr_is_terminal(), state.step, T.num_steps, T.end);
  // Energies and CFL every few steps (and at every output): a blow-up grows by orders of
  // magnitude per step, so a few steps' delay costs nothing; positions every step.
  const std::int64_t guard_stride = std::clamp<std::int64_t>(scene.guard.window / 2, 1, 5);
  auto t_loop = Clock::now();
  const std::int64_t first_step = state.step;
  // Whatever stops the run from here on (an exception of a step or an output included) ends
  // it as "failed" in run.json with the message, not as a run.json that still says "running".
  try {
    if (!resume_step) {
      const auto g = sample_of(state, integ, dt);
      outputs.write(state, g, due(0, scene.snapshots.stride));
      if (log_to_console) spdlog::info("{}", format_log_row({g.step, g.time, g.max_speed, g.cfl, g.kinetic, g.elastic}));
    }
    times.setup = seconds_since(t_start);

    // ---- loop: step -> guard -> output -> checkpoint ----------------------------------------
    t_loop = Clock::now();
    while (state.step < T.num_steps) {
      integ.step(state, dt);
      if (forcing) forcing->update(state.t, state.u);
      const std::int64_t n = state.step;
      const bool output = due(n, T.output_stride) || n == T.num_steps;
      // A stop request (ibsolve: a signal) ends the run here, with a checkpoint of this step.
      const bool stop = n != T.num_steps && opt.stop_requested && opt.stop_requested();
      const bool checkpoint = (due(n, T.checkpoint_every) && n != T.num_steps) || stop;

      auto t0 = Clock::now();
      std::optional<std::string> bad = guard.check_positions(state.X);
      GuardSample g{n, state.t};
      // A checkpoint is written only of a fully checked state: it must be a good one.
      if (!bad && (output || checkpoint || n % guard_stride == 0)) {
        g = sample_of(state, integ, dt);
        bad = guard.check(g);
      }
      times.guard += seconds_since(t0);
      if (bad) {
        progress.finish();
        summary.ok = false;
        summary.failure = blowup_message(g, *bad, setup, scene, grid, last_checkpoint);
        break;
      }

      t0 = Clock::now();
      if (output) outputs.write(state, g, due(n, scene.snapshots.stride));
      times.output += seconds_since(t0);

      t0 = Clock::now();
      if (checkpoint) {
        write_checkpoint(folder.checkpoint_path(), checkpoint_with(state, meta, forcing ? &*forcing : nullptr));
        last_checkpoint = fmt::format("{} (step {})", folder.checkpoint_path().string(), n);
      }
      times.checkpoint += seconds_since(t0);

      if (output && log_to_console) spdlog::info("{}", format_log_row({g.step, g.time, g.max_speed, g.cfl, g.kinetic, g.elastic}));
      progress.update(n, state.t);
      if (settle.active && output && settle.check(state, g.max_speed)) break;
      if (opt.stop_after_step >= 0 && n >= opt.stop_after_step) break;
      if (stop) break;
    }
  } catch (const std::exception& e) {
    progress.finish();
    summary.ok = false;
    summary.failure = fmt::format("{}: the run stopped at step {} (t = {:.6g} s): {}", scene.file.string(), state.step,
                                  state.t, e.what());
  }
  progress.finish();
  times.loop = seconds_since(t_loop);
  if (flow_probes && !opt.quiet)
    for (const auto& [name, v] : flow_probes->valve_times())
      spdlog::info("{}: opening times [{}] s, closing times [{}] s (threshold {:.4g} m^2: 10 % of the way from the smallest area to the largest)", name,
                   fmt::join(v.opening, ", "), fmt::join(v.closing, ", "), v.threshold);

  // ---- finish ------------------------------------------------------------------------------
  const bool interrupted = summary.ok && state.step < T.num_steps && !settle.settled;
  if (summary.ok && !interrupted) {
    const auto t0 = Clock::now();
    write_checkpoint(folder.checkpoint_path(), checkpoint_with(state, meta, forcing ? &*forcing : nullptr));
    times.checkpoint += seconds_since(t0);
  }
  if (settle.active) {
    std::tie(summary.residual, summary.relative_residual) = structural_residual(setup.forces, state.X, state.t, setup.held_points);
    summary.max_speed = settle.max_speed;
    summary.max_displacement_change = settle.max_dx;
    // Not at rest by time.end: failed, but the checkpoint lets --resume go on with a larger end.
    if (summary.ok && !interrupted && !settle.settled) {
      summary.ok = false;
      summary.failure = fmt::format(
          "{}: static-ib: not at rest by time.end = {:.6g} s: max |u| = {:.3e} m/s (tolerance {:.3e}), "
          "max |dX| over the last output interval = {:.3e} m (tolerance {:.3e}); the last frame and "
          "the checkpoint hold the state reached (--resume with a larger end continues it)",
          scene.file.string(), T.end, settle.max_speed, settle.tol.velocity_tolerance, settle.max_dx,
          settle.tol.displacement_tolerance);
    }
    if (!opt.quiet && !interrupted)
      spdlog::info("static-ib: {} at t = {:.6g} s (loads final from t = {:.6g} s): max |u| = {:.3e} m/s, "
                   "max |dX| per output = {:.3e} m, residual ||F|| = {:.3e} N ({:.3e} of the largest force model)",
                   settle.settled ? "at rest" : "NOT at rest", state.t, settle.load_time, settle.max_speed,
                   settle.max_dx, summary.residual, summary.relative_residual);
  }
  summary.steps = state.step;
  summary.interrupted = interrupted;
  summary.time = state.t;
  summary.wall_seconds = seconds_since(t_start);
  times.total = summary.wall_seconds;
  times.steps = state.step - first_step;
  const char* status = !summary.ok ? "failed" : interrupted ? "interrupted" : "completed";
  json j = run_json(info, status, summary, times, integ.timings());
  if (params.direct_forcing)
    j["hold"] = {{"points", setup.held_points.size()},
                 {"iterations", params.direct_forcing_iterations},
                 {"max_slip", integ.max_fixed_point_speed(state)}};
  if (!params.stiff_springs.empty())
    j["semi_implicit"] = {{"segments", params.stiff_springs.segment_i.size()},
                          {"tethers", params.stiff_springs.tether_point.size()},
                          {"theta", params.stiff_springs.theta}};
  if (settle.active)
    j["static_ib"] = {{"converged", settle.settled},
                      {"time", state.t},
                      {"load_time", settle.load_time},
                      {"max_speed", settle.max_speed},
                      {"max_displacement_change", settle.max_dx},
                      {"velocity_tolerance", settle.tol.velocity_tolerance},
                      {"displacement_tolerance", settle.tol.displacement_tolerance},
                      {"residual", summary.residual},
                      {"relative_residual", summary.relative_residual}};
  folder.write_run_json(j);
  return summary;
}

}  // namespace

RunSummary run_simulation(const Scene& scene, const RunOptions& options) {
  switch (scene.mode) {
    case RunMode::dynamic: return run_dynamic(scene, options);
    case RunMode::statics: return run_static(scene, options);
    case RunMode::static_ib: return run_dynamic(scene, options);
  }
  throw fg::InputError(fmt::format("{}: mode: unknown run mode", scene.file.string()));
}

}  // namespace ib
