#include "scene/scene.hpp"

#include "scene/json_reader.hpp"
#include "scene/flow_scene.hpp"

#include "network/input_error.hpp"
#include "network/network_io.hpp"
#include "run/stable_dt.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>

namespace ib {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double huge = 1.0e300;

// Names of the enums in the file, in the enums' order.
const std::vector<std::string> mode_names = {"dynamic", "static", "static-ib"};
const std::vector<std::string> contact_law_names = {"linear", "smooth"};    // ContactLaw's order
const std::vector<std::string> static_method_names = {"newton", "ptc"};    // StaticSpec::Method's order
const std::vector<std::string> static_start_names = {"unloaded", "loaded"};  // StaticSpec::loaded_start
const std::vector<std::string> hold_names = {"none", "tethered", "all"};  // Hold's order
const std::vector<std::string> stiff_model_names = {"row_sum", "overlap"};  // StiffModel's order
const std::vector<std::string> predictor_names = {"interpolate", "extrapolate", "previous_weights"};  // Predictor's order
const std::vector<std::string> kernel_names = {"ib4", "ib3", "ib6", "bspline4"};  // KernelType's order
const std::vector<std::string> probe_names = {"pressure", "velocity"};
const std::vector<std::string> initial_names = {"zero", "taylor-green"};
const std::vector<std::string> ramp_names = {"linear", "smooth"};
const std::vector<std::string> side_names = {"along-normal", "against-normal"};
const std::vector<std::string> distribution_names = {"even", "centre"};

template <class E>
E enum_choice(JsonReader& r, const std::string& key, const std::vector<std::string>& names, E fallback) {
  return static_cast<E>(r.choice(key, names, static_cast<std::size_t>(fallback)));
}

// n = a / b, checked to be a whole number (to round-off).
std::int64_t whole_ratio(JsonReader& r, const std::string& key, double a, double b,
                         const std::string& what) {
  const double q = a / b;
  const double n = std::round(q);
  if (n < 1.0 || std::abs(q - n) > 1.0e-9 * n + 1.0e-6)
    r.fail(key, fmt::format("{} = {} is not a whole multiple of {} ({} / {} = {})", key, a, what,
                            a, b, q));
  return static_cast<std::int64_t>(n);
}

Eigen::Matrix3d rotation_of(StructureSpec& s, JsonReader& r) {
  if (r.has("axis")) {
    s.rotate_kind = "axis-angle";
    const Eigen::Vector3d axis = r.vec3("axis");
    if (axis.norm() == 0.0) r.fail("axis", "the rotation axis must not be zero");
    s.rotate_axis = axis.normalized();
    s.rotate_angle_deg = r.number("angle_deg", -360.0, 360.0);
    r.finish();
    return Eigen::AngleAxisd(s.rotate_angle_deg * std::numbers::pi / 180.0, s.rotate_axis)
        .toRotationMatrix();
  }
  if (r.has("euler_deg")) {
    s.rotate_kind = "euler";
    s.euler_deg = r.vec3("euler_deg");
    r.finish();
    const Eigen::Vector3d a = s.euler_deg * std::numbers::pi / 180.0;
    // Intrinsic z-y'-x'': R = Rz(a0) Ry(a1) Rx(a2).
    return (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
  r.fail("", "expected {\"axis\": [x, y, z], \"angle_deg\": a} or {\"euler_deg\": [z, y, x]}");
}

StructureSpec parse_structure(JsonReader r, const fs::path& base) {
  StructureSpec s;
  const auto name = r.string("network");
  if (name.empty()) r.fail("network", "the network file name is empty");
  s.network = fs::path(name).is_absolute() ? fs::path(name) : base / name;
  s.network = s.network.lexically_normal();
  if (!fs::is_regular_file(s.network))
    r.fail("network", fmt::format("network file \"{}\" not found (looked for {})", name,
                                  s.network.string()));
  s.translate = r.vec3("translate", Eigen::Vector3d::Zero());
  if (auto rot = r.object("rotate")) s.rotation = rotation_of(s, *rot);
  if (auto c = r.object("contact")) {
    s.contact_distance = c->number("distance", 1.0e-9, 1.0);
    s.contact_stiffness = c->number("stiffness", 0.0, 0.0, huge);
    s.contact_law = enum_choice(*c, "law", contact_law_names, ContactLaw::linear);
    c->finish();
  }
  s.hold = enum_choice(r, "hold", hold_names, Hold::none);
  r.finish();
  return s;
}

FluidSpec parse_fluid(JsonReader r) {
  FluidSpec f;
  f.density = r.number("density", f.density, 1.0e-6, 1.0e6);
  f.viscosity = r.number("viscosity", f.viscosity, 1.0e-12, 1.0e6);
  f.box = r.vec3("box", f.box);
  for (int d = 0; d < 3; ++d)
    if (!(f.box[d] > 0.0)) r.fail(element_path("box", d), fmt::format("expected a length > 0 m, got {}", f.box[d]));
  if (const auto* g = r.array("grid")) {
    if (g->size() != 3) r.fail("grid", fmt::format("expected 3 cell counts, got {}", g->dump()));
    for (std::size_t d = 0; d < 3; ++d) {
      const auto& e = (*g)[d];
      const auto key = element_path("grid", d);
      const bool integral = e.is_number_integer() ||
                            (e.is_number_float() && std::floor(e.get<double>()) == e.get<double>());
      const double n = e.is_number() ? e.get<double>() : 0.0;
      if (!integral || n < 4 || n > 4096)
        r.fail(key, fmt::format("expected an integer number of grid cells in [4, 4096], got {}", e.dump()));
      f.grid[d] = static_cast<int>(n);
    }
  }
  f.convection = r.boolean("convection", f.convection);
  r.finish();
  return f;
}

// `estimate`: the stable-dt estimate of the scene's springs, called only for "dt": "auto".
TimeSpec parse_time(JsonReader r, bool dt_is_string, const std::function<StableDt()>& estimate) {
  TimeSpec t;
  if (dt_is_string) {
    const auto v = r.string("dt");
    if (v != "auto") r.fail("dt", fmt::format("expected a number in [1e-12, 1000] or \"auto\", got \"{}\"", v));
    t.dt_auto = true;
    t.dt_safety = r.number("dt_safety", t.dt_safety, 1.0e-3, 1.0);
    const StableDt e = estimate();
    if (!std::isfinite(e.dt))
      r.fail("dt", "\"auto\" estimates dt from the explicit springs, but the scene's networks have none (springs "
                   "made semi-implicit by \"semi_implicit\" set no limit): give a number");
    t.dt_estimate = e.dt;
    t.dt_set_by = fmt::format("{}: {}, s = {:.6g} N/m; {}", e.label, e.limiting.what, e.limiting.stiffness, e.formula);
    const double target = t.dt_safety * e.dt;
    t.end = r.number("end", 0.0, huge);
    // The largest dt <= target that output_every (when given, else end) is a whole multiple of.
    const double span = r.has("output_every") ? r.number("output_every", 1.0e-12, huge) : t.end;
    t.dt = span > 0.0 ? span / std::ceil(span / target * (1.0 - 1.0e-12)) : target;
  } else {
    if (r.has("dt_safety")) r.fail("dt_safety", "only with \"dt\": \"auto\"");
    t.dt = r.number("dt", 1.0e-12, 1.0e3);
    t.end = r.number("end", 0.0, huge);
  }
  t.num_steps = t.end == 0.0 ? 0 : whole_ratio(r, "end", t.end, t.dt, "dt");
  // Default: about 100 outputs.
  const auto default_stride = std::max<std::int64_t>(1, t.num_steps / 100);
  t.output_every = r.number("output_every", static_cast<double>(default_stride) * t.dt, 1.0e-12, huge);
  t.output_stride = whole_ratio(r, "output_every", t.output_every, t.dt, "dt");
  t.checkpoint_every = r.integer("checkpoint_every", 0, 0, std::int64_t{1} << 40);
  r.finish();
  return t;
}

ProbeSpec parse_probe(JsonReader r, const FluidSpec& fluid) {
  ProbeSpec p;
  p.name = r.string("name");
  if (p.name.empty() || p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") != std::string::npos)
    r.fail("name", fmt::format("\"{}\" is not a valid column name (letters, digits, _ . - only)", p.name));
  p.type = enum_choice(r, "type", probe_names, ProbeType::pressure);
  p.at = r.vec3("at");
  for (int d = 0; d < 3; ++d)
    if (p.at[d] < 0.0 || p.at[d] > fluid.box[d])
      r.fail(element_path("at", d), fmt::format("{} m lies outside the box [0, {}] m", p.at[d], fluid.box[d]));
  r.finish();
  return p;
}

InitialVelocitySpec parse_initial(JsonReader r) {
  InitialVelocitySpec v;
  v.type = enum_choice(r, "type", initial_names, InitialVelocity::zero);
  if (v.type == InitialVelocity::taylor_green) v.amplitude = r.number("amplitude", -huge, huge);
  r.finish();
  return v;
}

SnapshotSpec parse_snapshots(JsonReader r, const TimeSpec& time) {
  SnapshotSpec s;
  s.every = r.number("every", 0.0, huge);
  if (s.every > 0.0) {
    const auto per_output = whole_ratio(r, "every", s.every, time.output_every, "time.output_every");
    s.stride = per_output * time.output_stride;
  }
  if (const auto* fields = r.array("fields")) {
    s.velocity = s.pressure = false;
    for (std::size_t i = 0; i < fields->size(); ++i) {
      const auto& f = (*fields)[i];
      if (f == "velocity") s.velocity = true;
      else if (f == "pressure") s.pressure = true;
      else r.fail(element_path("fields", i), fmt::format("expected \"velocity\" or \"pressure\", got {}", f.dump()));
    }
  }
  r.finish();
  return s;
}

LoadSpec parse_load(JsonReader r) {
  LoadSpec l;
  if (r.string("type") != "pressure") r.fail("type", "expected \"pressure\" (the only load type)");
  l.region = r.string("region");
  l.value = r.number("value", -1.0e9, 1.0e9);
  l.ramp = r.number("ramp", 0.0, 0.0, huge);
  l.start = r.number("start", 0.0, 0.0, huge);
  l.ramp_shape = enum_choice(r, "ramp_shape", ramp_names, RampShape::linear);
  l.side = enum_choice(r, "side", side_names, PressureSide::along_normal);
  l.distribution = enum_choice(r, "distribution", distribution_names, PressureSplit::even);
  r.finish();
  return l;
}

GuardSpec parse_guard(JsonReader r) {
  GuardSpec g;
  g.max_cfl = r.number("max_cfl", g.max_cfl, 1.0e-6, 1.0e3);
  g.energy_growth = r.number("energy_growth", g.energy_growth, 1.0 + 1.0e-9, 1.0e300);
  g.window = r.integer("window", g.window, 1, 1000000);
  g.energy_bound = r.number("energy_bound", g.energy_bound, 1.0 + 1.0e-9, 1.0e300);
  r.finish();
  return g;
}

StaticSpec parse_static(JsonReader r, const fs::path& base) {
  StaticSpec s;
  s.tolerance = r.number("tolerance", s.tolerance, 1.0e-15, 1.0);
  s.max_iterations = static_cast<int>(r.integer("max_iterations", s.max_iterations, 1, 100000));
  if (r.has("load_steps")) {
    for (const char* k : {"first_step", "max_step"})
      if (r.has(k)) r.fail(k, "give either load_steps (equal steps) or first_step/max_step (adaptive), not both");
    s.load_steps = static_cast<int>(r.integer("load_steps", 1, 1000000));
    s.first_step = s.max_step = 1.0 / s.load_steps;
  } else {
    s.first_step = r.number("first_step", s.first_step, 1.0e-6, 1.0);
    s.max_step = r.number("max_step", std::max(s.max_step, s.first_step), 1.0e-6, 1.0);
    if (s.max_step < s.first_step)
      r.fail("max_step", fmt::format("expected at least first_step = {}, got {}", s.first_step, s.max_step));
  }
  s.dynamic_relaxation = r.boolean("dynamic_relaxation", s.dynamic_relaxation);
  s.method = enum_choice(r, "method", static_method_names, StaticSpec::Method::newton);
  s.ptc_iterations = static_cast<int>(r.integer("ptc_iterations", s.ptc_iterations, 1, 10000000));
  s.tension_only = r.boolean("tension_only", s.tension_only);
  s.loaded_start = enum_choice(r, "start", static_start_names, 0) == 1;
  if (s.loaded_start && s.method != StaticSpec::Method::ptc)
    r.fail("start", "\"loaded\" needs \"method\": \"ptc\" (load-stepped Newton starts from zero load)");
  if (r.has("start_from")) {
    const std::string from = r.string("start_from");
    if (from.empty()) r.fail("start_from", "a results folder expected, got \"\"");
    if (s.method != StaticSpec::Method::ptc)
      r.fail("start_from", "needs \"method\": \"ptc\" (the full load at once from the carried-over start)");
    if (r.has("start") && !s.loaded_start)
      r.fail("start", "\"unloaded\" contradicts start_from (a start that is already deformed)");
    s.start_from = fs::path(from).is_absolute() ? fs::path(from) : base / from;
    s.loaded_start = true;
  }
  r.finish();
  return s;
}

StaticIbSpec parse_static_ib(JsonReader r) {
  StaticIbSpec s;
  s.velocity_tolerance = r.number("velocity_tolerance", s.velocity_tolerance, 1.0e-300, huge);
  s.displacement_tolerance = r.number("displacement_tolerance", s.displacement_tolerance, 1.0e-300, huge);
  r.finish();
  return s;
}

template <class Parse>
void for_each_element(JsonReader& r, const std::string& key, Parse&& parse) {
  const auto* a = r.array(key);
  if (!a) return;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto path = element_path(r.key_path(key), i);
    parse(JsonReader((*a)[i], r.file(), path));
  }
}

json vec_json(const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); }

}  // namespace

const char* to_string(RunMode m) { return mode_names[static_cast<std::size_t>(m)].c_str(); }
const char* to_string(Hold h) { return hold_names[static_cast<std::size_t>(h)].c_str(); }
const char* kernel_name(KernelType k) { return kernel_names[static_cast<std::size_t>(k)].c_str(); }
const char* to_string(ProbeType t) { return probe_names[static_cast<std::size_t>(t)].c_str(); }
const char* to_string(InitialVelocity v) { return initial_names[static_cast<std::size_t>(v)].c_str(); }
const char* to_string(RampShape r) { return ramp_names[static_cast<std::size_t>(r)].c_str(); }
const char* to_string(PressureSide s) { return side_names[static_cast<std::size_t>(s)].c_str(); }
const char* to_string(PressureSplit d) { return distribution_names[static_cast<std::size_t>(d)].c_str(); }

Scene parse_scene(const json& j, const fs::path& file) {
  Scene scene;
  scene.file = file;
  const fs::path base = file.parent_path();
  JsonReader r(j, file, "");

  scene.description = r.string("description", "");
  scene.mode = enum_choice(r, "mode", mode_names, RunMode::dynamic);
  for_each_element(r, "structures", [&](JsonReader e) {
    scene.structures.push_back(parse_structure(std::move(e), base));
  });
  if (scene.mode == RunMode::statics)
    for (std::size_t k = 0; k < scene.structures.size(); ++k)
      if (scene.structures[k].hold != Hold::none)
        r.fail(fmt::format("structures[{}].hold", k),
               "points are held by direct forcing of the fluid, so \"hold\" needs mode \"dynamic\" or "
               "\"static-ib\" (mode \"static\" keeps the tethers)");
  scene.hold_iterations = int(r.integer("hold_iterations", scene.hold_iterations, 1, 100));
  scene.predictor = enum_choice(r, "predictor", predictor_names, Predictor::previous_weights);
  if (auto si = r.object("semi_implicit")) {
    if (scene.mode == RunMode::statics)
      r.fail("semi_implicit", "semi-implicit springs are a time-stepping option: mode \"static\" has no time steps");
    scene.semi_implicit_stiffer_than = si->number("stiffer_than", 1.0e-12, huge);
    scene.semi_implicit_theta = si->number("theta", scene.semi_implicit_theta, 0.5, 1.0);
    scene.semi_implicit_model = enum_choice(*si, "model", stiff_model_names, StiffModel::row_sum);
    si->finish();
  }
  if (scene.mode != RunMode::dynamic && scene.structures.empty())
    r.fail("structures", fmt::format("mode \"{}\" needs at least one structure", to_string(scene.mode)));

  if (auto f = r.object("fluid")) scene.fluid = parse_fluid(std::move(*f));
  else if (scene.needs_fluid()) r.fail("fluid", "required object is missing");

  scene.kernel = enum_choice(r, "kernel", kernel_names, KernelType::ib4);
  // "dt": "auto" needs the springs: read the networks' stiffest ones (docs/stability.md).
  const auto estimate = [&] {
    std::vector<fg::Network> nets;
    nets.reserve(scene.structures.size());
    std::vector<PlacedNetworkRef> placed;
    for (const auto& st : scene.structures) {
      nets.push_back(fg::read_network(st.network));
      apply_hold(nets.back(), st.hold);  // held points' springs set no limit
      if (scene.semi_implicit_stiffer_than > 0.0)  // nor do the semi-implicit ones
        drop_springs_stiffer_than(nets.back(), scene.semi_implicit_stiffer_than);
      placed.push_back({&nets.back(), st.network.filename().string(), st.rotation, st.translate});
    }
    const auto& f = scene.fluid;
    const StiffestSprings springs = scene_springs(placed, f.box, f.grid);
    const double h = std::min({f.box[0] / f.grid[0], f.box[1] / f.grid[1], f.box[2] / f.grid[2]});
    return stable_dt(f.density, f.viscosity, h, scene.kernel, springs, scene.predictor);
  };
  const auto time_it = j.find("time");
  const bool dt_is_string = time_it != j.end() && time_it->is_object() && time_it->contains("dt") &&
                            (*time_it)["dt"].is_string();
  if (auto t = r.object("time")) scene.time = parse_time(std::move(*t), dt_is_string, estimate);
  else if (scene.needs_fluid()) r.fail("time", "required object is missing");

  const int support = scene.kernel == KernelType::ib3 ? 3 : scene.kernel == KernelType::ib6 ? 6 : 4;
  for (std::size_t d = 0; d < 3; ++d)
    if (scene.needs_fluid() && scene.fluid.grid[d] < support)
      throw fg::InputError(fmt::format("{}: fluid.grid[{}]: {} cells are fewer than the {}-point kernel's support",
                                       file.string(), d, scene.fluid.grid[d], support));

  if (auto f = r.object("flow")) scene.flow = parse_flow(std::move(*f), base, scene.fluid.box);
  std::set<std::string> probe_names_seen;
  for_each_element(r, "probes", [&](JsonReader e) {
    if (is_flow_probe(e))
      return scene.flow_probes.push_back(parse_flow_probe(std::move(e), scene.flow, scene.structures.size(), probe_names_seen));
    const auto path = e.key_path("name");
    auto p = parse_probe(std::move(e), scene.fluid);
    if (!probe_names_seen.insert(p.name).second)
      throw fg::InputError(fmt::format("{}: {}: probe name \"{}\" is used twice", file.string(), path, p.name));
    scene.probes.push_back(std::move(p));
  });

  if (auto v = r.object("initial_velocity")) scene.initial_velocity = parse_initial(std::move(*v));
  if (auto s = r.object("snapshots")) scene.snapshots = parse_snapshots(std::move(*s), scene.time);
  for_each_element(r, "loads", [&](JsonReader e) { scene.loads.push_back(parse_load(std::move(e))); });
  if (auto g = r.object("guard")) scene.guard = parse_guard(std::move(*g));
  if (auto s = r.object("static")) {
    scene.statics = parse_static(std::move(*s), base);
    if (!scene.statics.start_from.empty() && scene.mode != RunMode::statics)
      r.fail("static.start_from", fmt::format("a start for mode \"static\" only, but the mode is \"{}\"",
                                              to_string(scene.mode)));
  }
  if (auto s = r.object("static_ib")) {
    if (scene.mode != RunMode::static_ib)
      s->fail("", fmt::format("options of mode \"static-ib\", but the mode is \"{}\"", to_string(scene.mode)));
    scene.static_ib = parse_static_ib(std::move(*s));
  }
  if (scene.mode == RunMode::static_ib && scene.flow)
    r.fail("flow", "mode \"static-ib\" is the valve in fluid at rest: it takes no flow driving");
  r.finish();
  return scene;
}

Scene read_scene(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw fg::InputError(fmt::format("{}: cannot open scene file", file.string()));
  json j;
  try {
    j = json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw fg::InputError(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
  return parse_scene(j, file);
}

json scene_to_json(const Scene& s) {
  json j;
  j["description"] = s.description;
  j["mode"] = to_string(s.mode);
  j["structures"] = json::array();
  for (const auto& st : s.structures) {
    json e = {{"network", fs::absolute(st.network).lexically_normal().string()},
              {"translate", vec_json(st.translate)}};
    if (st.rotate_kind == "axis-angle")
      e["rotate"] = {{"axis", vec_json(st.rotate_axis)}, {"angle_deg", st.rotate_angle_deg}};
    else if (st.rotate_kind == "euler")
      e["rotate"] = {{"euler_deg", vec_json(st.euler_deg)}};
    if (st.contact_distance > 0.0)
      e["contact"] = {{"distance", st.contact_distance},
                      {"stiffness", st.contact_stiffness},
                      {"law", contact_law_names[static_cast<std::size_t>(st.contact_law)]}};
    e["hold"] = to_string(st.hold);
    j["structures"].push_back(std::move(e));
  }
  j["fluid"] = {{"density", s.fluid.density},
                {"viscosity", s.fluid.viscosity},
                {"box", vec_json(s.fluid.box)},
                {"grid", s.fluid.grid},
                {"convection", s.fluid.convection}};
  j["time"] = {{"dt", s.time.dt},
               {"end", s.time.end},
               {"output_every", s.time.output_every},
               {"checkpoint_every", s.time.checkpoint_every}};
  if (s.time.dt_auto) {  // echoed as given: parsing it again derives the same dt
    j["time"]["dt"] = "auto";
    j["time"]["dt_safety"] = s.time.dt_safety;
  }
  j["kernel"] = kernel_name(s.kernel);
  j["hold_iterations"] = s.hold_iterations;
  if (s.semi_implicit_stiffer_than > 0.0)
    j["semi_implicit"] = {{"stiffer_than", s.semi_implicit_stiffer_than}, {"theta", s.semi_implicit_theta},
                           {"model", stiff_model_names[static_cast<std::size_t>(s.semi_implicit_model)]}};
  j["predictor"] = predictor_names[static_cast<std::size_t>(s.predictor)];
  j["probes"] = json::array();
  for (const auto& p : s.probes)
    j["probes"].push_back({{"name", p.name}, {"type", to_string(p.type)}, {"at", vec_json(p.at)}});
  for (const auto& p : s.flow_probes) j["probes"].push_back(flow_probe_to_json(p));
  if (s.flow) j["flow"] = flow_to_json(*s.flow);
  j["initial_velocity"] = {{"type", to_string(s.initial_velocity.type)}};
  if (s.initial_velocity.type == InitialVelocity::taylor_green)
    j["initial_velocity"]["amplitude"] = s.initial_velocity.amplitude;
  json fields = json::array();
  if (s.snapshots.velocity) fields.push_back("velocity");
  if (s.snapshots.pressure) fields.push_back("pressure");
  j["snapshots"] = {{"every", s.snapshots.every}, {"fields", fields}};
  j["loads"] = json::array();
  for (const auto& l : s.loads)
    j["loads"].push_back({{"type", "pressure"},
                          {"region", l.region},
                          {"value", l.value},
                          {"ramp", l.ramp},
                          {"start", l.start},
                          {"ramp_shape", to_string(l.ramp_shape)},
                          {"side", to_string(l.side)},
                          {"distribution", to_string(l.distribution)}});
  j["guard"] = {{"max_cfl", s.guard.max_cfl},
                {"energy_growth", s.guard.energy_growth},
                {"window", s.guard.window},
                {"energy_bound", s.guard.energy_bound}};
  j["static"] = {{"tolerance", s.statics.tolerance},
                 {"max_iterations", s.statics.max_iterations},
                 {"first_step", s.statics.first_step},
                 {"max_step", s.statics.max_step},
                 {"dynamic_relaxation", s.statics.dynamic_relaxation},
                 {"method", static_method_names[static_cast<std::size_t>(s.statics.method)]},
                 {"ptc_iterations", s.statics.ptc_iterations},
                 {"tension_only", s.statics.tension_only},
                 {"start", static_start_names[s.statics.loaded_start ? 1 : 0]}};
  if (!s.statics.start_from.empty())
    j["static"]["start_from"] = fs::absolute(s.statics.start_from).lexically_normal().string();
  if (s.statics.load_steps > 0) {  // read back as given: the two ways are exclusive
    j["static"].erase("first_step");
    j["static"].erase("max_step");
    j["static"]["load_steps"] = s.statics.load_steps;
  }
  if (s.mode == RunMode::static_ib)
    j["static_ib"] = {{"velocity_tolerance", s.static_ib.velocity_tolerance},
                      {"displacement_tolerance", s.static_ib.displacement_tolerance}};
  return j;
}

}  // namespace ib
