// Bending beams along the fibre lines (beyond the paper, issue 8; the paper names its missing
// bending stiffness as the cause of crimping on closure, Sections 3.2.2 and 4). A fibre line
// of Eq. 6 runs ... a1 - c - a3 = a1' - c' - a3' ... through element centres and shared edge
// midpoints; a beam i-k-j sits at every point of it that has a neighbour on both sides:
//  - within an element E, one per fibre: a1-c-a3 (frame point b1) and b1-c-b3 (frame a1);
//  - across every interior mesh edge shared by E and E' (E < E'): c_E - m - c_E' through the
//    shared midpoint m (the fibre may switch family there on an unstructured mesh), frame =
//    an endpoint of E's other fibre (the one not ending at m), which lies off the line.
//    Boundary edges get none (m has a neighbour on one side only).
// Stiffness: the beam energy W = EI/2 |X''|^2 ds with X'' ~ (X_i - 2 X_k + X_j) / ds^2
// discretises to W = k_b/2 |X_i - 2 X_k + X_j|^2 with k_b = EI / ds^3, ds = the mean of
// |X_i - X_k| and |X_k - X_j| (initial points, m). EI = bending * D * width: D = E h^3 / 12 the
// plate bending modulus (Poisson's ratio 0, as the fibre model has no cross-coupling) and
// width = A_E / l the strip of surface that the fibre (length l) represents, so that a region
// bent to curvature kappa along one fibre family stores D/2 kappa^2 per unit area. A cross
// beam takes the mean of its two elements' EI (each with its own width A_E / l of the fibre
// ending at m); an element with bending 0 contributes 0, and the beam is made only where the
// mean is > 0.
// Rest curvature (network.hpp's frame t, w, n): "flat" -> 0; "initial" -> C = X_i - 2 X_k + X_j
// of the initial points as (C.t, C.w, C.n). Within an element C = 0 by construction
// (c = (a1 + a3)/2 = (b1 + b3)/2), so on a faceted mesh the meshed curvature sits in the cross
// beams at edges (about twice ds^2/R there, ds^2/R on average along the line). A cross beam
// is "flat" only if every element that contributes to it (bending > 0) is "flat"; an element
// without bending has no say in the rest shape.
// Clamped edges (add_clamp_beams, tether groups with "clamp"): a boundary edge gets no cross
// beam, so a leaflet whose edge is tethered is hinged there: its first row of elements turns
// about the tethered midpoints without bending any beam (the mitral valve opened that way with
// bending 1000 and did not recoil, docs/stability.md). At each tethered, clamped boundary
// midpoint m of an element E with bending, the fibre line c_E - m is continued straight to a
// ghost point G = 2 m - c_E outside the surface, tethered like m, with the beam c_E - m - G of
// E's in-fibre EI and a straight rest shape (C = 0: the meshed slope at m is the rest slope).
// G has no segment and belongs to no element: it only holds the slope. With m and G both held,
// the discrete clamp sits between them, ds/2 outside the edge (the clamped cantilever of
// tests/libib/forces/test_beam_forces.cpp).
#include "construct/network_builder.hpp"
#include "network/beam_frame.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <array>
#include <cmath>

namespace fg {
namespace {

struct ElementBending {
  double EI[2] = {0.0, 0.0};  // per fibre [N m^2]
  bool flat = false;
};

// The beam i-k-j with frame point f, or false where its frame is degenerate (the line folded
// back on itself, or f on the line): then t or w is undefined and no force model can use it.
bool make_beam(const std::vector<Eigen::Vector3d>& x, Index i, Index k, Index j, Index f, double EI, bool flat,
               Beam& beam) {
  const Eigen::Vector3d& Xi = x[static_cast<std::size_t>(i)];
  const Eigen::Vector3d& Xk = x[static_cast<std::size_t>(k)];
  const Eigen::Vector3d& Xj = x[static_cast<std::size_t>(j)];
  const double ds = ((Xi - Xk).norm() + (Xk - Xj).norm()) / 2;
  const Eigen::Vector3d chord = Xj - Xi;
  if (!(chord.norm() > 1e-9 * ds)) return false;
  const Eigen::Vector3d r = x[static_cast<std::size_t>(f)] - Xk;
  const Eigen::Vector3d t = chord.normalized();
  if (!((r - t.dot(r) * t).norm() > 1e-9 * r.norm())) return false;
  // The frame of network.hpp, computed by the same function the force model's rest state is
  // checked against (network/beam_frame.hpp).
  beam = {i, k, j, f, EI / (ds * ds * ds),
          flat ? Eigen::Vector3d::Zero() : beam_curvature_in_frame(Xi, Xk, Xj, x[static_cast<std::size_t>(f)])};
  return true;
}

// Each element's EI per fibre (0 without bending); empty when no region bends.
std::vector<ElementBending> element_bending(const NetworkBuilder& b) {
  const std::vector<Element>& elements = b.network.elements;
  const std::vector<Eigen::Vector3d>& x = b.points;
  std::vector<ElementBending> bend(elements.size());
  bool any = false;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const Element& el = elements[e];
    const SurfaceRule& rule = b.config.surfaces[b.rule_of_region[static_cast<std::size_t>(el.region)]];
    if (!(rule.bending > 0)) continue;
    any = true;
    const double D = rule.bending * rule.E * rule.thickness * rule.thickness * rule.thickness / 12;
    for (int fibre = 0; fibre < 2; ++fibre) {
      const double l = (x[static_cast<std::size_t>(el.points[static_cast<std::size_t>(2 * fibre + 1)])] -
                        x[static_cast<std::size_t>(el.points[static_cast<std::size_t>(2 * fibre)])])
                           .norm();
      bend[e].EI[fibre] = D * el.area / l;  // width = A_E / l
    }
    bend[e].flat = rule.bending_rest == BendingRest::flat;
  }
  if (!any) bend.clear();
  return bend;
}

// The (up to two: non-manifold edges were refused) elements around each edge midpoint,
// with the slot (0..3 = a1, a3, b1, b3) the midpoint has in each.
struct Side {
  Index element = -1;
  int slot = 0;
};

std::vector<std::array<Side, 2>> elements_around_midpoints(const NetworkBuilder& b) {
  const std::vector<Element>& elements = b.network.elements;
  std::vector<std::array<Side, 2>> around(static_cast<std::size_t>(b.surface_points));
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (int s = 0; s < 4; ++s) {
      auto& sides = around[static_cast<std::size_t>(elements[e].points[static_cast<std::size_t>(s)])];
      sides[sides[0].element < 0 ? 0 : 1] = {static_cast<Index>(e), s};
    }
  return around;
}

}  // namespace

