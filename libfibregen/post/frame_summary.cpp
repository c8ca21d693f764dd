#include "post/frame_summary.hpp"

#include <utility>

namespace fg {
namespace {

void update(Maximum& m, double value, Index index, const Eigen::Vector3d& position) {
  if (value > m.value) m = {value, index, position};
}

}  // namespace

FrameSummary summarise_frame(const PostModel& model, const ElementFields& elements,
                             const SegmentFields& segments, const Eigen::Matrix3Xd& X, double time,
                             std::int64_t step) {
  const Network& net = *model.network;
  FrameSummary s;
  s.time = time;
  s.step = step;

  const auto fields = scalar_fields(elements);
  s.regions.resize(net.regions.size());
  for (std::size_t r = 0; r < net.regions.size(); ++r) {
    s.regions[r].region = net.regions[r].name;
    for (const auto& f : fields) s.regions[r].names.emplace_back(f.name);
    s.regions[r].maxima.resize(fields.size());
  }
  for (std::size_t k = 0; k < net.elements.size(); ++k) {
    const Element& e = net.elements[k];
    RegionMaxima& r = s.regions[e.region];
    ++r.num_elements;
    const Eigen::Vector3d centre = X.col(e.points[4]);
    for (std::size_t q = 0; q < fields.size(); ++q)
      update(r.maxima[q], (*fields[q].values)[k], static_cast<Index>(k), centre);
    for (int i = 0; i < 4; ++i)
      update(s.node_displacement, elements.displacement[k][i].norm(), static_cast<Index>(k),
             elements.nodes[k][i]);
  }

  s.fold_angle = fold_angle_stats(elements.fold_angle_deg);
  s.reference_fold_angle = fold_angle_stats(model.reference_fold_angle_deg);
  std::vector<std::vector<double>> fold(net.regions.size()), reference(net.regions.size());
  for (std::size_t k = 0; k < net.elements.size(); ++k) {
    fold[net.elements[k].region].push_back(elements.fold_angle_deg[k]);
    reference[net.elements[k].region].push_back(model.reference_fold_angle_deg[k]);
  }
  for (std::size_t r = 0; r < net.regions.size(); ++r) {
    s.regions[r].fold_angle = fold_angle_stats(std::move(fold[r]));
    s.regions[r].reference_fold_angle = fold_angle_stats(std::move(reference[r]));
  }

  for (const Chord& c : net.chords) {
    ChordMaxima m;
    m.chord = c.name;
    for (Index seg : c.segments) {
      const Segment& sg = net.segments[seg];
      const Eigen::Vector3d mid = (X.col(sg.i) + X.col(sg.j)) / 2;
      update(m.stretch, segments.stretch[seg], seg, mid);
      update(m.tension, segments.force[seg], seg, mid);
      update(m.stress, segments.stress[seg], seg, mid);
    }
    s.chords.push_back(m);
  }

  for (Index p = 0; p < X.cols(); ++p)
    update(s.point_displacement, (X.col(p) - model.origin.col(p)).norm(), p, X.col(p));
  return s;
}

}  // namespace fg
