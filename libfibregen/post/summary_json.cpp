#include "post/summary_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace fg {
namespace {

using nlohmann::json;

json position(const Eigen::Vector3d& x) { return json::array({x.x(), x.y(), x.z()}); }

json maximum(const Maximum& m, const char* index_name) {
  if (m.index < 0) return nullptr;
  return {{"max", m.value}, {index_name, m.index}, {"position", position(m.position)}};
}

json timed(const std::optional<TimedValue>& v) {
  if (!v) return nullptr;
  return {{"value", v->value}, {"time", v->time}};
}

double region_max(const FrameSummary& s, const char* name) {
  double best = -INFINITY;
  for (const auto& r : s.regions)
    for (std::size_t q = 0; q < r.names.size(); ++q)
      if (r.names[q] == name && r.maxima[q].index >= 0) best = std::max(best, r.maxima[q].value);
  return best;
}

// Fold-angle statistics of one region (fold_angle.hpp); null for a region without elements.
json fold_stats(const FoldAngleStats& f) {
  if (f.count == 0) return nullptr;
  return {{"max", f.max}, {"p95", f.p95}, {"mean", f.mean}, {"fraction_above_30", f.fraction_above}};
}
static_assert(fold_angle_crimp_deg == 30.0, "the key \"fraction_above_30\" names the threshold");

json fold_by_region(const FrameSummary& s) {
  json j = json::object();
  for (const auto& r : s.regions) j[r.region] = fold_stats(r.fold_angle);
  return j;
}

json frame_json(const FrameSummary& s) {
  json regions = json::object();
  for (const auto& r : s.regions) {
    json q = json::object();
    for (std::size_t i = 0; i < r.names.size(); ++i) q[r.names[i]] = maximum(r.maxima[i], "element");
    regions[r.region] = {{"elements", r.num_elements},
                         {"maxima", q},
                         {"fold_angle_deg", fold_stats(r.fold_angle)},
                         {"reference_fold_angle_deg", fold_stats(r.reference_fold_angle)}};
  }
  json chords = json::object();
  for (const auto& c : s.chords)
    chords[c.chord] = {{"stretch", maximum(c.stretch, "segment")},
                       {"tension", maximum(c.tension, "segment")},
                       {"stress", maximum(c.stress, "segment")}};
  return {{"time", s.time},
          {"step", s.step},
          {"regions", regions},
          {"chords", chords},
          {"max_point_displacement", maximum(s.point_displacement, "point")},
          {"max_node_displacement", maximum(s.node_displacement, "element")},
          {"fold_angle_deg", fold_stats(s.fold_angle)},
          {"reference_fold_angle_deg", fold_stats(s.reference_fold_angle)}};
}

}  // namespace

std::string summary_json_text(const SummaryInput& in) {
  json frames = json::array();
  for (const auto& s : in.frames) {
    const double e1 = region_max(s, "principal_green_strain");
    const double f = std::max(region_max(s, "fibre1_strain"), region_max(s, "fibre2_strain"));
    frames.push_back({{"time", s.time},
                      {"step", s.step},
                      {"max_principal_green_strain", std::isfinite(e1) ? json(e1) : json(nullptr)},
                      {"max_fibre_strain", std::isfinite(f) ? json(f) : json(nullptr)},
                      {"max_point_displacement",
                       s.point_displacement.index >= 0 ? json(s.point_displacement.value) : json(nullptr)},
                      {"fold_angle_deg", fold_stats(s.fold_angle)},
                      {"fold_angle_deg_by_region", fold_by_region(s)}});
  }
  json probes = nullptr;
  if (in.probe_file && in.valve) {
    const ValveEvents& v = *in.valve;
    probes = {{"file", *in.probe_file},
              {"columns", in.probe_names},
              {"peak_pressure_difference", timed(v.peak_pressure_difference)},
              {"peak_flow", timed(v.peak_flow)},
              {"max_orifice_area", timed(v.max_orifice_area)},
              {"open_threshold", v.open_threshold},
              {"opening_times", v.opening_times},
              {"closing_times", v.closing_times},
              {"notes", v.notes}};
  }
  const json j = {{"format", "ibpost-summary"},
                  {"version", 1},
                  {"generator", in.generator},
                  {"units", "SI"},
                  {"network", in.network_file},
                  {"source", in.source},
                  {"frame", frame_json(in.chosen)},
                  {"frames", frames},
                  {"probes", probes}};
  return j.dump(2) + "\n";
}

}  // namespace fg
