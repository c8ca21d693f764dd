#include "post/post_model.hpp"

#include "network/input_error.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <stdexcept>

namespace fg {
namespace {

// Segments incident to each point, compressed-row: the segments of point i are
// adjacent[offset[i] .. offset[i+1]).
struct PointSegments {
  std::vector<Index> offset, adjacent;

  explicit PointSegments(const Network& net) : offset(net.num_points() + 1, 0) {
    for (const Segment& s : net.segments) {
      ++offset[s.i + 1];
      ++offset[s.j + 1];
    }
    for (std::size_t i = 1; i < offset.size(); ++i) offset[i] += offset[i - 1];
    adjacent.resize(offset.back());
    std::vector<Index> fill(offset.begin(), offset.end() - 1);
    for (Index k = 0; k < static_cast<Index>(net.segments.size()); ++k) {
      adjacent[fill[net.segments[k].i]++] = k;
      adjacent[fill[net.segments[k].j]++] = k;
    }
  }

  // The segment joining a and b, or -1.
  Index find(const Network& net, Index a, Index b) const {
    for (Index k = offset[a]; k < offset[a + 1]; ++k) {
      const Segment& s = net.segments[adjacent[k]];
      if ((s.i == a && s.j == b) || (s.i == b && s.j == a)) return adjacent[k];
    }
    return -1;
  }
};

}  // namespace

ElementPoints element_points(const Element& e, const Eigen::Matrix3Xd& X) {
  return {X.col(e.points[0]), X.col(e.points[1]), X.col(e.points[2]), X.col(e.points[3]),
          X.col(e.points[4])};
}

PostModel build_post_model(const Network& net, const std::string& where) {
  PostModel m;
  m.network = &net;
  const auto n = net.elements.size();
  m.reference.resize(n);
  m.reference_nodes.resize(n);
  m.springs.resize(n);
  m.thickness.resize(n);

  for (std::size_t k = 0; k < net.segments.size(); ++k) {
    const Segment& s = net.segments[k];
    if (s.i < 0 || s.i >= net.num_points() || s.j < 0 || s.j >= net.num_points())
      throw InputError(fmt::format("{}: segments[{}]: point {} or {} out of range [0, {})", where,
                                   k, s.i, s.j, net.num_points()));
  }
  const PointSegments incident(net);
  static constexpr std::array<const char*, 4> spring_names = {"a1-c", "c-a3", "b1-c", "c-b3"};
  for (std::size_t k = 0; k < n; ++k) {
    const Element& e = net.elements[k];
    for (Index p : e.points)
      if (p < 0 || p >= net.num_points())
        throw InputError(fmt::format("{}: elements[{}]: point {} out of range [0, {})", where, k,
                                     p, net.num_points()));
    if (e.region < 0 || e.region >= static_cast<Index>(net.regions.size()))
      throw InputError(fmt::format("{}: elements[{}]: region {} out of range [0, {})", where, k,
                                   e.region, net.regions.size()));
    const Index material = net.regions[e.region].material;
    if (material < 0 || material >= static_cast<Index>(net.materials.size()))
      throw InputError(fmt::format("{}: regions[{}]: material {} out of range [0, {})", where,
                                   e.region, material, net.materials.size()));
    m.thickness[k] = net.materials[material].thickness;

    const auto [a1, a3, b1, b3, c] = e.points;
    const std::array<std::array<Index, 2>, 4> ends = {{{a1, c}, {c, a3}, {b1, c}, {c, b3}}};
    for (int s = 0; s < 4; ++s) {
      m.springs[k][s] = incident.find(net, ends[s][0], ends[s][1]);
      if (m.springs[k][s] < 0)
        throw InputError(fmt::format(
            "{}: elements[{}]: no segment joins points {} and {} (spring {} of the element's "
            "fibres, Eq. 6)",
            where, k, ends[s][0], ends[s][1], spring_names[s]));
    }

    m.reference[k] = element_points(e, net.points);
    const Eigen::Vector3d e1 = m.reference[k].a3 - m.reference[k].a1;
    const Eigen::Vector3d e2 = m.reference[k].b3 - m.reference[k].b1;
    if (e1.cross(e2).norm() <= 1e-12 * e1.squaredNorm() + 1e-300)
      throw InputError(fmt::format(
          "{}: elements[{}]: degenerate element, its fibres are parallel or of zero length "
          "(|a3-a1| = {}, |b3-b1| = {})",
          where, k, e1.norm(), e2.norm()));
    m.reference_nodes[k] = reconstruct_quad(m.reference[k], e.recon);
  }
  m.origin = net.points;
  m.neighbours = element_neighbours(net);
  std::vector<Eigen::Vector3d> reference_normals;
  fold_angles_deg(net, m.neighbours, net.points, reference_normals, m.reference_fold_angle_deg);

  m.segment_chord.assign(net.segments.size(), -1);
  for (std::size_t c = 0; c < net.chords.size(); ++c)
    for (Index s : net.chords[c].segments) {
      if (s < 0 || s >= static_cast<Index>(net.segments.size()))
        throw InputError(fmt::format("{}: chords[{}]: segment {} out of range [0, {})", where, c,
                                     s, net.segments.size()));
      m.segment_chord[s] = static_cast<Index>(c);
    }
  return m;
}

void set_displacement_origin(PostModel& m, const Eigen::Matrix3Xd& X0) {
  const Network& net = *m.network;
  if (X0.cols() != net.num_points())
    throw std::logic_error("set_displacement_origin: positions of another network");
  m.origin = X0;
  for (std::size_t k = 0; k < net.elements.size(); ++k)
    m.reference_nodes[k] = reconstruct_quad(element_points(net.elements[k], X0), net.elements[k].recon);
}

}  // namespace fg
