#include "probes/section_probes.hpp"

#include <cmath>

namespace ib {

SectionProbe::SectionProbe(const Grid& grid, const TubeSection& tube)
    : grid_(grid), tube_(tube), nodes_(plane_nodes(grid, tube)) {}

double SectionProbe::plane_sum(const ScalarField& field, double s) const {
  const double h = grid_.h(tube_.axis);
  const double q = s / h;
  const double k0 = std::floor(q), w = q - k0;
  const auto wrap = [&](double k) {
    const int n = nodes_.planes;
    return ((static_cast<int>(k) % n) + n) % n;
  };
  const Index base0 = wrap(k0) * nodes_.axial_stride, base1 = wrap(k0 + 1.0) * nodes_.axial_stride;
  double s0 = 0.0, s1 = 0.0;
  for (Index o : nodes_.inside) {
    s0 += field[base0 + o];
    s1 += field[base1 + o];
  }
  return (1.0 - w) * s0 + w * s1;
}

double SectionProbe::mean(const ScalarField& field, double s) const {
  return plane_sum(field, s) / static_cast<double>(nodes_.inside.size());
}

double SectionProbe::flux(const VectorField& u, double s) const {
  const auto [a, b] = tube_.plane_axes();
  return plane_sum(u[tube_.axis], s) * grid_.h(a) * grid_.h(b);
}

}  // namespace ib
