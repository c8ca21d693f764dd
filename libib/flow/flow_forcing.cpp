#include "flow/flow_forcing.hpp"

#include <cmath>
#include <stdexcept>

namespace ib {

FlowForcing::FlowForcing(const Grid& grid, const FlowSpec& spec, double density, double dt)
    : grid_(grid), spec_(spec), nodes_(plane_nodes(grid, spec.tube)), kappa_(spec.penalty * density / dt), dt_(dt) {
  const int ax = spec.tube.axis;
  const double h = grid.h(ax), L = grid.L[std::size_t(ax)];
  const double length = spec.zone_length > 0.0 ? spec.zone_length : 4.0 * h;
  // Planes whose node lies in [centre - length/2, centre + length/2), periodically.
  for (int k = 0; k < nodes_.planes; ++k) {
    double s = k * h - (spec.zone_centre - 0.5 * length);
    s -= L * std::floor(s / L);
    if (s < length) zone_planes_.push_back(k);
  }
  if (zone_planes_.empty()) throw std::invalid_argument("FlowForcing: the forcing zone holds no grid plane");
  const auto [a, b] = spec.tube.plane_axes();
  for (double r2 : nodes_.r2) shape_flux_ += (1.0 - r2) * grid.h(a) * grid.h(b);
  if (!(shape_flux_ > 0.0)) throw std::invalid_argument("FlowForcing: the tube section holds no grid node");
}

double FlowForcing::u_max(double t) const { return spec_.waveform.at(t) / shape_flux_; }

void FlowForcing::add(double t, const VectorField& u, VectorField& f, double scale) const {
  const int ax = spec_.tube.axis;
  const double k = scale * kappa_;
  const auto damp = [&](Index c) {
    for (int d = 0; d < 3; ++d) f[d][c] -= k * u[d][c];
  };
  // Wall: every node outside the tube, every plane (penalty mode); in the zone always.
  if (spec_.wall == WallTreatment::penalty) {
    for (int p = 0; p < nodes_.planes; ++p)
      for (Index o : nodes_.outside) damp(p * nodes_.axial_stride + o);
  } else {
    for (int p : zone_planes_)
      for (Index o : nodes_.outside) damp(p * nodes_.axial_stride + o);
  }
  // Zone: towards the discrete-flux-normalised Poiseuille profile. The integrator calls this
  // at t^{n+1/2} with u^n, and the force sets u^{n+1}: aim at the target of t^{n+1}.
  const double um = u_max(t + 0.5 * dt_);
  for (int p : zone_planes_)
    for (std::size_t n = 0; n < nodes_.inside.size(); ++n) {
      const Index c = p * nodes_.axial_stride + nodes_.inside[n];
      damp(c);
      f[ax][c] += k * um * (1.0 - nodes_.r2[n]);
    }
}

}  // namespace ib
