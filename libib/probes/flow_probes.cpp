#include "probes/flow_probes.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace ib {

std::vector<std::string> flow_probe_columns(const std::vector<FlowProbeSpec>& probes) {
  std::vector<std::string> cols;
  for (const auto& p : probes) switch (p.type) {
      case FlowProbeType::pressure_drop:
        cols.push_back(p.name);
        cols.push_back(p.name + "_mmHg");
        break;
      case FlowProbeType::flow_rate:
      case FlowProbeType::orifice_area: cols.push_back(p.name); break;
      case FlowProbeType::displacement:
        for (const char* c : {"_dx", "_dy", "_dz"}) cols.push_back(p.name + c);
        break;
    }
  return cols;
}

FlowProbes::FlowProbes(const Grid& grid, const FlowSpec& flow, std::vector<FlowProbeSpec> probes,
                       const std::vector<PlacedNetwork>& networks, Eigen::Matrix3Xd X0)
    : tube_(flow.tube), section_(grid, flow.tube), X0_(std::move(X0)) {
  for (auto& spec : probes) {
    Probe p{std::move(spec), {}, 0, {}};
    if (p.spec.type == FlowProbeType::orifice_area) {
      for (const auto& pn : networks) {
        const auto& net = *pn.net;
        for (const auto& e : net.elements) {
          const auto& region = net.regions[std::size_t(e.region)].name;
          if (std::find(p.spec.regions.begin(), p.spec.regions.end(), region) == p.spec.regions.end()) continue;
          ValveQuad q;
          for (int k = 0; k < 5; ++k) q.points[std::size_t(k)] = pn.offset + e.points[std::size_t(k)];
          q.recon = e.recon;
          p.quads.push_back(q);
        }
      }
      if (p.quads.empty())
        throw fg::InputError(fmt::format("orifice_area probe \"{}\": no network has elements in the regions {}",
                                                p.spec.name, fmt::join(p.spec.regions, ", ")));
    }
    if (p.spec.type == FlowProbeType::displacement) {
      const auto& s = networks.at(std::size_t(p.spec.structure));
      if (p.spec.point < 0 || p.spec.point >= s.net->num_points())
        throw fg::InputError(fmt::format("displacement probe \"{}\": point {} not in [0, {})",
                                                p.spec.name, p.spec.point, s.net->num_points()));
      p.point = s.offset + p.spec.point;
    }
    probes_.push_back(std::move(p));
  }
}

bool FlowProbes::needs_pressure() const {
  return std::any_of(probes_.begin(), probes_.end(),
                     [](const Probe& p) { return p.spec.type == FlowProbeType::pressure_drop; });
}

void FlowProbes::append(double t, const ScalarField* pressure, const VectorField& u,
                        const Eigen::Matrix3Xd& X, std::vector<double>& row) {
  times_.push_back(t);
  for (auto& p : probes_) switch (p.spec.type) {
      case FlowProbeType::pressure_drop: {
        const double dp = section_.mean(*pressure, p.spec.upstream) - section_.mean(*pressure, p.spec.downstream);
        row.push_back(dp);
        row.push_back(dp / pa_per_mmhg);
        break;
      }
      case FlowProbeType::flow_rate: row.push_back(section_.flux(u, p.spec.at)); break;
      case FlowProbeType::orifice_area:
        p.series.push_back(orifice_area(tube_, p.quads, X, p.spec.resolution));
        row.push_back(p.series.back());
        break;
      case FlowProbeType::displacement:
        for (int d = 0; d < 3; ++d) row.push_back(X(d, p.point) - X0_(d, p.point));
        break;
    }
}

void FlowProbes::restore_series(const std::vector<std::string>& columns,
                                const std::vector<std::vector<double>>& rows) {
  times_.clear();
  std::vector<std::pair<Probe*, std::size_t>> restored;  // each orifice probe and its row index
  for (auto& p : probes_) {
    if (p.spec.type != FlowProbeType::orifice_area) continue;
    p.series.clear();
    const auto c = std::find(columns.begin(), columns.end(), p.spec.name);
    restored.emplace_back(&p, std::size_t(c - columns.begin()) + 1);  // after the time
  }
  if (std::any_of(restored.begin(), restored.end(), [&](const auto& r) { return r.second > columns.size(); }))
    return;  // not this scene's folder: keep the series empty
  for (const auto& r : rows) {
    times_.push_back(r.at(0));
    for (auto& [p, j] : restored) p->series.push_back(r.at(j));
  }
}

std::vector<std::pair<std::string, ValveTimes>> FlowProbes::valve_times() const {
  std::vector<std::pair<std::string, ValveTimes>> out;
  for (const auto& p : probes_)
    if (p.spec.type == FlowProbeType::orifice_area) out.emplace_back(p.spec.name, ib::valve_times(times_, p.series));
  return out;
}

}  // namespace ib
