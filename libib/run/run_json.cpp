#include "run/run_json.hpp"

#include <ibvalve/version.hpp>

namespace ib {

using nlohmann::json;

json structures_json(const SceneSetup& setup) {
  json a = json::array();
  for (const auto& p : setup.structures)
    a.push_back({{"network", std::filesystem::absolute(p.file).lexically_normal().string()},
                 {"first_point", p.offset},
                 {"points", p.net.num_points()},
                 {"segments", p.net.segments.size()},
                 {"elements", p.net.elements.size()},
                 {"tethers", p.net.tethers.size()}});
  return a;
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
  j["structures"] = structures_json(*info.setup);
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
                      {"weights", phases.weights}, {"forces", phases.forces}, {"rest", phases.rest},
                      {"total", phases.total}, {"steps", phases.steps}}}};
  return j;
}

}  // namespace ib
