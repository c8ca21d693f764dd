#pragma once
// Per-region maxima of the element quantities and where they occur, the fold-angle
// statistics, chord maxima and the largest displacement of one frame (summary.json,
// docs/ibpost.md).

#include "post/element_fields.hpp"
#include "post/fold_angle.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace fg {

struct Maximum {
  double value = -std::numeric_limits<double>::infinity();
  Index index = -1;  // element, segment or point id (-1: none)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // current position [m]
};

struct RegionMaxima {
  std::string region;
  Index num_elements = 0;
  std::vector<std::string> names;  // scalar_fields() names
  std::vector<Maximum> maxima;     // same order; position = element centre c
  FoldAngleStats fold_angle;            // this frame's fold angles (crimping, issue 8)
  FoldAngleStats reference_fold_angle;  // the same at the network's points
};

struct ChordMaxima {
  std::string chord;
  Maximum stretch, tension, stress;  // over its segments; position = segment midpoint
};

struct FrameSummary {
  double time = 0.0;
  std::int64_t step = 0;
  std::vector<RegionMaxima> regions;
  std::vector<ChordMaxima> chords;
  Maximum point_displacement;  // |X - model.origin| over all points, position = current
  Maximum node_displacement;   // over rebuilt element nodes, index = element
  FoldAngleStats fold_angle, reference_fold_angle;  // over all elements (each region's are above)
};

FrameSummary summarise_frame(const PostModel& model, const ElementFields& elements,
                             const SegmentFields& segments, const Eigen::Matrix3Xd& X, double time,
                             std::int64_t step);

}  // namespace fg
