#include "scene/flow_scene.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace ib {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string> unit_names = {"L/min", "ml/s", "m^3/s"};  // FlowUnit's order
const std::vector<std::string> wall_names = {"penalty", "tethered", "fixed-points"};
const std::vector<std::string> flow_probe_names = {"pressure_drop", "flow_rate", "orifice_area", "displacement"};

}  // namespace

const char* to_string(WallTreatment w) { return wall_names[std::size_t(w)].c_str(); }
const char* to_string(FlowProbeType t) { return flow_probe_names[std::size_t(t)].c_str(); }

FlowSpec parse_flow(JsonReader r, const fs::path& base, const Eigen::Vector3d& box) {
  FlowSpec f;
  if (r.string("type", "poiseuille") != "poiseuille")
    r.fail("type", "expected \"poiseuille\" (the only flow type)");
  const Eigen::Vector3d axis = r.vec3("axis", Eigen::Vector3d::UnitZ());
  int ax = -1;
  for (int d = 0; d < 3; ++d)
    if (axis == Eigen::Vector3d::Unit(d)) ax = d;
  if (ax < 0) r.fail("axis", fmt::format("expected a coordinate axis [1,0,0], [0,1,0] or [0,0,1], got [{}]",
                                         fmt::join(axis, ", ")));
  f.tube.axis = ax;
  const auto [a, b] = f.tube.plane_axes();
  const auto* c = r.array("centre");
  if (!c) r.fail("centre", "required: the tube axis position [m] in the other two coordinates");
  if (c->size() != 2 || !(*c)[0].is_number() || !(*c)[1].is_number())
    r.fail("centre", fmt::format("expected two numbers, got {}", c->dump()));
  f.tube.centre = {(*c)[0].get<double>(), (*c)[1].get<double>()};
  f.tube.radius = r.number("radius", 1.0e-9, 1.0e3);
  const std::array<int, 2> plane = {a, b};
  for (int k = 0; k < 2; ++k) {
    const double lo = f.tube.centre[k] - f.tube.radius, hi = f.tube.centre[k] + f.tube.radius;
    if (lo <= 0.0 || hi >= box[plane[std::size_t(k)]])
      r.fail("radius", fmt::format("the tube (centre {} m, radius {} m) does not fit in the box [0, {}] m "
                                   "along axis {}", f.tube.centre[k], f.tube.radius, box[plane[std::size_t(k)]],
                                   "xyz"[plane[std::size_t(k)]]));
  }
  const auto name = r.string("waveform");
  f.waveform_file = (fs::path(name).is_absolute() ? fs::path(name) : base / name).lexically_normal();
  if (!fs::is_regular_file(f.waveform_file))
    r.fail("waveform", fmt::format("flow waveform file \"{}\" not found (looked for {}): cannot open it", name,
                                   f.waveform_file.string()));
  f.unit = static_cast<FlowUnit>(r.choice("flow_unit", unit_names, 0));
  f.waveform = read_flow_waveform(f.waveform_file, f.unit, r.boolean("periodic", true));
  f.zone_centre = r.number("zone_centre", 0.0, 0.0, box[ax]);
  f.zone_length = r.number("zone_length", 0.0, 0.0, box[ax]);
  const auto wall = r.choice("wall", wall_names, 0);
  if (wall == 2)
    r.fail("wall", "\"fixed-points\" is not available: a fixed point's force must come from the fluid "
                   "velocity (direct forcing), which the force models cannot see; use \"penalty\" "
                   "(the Eulerian wall, no points) or \"tethered\" (a tube network among the structures)");
  f.wall = static_cast<WallTreatment>(wall);
  f.penalty = r.number("penalty", f.penalty, 1.0e-6, 1.999);
  f.integral_control = r.boolean("integral_control", f.integral_control);
  if (auto bp = r.object("back_pressure")) {
    f.back_pressure.active = true;
    f.back_pressure.start = bp->number("start", 0.0, 1.0e9);
    f.back_pressure.value = bp->number("value", -1.0e9, 1.0e9);
    f.back_pressure.ramp = bp->number("ramp", 0.0, 0.0, 1.0e9);
    f.back_pressure.periodic = bp->boolean("periodic", false);
    if (f.back_pressure.periodic && !f.waveform.periodic)
      bp->fail("periodic", "a periodic back pressure repeats with the waveform, which is not periodic (flow.periodic)");
    if (f.back_pressure.periodic && !(f.back_pressure.start < f.waveform.time.back()))
      bp->fail("start", fmt::format("a periodic back pressure starts within the waveform's cycle, which ends at {} s; "
                                    "got {} s", f.waveform.time.back(), f.back_pressure.start));
    bp->finish();
  }
  r.finish();
  return f;
}

