#include "run/scene_setup.hpp"

#include "forces/contact_penalty.hpp"
#include "forces/network_forces.hpp"
#include "network/input_error.hpp"
#include "network/network_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ib {

void place_network(fg::Network& net, const StructureSpec& spec) {
  net.points = (spec.rotation * net.points).colwise() + spec.translate;
  for (auto& t : net.tethers) t.anchor = spec.rotation * t.anchor + spec.translate;
}

namespace {

// The fluid box is periodic, so a structure may stick out of it, but not by more than a
// thousand box lengths: beyond that the positions say more about a wrong translate or unit
// than about the valve (and the kernel weights need positions of at most ~1e9 cells).
void check_placement(const Scene& scene, std::size_t k, const PlacedStructure& p) {
  constexpr double box_lengths = 1.0e3;
  for (fg::Index q = 0; q < p.net.num_points(); ++q)
    for (int d = 0; d < 3; ++d) {
      const double L = scene.fluid.box[std::size_t(d)], x = p.net.points(d, q);
      if (!(std::abs(x - 0.5 * L) <= box_lengths * L))
        throw fg::InputError(fmt::format(
            "{}: structures[{}] ({}): point {} lands at {} = {:.6g} m, more than {:g} box lengths from the "
            "{:.6g} m box: check translate, rotate and the network's unit",
            scene.file.string(), k, p.file.string(), q, "xyz"[d], x, box_lengths, L));
    }
}

}  // namespace

SceneSetup setup_scene(const Scene& scene) {
  SceneSetup s;
  fg::Index offset = 0;
  for (std::size_t k = 0; k < scene.structures.size(); ++k) {
    const StructureSpec& spec = scene.structures[k];
    PlacedStructure p{spec.network, fg::read_network(spec.network), offset};
    place_network(p.net, spec);
    if (scene.needs_fluid()) check_placement(scene, k, p);
    for (fg::Index q : apply_hold(p.net, spec.hold)) s.held_points.push_back(offset + q);
    offset += p.net.num_points();
    s.structures.push_back(std::move(p));
  }
  s.X.resize(3, offset);
  for (const auto& p : s.structures) s.X.middleCols(p.offset, p.net.num_points()) = p.net.points;

  // The networks are placed already, so the builders only shift indices.
  for (const auto& p : s.structures) {
    const Placement at{p.offset, Eigen::Vector3d::Zero()};
    auto springs = make_springs(p.net, at);
    if (springs && scene.mode == RunMode::statics) springs->set_tension_only(scene.statics.tension_only);
    s.forces.add(std::move(springs));
    s.forces.add(make_tethers(p.net, at));
    s.forces.add(make_beams(p.net, at));
  }
  // The semi-implicit springs, and the explicit ones alone for the time-step limit.
  const double stiff = scene.semi_implicit_stiffer_than;
  std::vector<fg::Network> explicit_nets;
  if (stiff > 0.0) {
    s.stiff.theta = scene.semi_implicit_theta;
    s.stiff.model = scene.semi_implicit_model;
    for (const auto& p : s.structures) {
      for (const auto& g : p.net.segments)
        if (g.stiffness >= stiff) {
          s.stiff.segment_i.push_back(p.offset + g.i);
          s.stiff.segment_j.push_back(p.offset + g.j);
          s.stiff.segment_stiffness.push_back(g.stiffness);
          s.stiff.segment_rest.push_back(g.rest_length);
        }
      for (const auto& t : p.net.tethers)
        if (t.stiffness >= stiff) {
          s.stiff.tether_point.push_back(p.offset + t.point);
          s.stiff.tether_stiffness.push_back(t.stiffness);
        }
      explicit_nets.push_back(p.net);
      drop_springs_stiffer_than(explicit_nets.back(), stiff);
    }
  }
  std::vector<PlacedNetworkRef> placed;  // placed already: identity placement
  for (std::size_t k = 0; k < s.structures.size(); ++k)
    placed.push_back({stiff > 0.0 ? &explicit_nets[k] : &s.structures[k].net, s.structures[k].file.filename().string()});
  s.springs = scene_springs(placed, scene.fluid.box, scene.fluid.grid);

  // Penalty contact between the regions of a network that share no point (leaflets that
  // coapt must not pass through each other; issue 7).
  for (std::size_t k = 0; k < s.structures.size(); ++k) {
    const StructureSpec& spec = scene.structures[k];
    if (spec.contact_distance <= 0.0) continue;
    const PlacedStructure& p = s.structures[k];
    double stiffness = spec.contact_stiffness;
    if (stiffness <= 0.0 && !p.net.segments.empty()) {  // default: the median segment stiffness
      std::vector<double> st;
      st.reserve(p.net.segments.size());
      for (const auto& g : p.net.segments) st.push_back(g.stiffness);
      std::nth_element(st.begin(), st.begin() + static_cast<std::ptrdiff_t>(st.size() / 2), st.end());
      stiffness = st[st.size() / 2];
    }
    auto contact = make_region_contact(p.net, p.offset, ContactParams{spec.contact_distance, stiffness, spec.contact_law});
    if (!contact)
      throw fg::InputError(fmt::format("{}: structures[{}].contact: network {} has no two regions that share "
                                       "no point, so there is nothing to keep apart",
                                       scene.file.string(), k, p.file.string()));
    s.forces.add(std::move(contact));
  }

  // A load applies to the named region in every network that has it.
  for (std::size_t l = 0; l < scene.loads.size(); ++l) {
    const auto& load = scene.loads[l];
    const PressureRamp ramp{load.value, load.ramp, load.ramp_shape, load.start};
    bool found = false;
    for (const auto& p : s.structures) {
      const bool has = std::any_of(p.net.regions.begin(), p.net.regions.end(),
                                   [&](const fg::Region& r) { return r.name == load.region; });
      if (!has) continue;
      found = true;
      s.forces.add(make_pressure_load(p.net, load.region, ramp, load.side, load.distribution,
                                      Placement{p.offset, Eigen::Vector3d::Zero()}));
    }
    if (!found) {
      std::vector<std::string> names;
      for (const auto& p : s.structures)
        for (const auto& r : p.net.regions) names.push_back(r.name);
      throw fg::InputError(fmt::format("{}: loads[{}].region: no network has a region \"{}\" (regions: {})",
                                       scene.file.string(), l, load.region, fmt::join(names, ", ")));
    }
  }
  return s;
}

}  // namespace ib
