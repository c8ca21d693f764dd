#pragma once
// Probes over a cross-section of the tube at an axial position s: the section mean of a
// scalar (for the pressure difference across the valve) and the volume flux of the axial
// velocity through the disc r < R. Both use the node quadrature of the forcing zone
// (flow/flow_forcing.hpp) on the nodes with r < R, interpolated linearly between the two
// node planes around s.

#include "flow/tube_section.hpp"
#include "grid/field.hpp"
#include "grid/grid.hpp"

namespace ib {

class SectionProbe {
 public:
  SectionProbe(const Grid& grid, const TubeSection& tube);

  // Mean of `field` over the nodes with r < R at axial position s [m].
  double mean(const ScalarField& field, double s) const;
  // sum_{r<R} u_axis h_a h_b at axial position s [m^3/s].
  double flux(const VectorField& u, double s) const;

 private:
  double plane_sum(const ScalarField& field, double s) const;

  Grid grid_;
  TubeSection tube_;
  PlaneNodes nodes_;
};

// Pascal to mmHg (1 mmHg = 133.322 Pa).
constexpr double pa_per_mmhg = 133.322387415;

}  // namespace ib
