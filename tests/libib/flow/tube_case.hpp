#pragma once
// An empty tube along z in a periodic box, driven by the forcing zone (Stokes flow): the
// shared set-up of the flow tests.

#include "flow/flow_forcing.hpp"
#include "integrators/ib_integrator.hpp"
#include "probes/section_probes.hpp"

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace ib::test {

// A waveform file with F(t) sampled at n + 1 times over one period [m^3/s].
inline std::filesystem::path write_waveform(const std::string& name, double period, int n,
                                            const std::function<double(double)>& F) {
  // The process id in the name: ctest -j runs a binary's tests in parallel processes.
  const auto file = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream out(file);
  out << "time_s,flow_m3_per_s\n";
  out.precision(17);
  for (int i = 0; i <= n; ++i) out << period * i / n << "," << F(period * i / n) << "\n";
  return file;
}

struct TubeCase {
  Grid grid;
  FlowSpec spec;
  IbParams params;
  double dt = 0.0;
};

// Box [1, 1, 1] with n^3 nodes, tube of radius R = 0.4 centred at (0.5, 0.5), rho = mu = 1,
// forcing zone over [0, 0.5) of z, dt = 5e-4 R^2 / nu (the zone's feedback lag
// (Sec. flow_forcing.hpp) is then ~ 8 nu dt / (R^2 kappa dt / rho) = 0.4 % of the flow).
inline TubeCase tube_case(int n, FlowWaveform waveform) {
  TubeCase c;
  c.grid = Grid({1.0, 1.0, 1.0}, {n, n, n});
  c.spec.tube = TubeSection{2, {0.5, 0.5}, 0.4};
  c.spec.waveform = std::move(waveform);
  c.spec.zone_centre = 0.25;
  c.spec.zone_length = 0.5;
  c.params.density = 1.0;
  c.params.viscosity = 1.0;
  c.params.convection = false;
  c.params.fft_planning = FftPlanning::estimate;
  c.dt = 5.0e-4 * 0.16;
  return c;
}

// The discrete Poiseuille profile of the zone in every plane (a divergence-free start near
// the steady state): u_z = u_max (1 - r^2/R^2) inside the tube.
inline void set_poiseuille(const Grid& g, const TubeSection& tube, double u_max, VectorField& u) {
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const double r = tube.radial_distance(g.node(i, j, k));
        u[2](i, j, k) = r < tube.radius ? u_max * (1.0 - r * r / (tube.radius * tube.radius)) : 0.0;
      }
}

// Starts from the zone's Poiseuille profile and runs `steps` steps, each followed by the
// forcing's integral-control update, as the driver does.
inline IbState run_from_poiseuille(IbIntegrator& integ, FlowForcing& forcing, const TubeCase& c, int steps) {
  IbState s = make_state(c.grid, Eigen::Matrix3Xd(3, 0));
  set_poiseuille(c.grid, c.spec.tube, forcing.u_max(0.0), s.u);
  for (int k = 0; k < steps; ++k) {
    integ.step(s, c.dt);
    forcing.update(s.t, s.u);
  }
  return s;
}

}  // namespace ib::test
