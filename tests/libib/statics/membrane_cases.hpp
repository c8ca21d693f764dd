#pragma once
// Test helper: the clamped membranes of the static tests (DESIGN.md: E = 5.4 MPa,
// h = 0.1 mm, 16 kPa follower pressure) as fibre nets with their force models.

#include "forces/force_sum.hpp"
#include "forces/pressure_load.hpp"
#include "quad_net.hpp"

namespace ib::test {

inline constexpr double membrane_E = 5.4e6, membrane_h = 1e-4, membrane_p = 16e3;

struct MembraneCase {
  QuadNet q;
  ForceSum forces;
  fg::Index centre = 0;  // the point whose deflection is reported
};

// Clamped circle of radius a, polar net nr rings x nt sectors; centre = the pole point.
MembraneCase clamped_circle(double a, int nr, int nt, PressureSplit split = PressureSplit::even,
                            double tether_factor = 1e4);
// Clamped square of side L, n x n net; n odd, so the middle element's centre point is the centre.
MembraneCase clamped_square(double L, int n, PressureSplit split = PressureSplit::even,
                            double tether_factor = 1e4);

// The ramp of the tests: linear to 16 kPa over t = 1.
inline PressureRamp membrane_ramp() { return {membrane_p, 1.0, RampShape::linear}; }

}  // namespace ib::test
