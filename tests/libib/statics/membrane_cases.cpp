#include "membrane_cases.hpp"

#include "forces/network_forces.hpp"

#include <algorithm>

namespace ib::test {

namespace {

// Tethers on the boundary, stiffness tether_factor x the stiffest segment; springs and the
// pressure on the whole membrane.
MembraneCase finish(QuadNet q, PressureSplit split, double tether_factor, const Eigen::Vector3d& centre) {
  double s_max = 0.0;
  for (const fg::Segment& s : q.net.segments) s_max = std::max(s_max, s.stiffness);
  clamp_boundary(q, tether_factor * s_max);
  MembraneCase c;
  c.forces.add(make_springs(q.net));
  c.forces.add(make_tethers(q.net));
  c.forces.add(make_pressure_load(q.net, "membrane", membrane_ramp(), PressureSide::along_normal, split));
  Eigen::Index best = 0;
  (q.net.points.colwise() - centre).colwise().squaredNorm().minCoeff(&best);
  c.centre = best;
  c.q = std::move(q);
  return c;
}

}  // namespace

MembraneCase clamped_circle(double a, int nr, int nt, PressureSplit split, double tether_factor) {
  return finish(build_quad_net(polar_disc(a, nr, nt), membrane_E, membrane_h), split, tether_factor,
                Eigen::Vector3d::Zero());
}

MembraneCase clamped_square(double L, int n, PressureSplit split, double tether_factor) {
  return finish(build_quad_net(square_grid(L, L, n, n), membrane_E, membrane_h), split, tether_factor,
                Eigen::Vector3d(L / 2, L / 2, 0));
}

}  // namespace ib::test
