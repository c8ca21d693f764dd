#include "construct/segment_owner.hpp"

#include "mesh/edge_map.hpp"

namespace fg {

std::vector<SegmentOwner> segment_owners(const Network& network) {
  std::vector<SegmentOwner> owner(network.segments.size());
  for (std::size_t c = 0; c < network.chords.size(); ++c)
    for (Index s : network.chords[c].segments) owner[static_cast<std::size_t>(s)].chord = static_cast<Index>(c);
  // Element fibres: a1-c, c-a3, b1-c, c-b3 (Eq. 6).
  EdgeMap fibre(4 * network.elements.size() + 16);
  for (const Element& e : network.elements)
    for (int k = 0; k < 4; ++k) fibre.try_emplace(e.points[static_cast<std::size_t>(k)], e.points[4], e.region);
  for (std::size_t s = 0; s < network.segments.size(); ++s)
    if (owner[s].chord < 0) owner[s].region = fibre.find(network.segments[s].i, network.segments[s].j);
  return owner;
}

}  // namespace fg
