#pragma once
// Which part of a network each segment belongs to: a region (the element whose fibre it is)
// or a chord. The network file does not store it; it follows from elements and chords.

#include "network/network.hpp"

#include <vector>

namespace fg {

struct SegmentOwner {
  Index region = -1;  // region of the element, or -1
  Index chord = -1;   // chord index, or -1
};

// One entry per network.segments.
std::vector<SegmentOwner> segment_owners(const Network& network);

}  // namespace fg
