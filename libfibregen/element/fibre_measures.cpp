#include "element/fibre_measures.hpp"

#include <cmath>

namespace fg {

FibreMeasures fibre_measures(const SpringState& first, const SpringState& second, double h,
                             double area) {
  FibreMeasures m;
  const double rest = first.rest_length + second.rest_length;  // l, the whole fibre
  m.stretch = (first.length + second.length) / rest;
  m.strain = m.stretch - 1;
  m.segment_stretch = {first.stretch(), second.stretch()};
  m.force = (first.force() + second.force()) / 2;
  const double fibre_area = h * area / rest;  // A~ = h A_E / l
  m.piola = std::abs(m.force) / fibre_area;
  return m;
}

}  // namespace fg
