#include "forces/network_forces.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

namespace ib {

std::unique_ptr<SpringForces> make_springs(const fg::Network& net, const Placement& at) {
  if (net.segments.empty()) return nullptr;
  auto springs = std::make_unique<SpringForces>();
  springs->append(net.segments, at.point_offset);
  return springs;
}

std::unique_ptr<TetherForces> make_tethers(const fg::Network& net, const Placement& at) {
  if (net.tethers.empty()) return nullptr;
  auto tethers = std::make_unique<TetherForces>();
  tethers->append(net.tethers, at.point_offset, at.translate);
  return tethers;
}

std::unique_ptr<BeamForces> make_beams(const fg::Network& net, const Placement& at) {
  if (net.beams.empty()) return nullptr;
  auto beams = std::make_unique<BeamForces>();
  beams->append(net.beams, at.point_offset);
  return beams;
}

std::unique_ptr<PressureLoad> make_pressure_load(const fg::Network& net, const std::string& region,
                                                 const PressureRamp& ramp, PressureSide side,
                                                 PressureSplit split, const Placement& at) {
  fg::Index r = -1;
  std::string known;
  for (std::size_t k = 0; k < net.regions.size(); ++k) {
    if (net.regions[k].name == region) r = static_cast<fg::Index>(k);
    if (!known.empty()) known += ", ";
    known += net.regions[k].name;
  }
  if (r < 0)
    throw fg::InputError(fmt::format("pressure load: no region \"{}\" in network (regions: {})",
                                     region, known.empty() ? "none" : known));
  std::vector<PressureElement> elements;
  for (const fg::Element& e : net.elements) {
    if (e.region != r) continue;
    PressureElement pe{e.points, e.recon};
    for (fg::Index& k : pe.points) k += at.point_offset;
    elements.push_back(pe);
  }
  return std::make_unique<PressureLoad>(region, std::move(elements), ramp, side, split);
}

Eigen::Matrix3Xd placed_points(const fg::Network& net, const Placement& at) {
  return net.points.colwise() + at.translate;
}

std::vector<fg::Index> apply_hold(fg::Network& net, Hold hold) {
  std::vector<fg::Index> held;
  if (hold == Hold::none) return held;
  std::vector<char> is_held(std::size_t(net.num_points()), hold == Hold::all ? 1 : 0);
  for (const auto& t : net.tethers) {
    is_held[std::size_t(t.point)] = 1;
    net.points.col(t.point) = t.anchor;
  }
  net.tethers.clear();
  if (hold == Hold::all)
    std::erase_if(net.segments, [&](const fg::Segment& g) {
      return is_held[std::size_t(g.i)] && is_held[std::size_t(g.j)];
    });
  if (hold == Hold::all)  // a beam all of whose points are held can never bend
    std::erase_if(net.beams, [&](const fg::Beam& b) {
      return is_held[std::size_t(b.i)] && is_held[std::size_t(b.k)] && is_held[std::size_t(b.j)] &&
             is_held[std::size_t(b.frame)];
    });
  for (fg::Index p = 0; p < net.num_points(); ++p)
    if (is_held[std::size_t(p)]) held.push_back(p);
  return held;
}

void drop_springs_stiffer_than(fg::Network& net, double stiffer_than) {
  std::erase_if(net.segments, [&](const fg::Segment& g) { return g.stiffness >= stiffer_than; });
  std::erase_if(net.tethers, [&](const fg::Tether& t) { return t.stiffness >= stiffer_than; });
}

}  // namespace ib
