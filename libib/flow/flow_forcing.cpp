#include "flow/flow_forcing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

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
  if (spec.back_pressure.active && spec.back_pressure.periodic &&
      !(spec.waveform.periodic && spec.back_pressure.start < spec.waveform.time.back()))
    throw std::invalid_argument("FlowForcing: a periodic back pressure needs a periodic waveform and a start "
                                "within its first period");
  const auto [a, b] = spec.tube.plane_axes();
  for (double r2 : nodes_.r2) shape_flux_ += (1.0 - r2) * grid.h(a) * grid.h(b);
  if (!(shape_flux_ > 0.0)) throw std::invalid_argument("FlowForcing: the tube section holds no grid node");
  zone_length_ = static_cast<double>(zone_planes_.size()) * h;
  if (spec.integral_control) {
    const double alpha = spec.penalty * static_cast<double>(zone_planes_.size()) / static_cast<double>(nodes_.planes);
    gain_ = 0.25 * std::min(alpha, 1.0);
    std::size_t n = 0;
    for_each_penalised(0.0, [&](Index, double, bool) { ++n; });
    integral_.assign(3 * n, 0.0);
  }
}

template <class Visit> void FlowForcing::for_each_penalised(double um, Visit&& visit) const {
  // Wall: every node outside the tube, every plane (penalty mode); in the zone always.
  if (spec_.wall == WallTreatment::penalty) {
    for (int p = 0; p < nodes_.planes; ++p)
      for (Index o : nodes_.outside) visit(p * nodes_.axial_stride + o, 0.0, false);
  } else {
    for (int p : zone_planes_)
      for (Index o : nodes_.outside) visit(p * nodes_.axial_stride + o, 0.0, false);
  }
  // Zone: towards the discrete-flux-normalised Poiseuille profile.
  for (int p : zone_planes_)
    for (std::size_t n = 0; n < nodes_.inside.size(); ++n)
      visit(p * nodes_.axial_stride + nodes_.inside[n], um * (1.0 - nodes_.r2[n]), true);
}

double FlowForcing::u_max(double t) const { return spec_.waveform.at(t) / shape_flux_; }

double FlowForcing::phase_time(double t) const {
  if (!spec_.back_pressure.periodic) return t;
  const double period = spec_.waveform.period(), t0 = spec_.waveform.time.front();
  return t - period * std::floor((t - t0) / period);
}

double FlowForcing::back_pressure(double t) const {
  const auto& b = spec_.back_pressure;
  if (!pumping(t)) return 0.0;
  const double phase = phase_time(t), s = phase - b.start;
  // A periodic phase also ramps down over the last `ramp` of the cycle: released at once, the
  // closed valve's leaflets, loaded by the full head, spring open into the next forward flow.
  const double to_end = b.periodic ? spec_.waveform.time.back() - phase : s + b.ramp;
  const double r = std::min(s, to_end);
  if (b.ramp <= 0.0 || r >= b.ramp) return b.value;
  return b.value * 0.5 * (1.0 - std::cos(std::numbers::pi * std::max(r, 0.0) / b.ramp));  // smooth
}

void FlowForcing::add(double t, const VectorField& u, VectorField& f, double scale) const {
  const int ax = spec_.tube.axis;
  const double k = scale * kappa_;
  // The integrator calls this at t^{n+1/2} with u^n, and the force sets u^{n+1}: aim at the
  // target of t^{n+1}.
  const bool integral = !integral_.empty();
  const bool pump = pumping(t);
  const double head = pump ? -scale * back_pressure(t) / zone_length_ : 0.0;  // [N/m^3] x scale
  std::size_t i = 0;
  for_each_penalised(u_max(t + 0.5 * dt_), [&](Index c, double target, bool zone) {
    const bool axial_free = pump && zone;  // the pump's axial force replaces the control there
    for (int d = 0; d < 3; ++d) {
      if (axial_free && d == ax) continue;
      const double b = integral ? integral_[i + std::size_t(d)] : 0.0;
      f[d][c] += k * ((d == ax ? target : 0.0) - u[d][c] + b);
    }
    if (axial_free) f[ax][c] += head;
    if (integral) i += 3;
  });
}

void FlowForcing::update(double t, const VectorField& u) {
  if (integral_.empty()) return;
  const int ax = spec_.tube.axis;
  std::size_t i = 0;
  const bool pump = pumping(t);
  for_each_penalised(u_max(t), [&](Index c, double target, bool zone) {
    for (int d = 0; d < 3; ++d)
      if (!(pump && zone && d == ax)) integral_[i + std::size_t(d)] += gain_ * ((d == ax ? target : 0.0) - u[d][c]);
    i += 3;
  });
}

void FlowForcing::restore(const std::vector<double>& b) {
  if (b.size() != integral_.size())
    throw std::invalid_argument("FlowForcing: the integral term has " + std::to_string(b.size()) + " values, the scene's flow needs " +
                                std::to_string(integral_.size()));
  integral_ = b;
}

double FlowForcing::zone_flux(const VectorField& u) const {
  const int ax = spec_.tube.axis;
  const auto [a, b] = spec_.tube.plane_axes();
  double sum = 0.0;
  for (int p : zone_planes_)
    for (Index o : nodes_.inside) sum += u[ax][p * nodes_.axial_stride + o];
  return sum * grid_.h(a) * grid_.h(b) / static_cast<double>(zone_planes_.size());
}

}  // namespace ib