void add_beam_network(NetworkBuilder& b) {
  const std::vector<Element>& elements = b.network.elements;
  const std::vector<Eigen::Vector3d>& x = b.points;
  const std::vector<ElementBending> bend = element_bending(b);
  if (bend.empty()) return;
  const std::vector<std::array<Side, 2>> around = elements_around_midpoints(b);

  std::vector<Beam>& beams = b.network.beams;
  beams.reserve(4 * elements.size());
  Index degenerate = 0;
  Beam beam;
  auto emit = [&](Index i, Index k, Index j, Index f, double EI, bool flat) {
    if (make_beam(x, i, k, j, f, EI, flat, beam)) beams.push_back(beam);
    else ++degenerate;
  };
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto& p = elements[e].points;  // a1, a3, b1, b3, c
    if (bend[e].EI[0] > 0) {
      emit(p[0], p[4], p[1], p[2], bend[e].EI[0], bend[e].flat);
      emit(p[2], p[4], p[3], p[0], bend[e].EI[1], bend[e].flat);
    }
    for (int s = 0; s < 4; ++s) {
      const auto& sides = around[static_cast<std::size_t>(p[static_cast<std::size_t>(s)])];
      const Side& other = sides[0].element == static_cast<Index>(e) ? sides[1] : sides[0];
      if (other.element <= static_cast<Index>(e)) continue;  // boundary edge, or emitted by the lower element
      const ElementBending& bo = bend[static_cast<std::size_t>(other.element)];
      const double EI = (bend[e].EI[s / 2] + bo.EI[other.slot / 2]) / 2;
      if (!(EI > 0)) continue;
      const bool flat = (bend[e].EI[0] <= 0 || bend[e].flat) && (bo.EI[0] <= 0 || bo.flat);
      const Index frame = p[s < 2 ? 2 : 0];  // an endpoint of E's other fibre
      emit(p[4], p[static_cast<std::size_t>(s)], elements[static_cast<std::size_t>(other.element)].points[4], frame,
           EI, flat);
    }
  }
  if (degenerate > 0)
    b.warnings.push_back(fmt::format("{}: bending: {} beams left out where the fibre line folds back on itself "
                                     "(no direction along it or across it)", b.config.file, degenerate));
}

void add_clamp_beams(NetworkBuilder& b) {
  bool any_clamp = false;
  for (const TetherRule& t : b.config.tethers) any_clamp = any_clamp || t.clamp;
  if (!any_clamp) return;
  const std::vector<ElementBending> bend = element_bending(b);
  std::vector<double> tether_stiffness(b.points.size(), 0.0);
  for (const Tether& t : b.network.tethers) tether_stiffness[static_cast<std::size_t>(t.point)] = t.stiffness;
  const std::vector<std::array<Side, 2>> around = elements_around_midpoints(b);
  Index made = 0, degenerate = 0;
  for (std::size_t e = 0; e < bend.size(); ++e) {
    const auto p = b.network.elements[e].points;  // a copy: add_point below may move b.points
    for (int s = 0; s < 4; ++s) {
      const Index m = p[static_cast<std::size_t>(s)];
      const auto& sides = around[static_cast<std::size_t>(m)];
      const double EI = bend[e].EI[s / 2];
      if (sides[1].element >= 0 || !b.clamped_point[static_cast<std::size_t>(m)] || !(EI > 0)) continue;
      const Eigen::Vector3d ghost = 2 * b.points[static_cast<std::size_t>(m)] - b.points[static_cast<std::size_t>(p[4])];
      const Index g = b.add_point(ghost);
      Beam beam;
      // Straight at rest (C = 0): G is on the line c - m by construction.
      if (!make_beam(b.points, p[4], m, g, p[s < 2 ? 2 : 0], EI, true, beam)) {
        b.points.pop_back();
        ++degenerate;
        continue;
      }
      b.network.tethers.push_back({g, ghost, tether_stiffness[static_cast<std::size_t>(m)]});
      b.network.beams.push_back(beam);
      ++made;
    }
  }
  if (degenerate > 0)
    b.warnings.push_back(fmt::format("{}: clamp: {} edges left unclamped where the element's fibre ends in its "
                                     "centre or its frame point lies on the fibre line", b.config.file, degenerate));
  if (made == 0 && degenerate == 0)
    b.warnings.push_back(fmt::format("{}: tethers: \"clamp\" holds no edge: it clamps the bending beams at "
                                     "tethered boundary edge midpoints of regions with \"bending\" > 0, and there "
                                     "are none", b.config.file));
}

}  // namespace fg
