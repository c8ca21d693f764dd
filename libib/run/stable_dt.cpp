#include "run/stable_dt.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>
#include <unordered_map>

namespace ib {

StiffestSprings stiffest_springs(const fg::Network& net, const std::string& name) {
  StiffestSprings s;
  for (std::size_t k = 0; k < net.segments.size(); ++k) {
    const auto& g = net.segments[k];
    if (g.stiffness > s.segment.stiffness)
      s.segment = {fmt::format("segment {} (points {}-{}) of {}", k, g.i, g.j, name), g.stiffness};
  }
  // A beam of stiffness k_b acts like a segment of 4 k_b: on a straight chain the fastest
  // mode, (-1)^n, has the force eigenvalue 16 k_b (the stencil (1, -4, 6, -4, 1)), against
  // 4 s for segments of stiffness s.
  for (std::size_t k = 0; k < net.beams.size(); ++k) {
    const auto& b = net.beams[k];
    if (4.0 * b.stiffness > s.segment.stiffness)
      s.segment = {fmt::format("beam {} (points {}-{}-{}, as a segment of 4 k_b) of {}", k, b.i, b.k, b.j, name),
                   4.0 * b.stiffness};
  }
  for (std::size_t k = 0; k < net.tethers.size(); ++k) {
    const auto& t = net.tethers[k];
    if (t.stiffness > s.tether.stiffness)
      s.tether = {fmt::format("tether {} (point {}) of {}", k, t.point, name), t.stiffness};
  }
  return s;
}

const StiffSpring& stiffest_spring(const StiffestSprings& springs) {
  return springs.tether.stiffness > springs.segment.stiffness ? springs.tether : springs.segment;
}

StiffestSprings stiffer(const StiffestSprings& a, const StiffestSprings& b) {
  StiffestSprings s;
  s.segment = b.segment.stiffness > a.segment.stiffness ? b.segment : a.segment;
  s.tether = b.tether.stiffness > a.tether.stiffness ? b.tether : a.tether;
  const bool cell_b = b.tether_cell > a.tether_cell;
  s.tether_cell = cell_b ? b.tether_cell : a.tether_cell;
  s.tether_cell_count = cell_b ? b.tether_cell_count : a.tether_cell_count;
  s.tether_cell_what = cell_b ? b.tether_cell_what : a.tether_cell_what;
  return s;
}

void add_tether_sites(const fg::Network& net, const std::string& name, const Eigen::Matrix3d& R,
                      const Eigen::Vector3d& t, std::vector<TetherSite>& sites) {
  for (const auto& th : net.tethers) sites.push_back({R * net.points.col(th.point) + t, th.stiffness, name});
}

void tether_cells(const std::vector<TetherSite>& sites, const Eigen::Vector3d& box, const std::array<int, 3>& n,
                  StiffestSprings& springs) {
  struct Cell {
    double sum = 0.0;
    int count = 0;
    std::array<std::int64_t, 3> ijk{};
    std::set<std::string> sources;
  };
  std::unordered_map<std::int64_t, Cell> cells;
  for (const auto& site : sites) {
    std::array<std::int64_t, 3> ijk{};
    std::int64_t key = 0;
    for (int d = 0; d < 3; ++d) {
      const auto i = static_cast<std::int64_t>(std::floor(site.x[d] / box[d] * n[d]));
      ijk[std::size_t(d)] = ((i % n[d]) + n[d]) % n[d];  // periodic
      key = key * n[d] + ijk[std::size_t(d)];
    }
    Cell& c = cells[key];
    c.sum += site.stiffness;
    ++c.count;
    c.ijk = ijk;
    c.sources.insert(site.source);
  }
  springs.tether_cell = 0.0;
  springs.tether_cell_count = 0;
  springs.tether_cell_what.clear();
  for (const auto& [key, c] : cells)
    if (c.sum > springs.tether_cell) {
      springs.tether_cell = c.sum;
      springs.tether_cell_count = c.count;
      springs.tether_cell_what = fmt::format("the {} tethered points in grid cell ({}, {}, {}) of {}", c.count, c.ijk[0],
                                             c.ijk[1], c.ijk[2], fmt::join(c.sources, ", "));
    }
}

StiffestSprings scene_springs(const std::vector<PlacedNetworkRef>& networks, const Eigen::Vector3d& box,
                              const std::array<int, 3>& n) {
  StiffestSprings springs;
  std::vector<TetherSite> sites;
  for (const auto& p : networks) {
    springs = stiffer(springs, stiffest_springs(*p.net, p.name));
    add_tether_sites(*p.net, p.name, p.R, p.t, sites);
  }
  tether_cells(sites, box, n, springs);
  return springs;
}

// Measured on the prestressed cubed-sphere membrane (docs/stability.md): the largest
// stable dt divided by sqrt(rho h^3 / s), the smallest over the stiffness and grid sweeps
// (so that the estimate is at or below every measured limit), rounded down.
double inertial_constant(KernelType kernel, SpringKind kind) {
  if (kind == SpringKind::tether) {
    switch (kernel) {
      // Against s = max(stiffest tether, tether_cell). ib4: the smallest of seven tether
      // layouts and grids; the others: their one measured layout x 0.9, ib4's spread.
      case KernelType::ib4: return 5.1;
      case KernelType::ib3: return 4.3;
      case KernelType::ib6: return 5.8;
      case KernelType::bspline4: return 4.4;
    }
  }
  switch (kernel) {
    case KernelType::ib4: return 6.4;
    case KernelType::ib3: return 5.3;
    case KernelType::ib6: return 7.8;
    case KernelType::bspline4: return 5.4;
  }
  return 1.0;
}

// From the most viscous runs (dt_max >> rho h^2 / mu), rounded down. A tether gains far
// less from viscosity than mu h / s promises (measured: dt_max / (mu h / s) = 0.018 at
// mu = 1e4 Pa s), so no viscous credit is given to tethers.
double viscous_constant(KernelType kernel, SpringKind kind) {
  if (kind == SpringKind::tether) return 0.0;
  switch (kernel) {
    case KernelType::ib4: return 0.9;
    case KernelType::ib3: return 0.66;
    case KernelType::ib6: return 1.0;
    case KernelType::bspline4: return 0.7;
  }
  return 0.0;
}

namespace {

struct KindLimit {
  double dt, inertial, viscous;
};

KindLimit limit_of(double rho, double mu, double h, KernelType kernel, SpringKind kind, double s) {
  if (!(s > 0.0)) {
    const double inf = std::numeric_limits<double>::infinity();
    return {inf, inf, inf};
  }
  const double in = inertial_constant(kernel, kind) * std::sqrt(rho * h * h * h / s);
  const double vi = viscous_constant(kernel, kind) * mu * h / s;
  return {std::max(in, vi), in, vi};
}

}  // namespace

StableDt stable_dt(double rho, double mu, double h, KernelType kernel, const StiffestSprings& springs,
                   Predictor predictor) {
  const KindLimit seg = limit_of(rho, mu, h, kernel, SpringKind::segment, springs.segment.stiffness);
  const double s_tether = std::max(springs.tether.stiffness, springs.tether_cell);
  const KindLimit teth = limit_of(rho, mu, h, kernel, SpringKind::tether, s_tether);
  StableDt e;
  const bool by_tether = teth.dt < seg.dt;
  const KindLimit& L = by_tether ? teth : seg;
  e.kind = by_tether ? SpringKind::tether : SpringKind::segment;
  e.limiting = by_tether ? springs.tether : springs.segment;
  const bool cell = by_tether && springs.tether_cell > springs.tether.stiffness;
  if (cell) e.limiting = {springs.tether_cell_what, springs.tether_cell};
  e.label = !by_tether ? "the stiffest segment" : cell ? "the densest tethers" : "the stiffest tether";
  e.dt = L.dt;
  e.inertial = L.inertial;
  e.viscous = L.viscous;
  if (!std::isfinite(e.dt)) {
    e.formula = "no springs: no structural time-step limit";
    return e;
  }
  const double s = by_tether ? s_tether : e.limiting.stiffness;
  const char* kind = by_tether ? "tether" : "segment";
  const std::string note = cell ? fmt::format("; s = the {} tethered points of one grid cell together (the stiffest "
                                              "single tether: {}, {:.4g} N/m)",
                                              springs.tether_cell_count, springs.tether.what, springs.tether.stiffness)
                                : std::string();
  const auto k = to_string(kernel);
  e.formula =
      L.inertial >= L.viscous
          ? fmt::format("dt_s = C_s sqrt(rho h^3 / s) = {} x sqrt({:.4g} kg/m^3 x ({:.4g} m)^3 / {:.4g} N/m) = {:.4g} s "
                        "(C_s of a {} with kernel {}; the viscous dt_v = C_v mu h / s = {:.4g} s is smaller{})",
                        inertial_constant(kernel, e.kind), rho, h, s, L.inertial, kind, k, L.viscous, note)
          : fmt::format("dt_v = C_v mu h / s = {} x {:.4g} Pa s x {:.4g} m / {:.4g} N/m = {:.4g} s (C_v of a {} "
                        "with kernel {}; the inertial dt_s = C_s sqrt(rho h^3 / s) = {:.4g} s is smaller{})",
                        viscous_constant(kernel, e.kind), mu, h, s, L.viscous, kind, k, L.inertial, note);
  if (predictor == Predictor::extrapolate) {
    e.dt *= extrapolating_factor;
    e.formula += fmt::format(", x {} for the extrapolating predictor = {:.4g} s", extrapolating_factor, e.dt);
  }
  return e;
}

}  // namespace ib