bool is_flow_probe(const JsonReader& r) {
  JsonReader peek = r;  // a copy: reading "type" here marks nothing in r
  if (!peek.has("type")) return false;
  try {
    const auto type = peek.string("type");
    return std::find(flow_probe_names.begin(), flow_probe_names.end(), type) != flow_probe_names.end();
  } catch (const fg::InputError&) {
    return false;  // not a string: the ordinary probe parser reports it
  }
}

FlowProbeSpec parse_flow_probe(JsonReader r, const std::optional<FlowSpec>& flow, std::size_t num_structures,
                               std::set<std::string>& names) {
  FlowProbeSpec p;
  p.type = static_cast<FlowProbeType>(r.choice("type", flow_probe_names, 0));
  const char* default_name[] = {"dp_valve", "flow", "orifice_area", "displacement"};
  p.name = r.string("name", default_name[std::size_t(p.type)]);
  if (p.name.empty() || p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") != std::string::npos)
    r.fail("name", fmt::format("\"{}\" is not a valid column name (letters, digits, _ . - only)", p.name));
  if (!names.insert(p.name).second) r.fail("name", fmt::format("probe name \"{}\" is used twice", p.name));
  if (p.type != FlowProbeType::displacement && !flow)
    r.fail("type", fmt::format("a \"{}\" probe needs the scene's \"flow\" block (the tube)", to_string(p.type)));
  // Axial positions wrap periodically along the tube axis (the tube spans the box).
  switch (p.type) {
    case FlowProbeType::pressure_drop:
      p.upstream = r.number("upstream", -1.0e3, 1.0e3);
      p.downstream = r.number("downstream", -1.0e3, 1.0e3);
      break;
    case FlowProbeType::flow_rate: p.at = r.number("at", -1.0e3, 1.0e3); break;
    case FlowProbeType::orifice_area: {
      const auto* regions = r.array("regions");
      if (!regions || regions->empty()) r.fail("regions", "required: the valve's region names, e.g. [\"anterior\", \"posterior\"]");
      for (std::size_t i = 0; i < regions->size(); ++i) {
        if (!(*regions)[i].is_string())
          r.fail(element_path("regions", i), fmt::format("expected a region name, got {}", (*regions)[i].dump()));
        p.regions.push_back((*regions)[i].get<std::string>());
      }
      p.resolution = static_cast<int>(r.integer("resolution", p.resolution, 16, 20000));
      break;
    }
    case FlowProbeType::displacement:
      p.structure = r.integer("structure", 0, 0, std::int64_t(num_structures) - 1);
      p.point = r.integer("point", 0, std::int64_t{1} << 40);
      break;
  }
  r.finish();
  return p;
}

json flow_to_json(const FlowSpec& f) {
  Eigen::Vector3d axis = Eigen::Vector3d::Unit(f.tube.axis);
  json j = {{"type", "poiseuille"},
          {"axis", {axis[0], axis[1], axis[2]}},
          {"centre", {f.tube.centre[0], f.tube.centre[1]}},
          {"radius", f.tube.radius},
          {"waveform", fs::absolute(f.waveform_file).lexically_normal().string()},
          {"flow_unit", unit_names[std::size_t(f.unit)]},
          {"periodic", f.waveform.periodic},
          {"zone_centre", f.zone_centre},
          {"zone_length", f.zone_length},
          {"wall", to_string(f.wall)},
          {"penalty", f.penalty},
          {"integral_control", f.integral_control}};
  if (f.back_pressure.active)
    j["back_pressure"] = {{"start", f.back_pressure.start}, {"value", f.back_pressure.value}, {"ramp", f.back_pressure.ramp},
                          {"periodic", f.back_pressure.periodic}};
  return j;
}

json flow_probe_to_json(const FlowProbeSpec& p) {
  json j = {{"name", p.name}, {"type", to_string(p.type)}};
  switch (p.type) {
    case FlowProbeType::pressure_drop: j["upstream"] = p.upstream; j["downstream"] = p.downstream; break;
    case FlowProbeType::flow_rate: j["at"] = p.at; break;
    case FlowProbeType::orifice_area: j["regions"] = p.regions; j["resolution"] = p.resolution; break;
    case FlowProbeType::displacement: j["structure"] = p.structure; j["point"] = p.point; break;
  }
  return j;
}

}  // namespace ib
