#include "run/run_json.hpp"

#include <ibvalve/version.hpp>

#include <algorithm>
#include <cmath>

namespace ib {

using nlohmann::json;

json structures_json(const Scene& scene, const SceneSetup& setup) {
  json a = json::array();
  for (std::size_t i = 0; i < setup.structures.size(); ++i) {
    const auto& p = setup.structures[i];
    const StructureSpec& spec = scene.structures.at(i);
    const Eigen::Matrix3d& R = spec.rotation;
    a.push_back({{"network", std::filesystem::absolute(p.file).lexically_normal().string()},
                 {"first_point", p.offset},
                 {"points", p.net.num_points()},
                 {"segments", p.net.segments.size()},
                 {"elements", p.net.elements.size()},
                 {"tethers", p.net.tethers.size()},
                 {"beams", p.net.beams.size()},
                 // the placement X_box = R X_network + translate (rows of R)
                 {"rotation", {{R(0, 0), R(0, 1), R(0, 2)}, {R(1, 0), R(1, 1), R(1, 2)}, {R(2, 0), R(2, 1), R(2, 2)}}},
                 {"translate", {spec.translate[0], spec.translate[1], spec.translate[2]}}});
  }
  return a;
}

json time_step_json(const Scene& scene, const SceneSetup& setup) {
  const StableDt e = stable_dt_of(scene, setup);
  json j = {{"dt", scene.time.dt}, {"auto", scene.time.dt_auto}};
  if (scene.time.dt_auto) j["safety"] = scene.time.dt_safety;
  if (std::isfinite(e.dt)) {
    j["estimate"] = e.dt;
    j["dt_over_estimate"] = scene.time.dt / e.dt;
    j["set_by"] = {{"kind", e.kind == SpringKind::tether ? "tether" : "segment"},
                   {"label", e.label},
                   {"spring", e.limiting.what},
                   {"stiffness", e.limiting.stiffness},
                   {"inertial", e.inertial},
                   {"viscous", e.viscous},
                   {"formula", e.formula}};
  }
  return j;
}

StableDt stable_dt_of(const Scene& scene, const SceneSetup& setup) {
  const auto& f = scene.fluid;
  const double h = std::min({f.box[0] / f.grid[0], f.box[1] / f.grid[1], f.box[2] / f.grid[2]});
  return stable_dt(f.density, f.viscosity, h, scene.kernel, setup.springs, scene.predictor);
}

json run_json(const RunInfo& info, const char* status, const RunSummary& summary,
              const RunTimes& times, const PhaseTimes& phases) {
  json j;
  j["format"] = "ibsolve-run";
  j["version"] = 1;
  j["generator"] = {{"name", "ibsolve"}, {"version", ibvalve::version}, {"git_revision", ibvalve::git_revision}};
  j["status"] = status;
  if (!summary.ok) j["failure"] = summary.failure;
  j["scene_file"] = std::filesystem::absolute(info.scene->file).lexically_normal().string();
  j["scene"] = scene_to_json(*info.scene);
  j["structures"] = structures_json(*info.scene, *info.setup);
  if (info.scene->needs_fluid()) j["time_step"] = time_step_json(*info.scene, *info.setup);
  j["points"] = info.setup->X.cols();
  j["threads"] = info.threads;
  if (info.resumed_from) j["resumed_from_step"] = *info.resumed_from;
  j["steps"] = summary.steps;
  j["time"] = summary.time;
  j["wall_seconds"] = times.total;
  const double per_step = times.steps > 0 ? times.loop / double(times.steps) : 0.0;
  j["timings"] = {
      {"steps_this_run", times.steps},
      {"seconds_per_step", per_step},
      {"driver", {{"setup", times.setup}, {"loop", times.loop}, {"guard", times.guard},
                  {"output", times.output}, {"checkpoint", times.checkpoint}}},
      {"integrator", {{"fft", phases.fft}, {"spread", phases.spread}, {"interpolate", phases.interpolate},
                      {"weights", phases.weights}, {"forces", phases.forces},
                      {"direct_forcing", phases.direct_forcing}, {"stiff_springs", phases.stiff_springs},
                      {"rest", phases.rest},
                      {"total", phases.total}, {"steps", phases.steps}}}};
  return j;
}

}  // namespace ib
