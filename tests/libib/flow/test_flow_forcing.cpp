// The forcing zone and the wall penalisation (flow/flow_forcing.hpp) in an empty tube: the
// flow rate through a section away from the zone against the prescribed F(t), and the
// pressure drop of steady Poiseuille flow against 8 mu L Q / (pi R^4) under refinement.

#include "flow/flow_forcing.hpp"
#include "probes/section_probes.hpp"
#include "tube_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace ib {
namespace {

using test::tube_case;

FlowWaveform steady(double Q) { return FlowWaveform{{0.0, 1.0}, {Q, Q}, true}; }

TEST(FlowForcing, DeliversTheSteadyFlowRateWithinTwoPercent) {
  const double Q = 0.05;  // [m^3/s]; u_mean = Q / (pi R^2) = 0.1 m/s
  auto c = tube_case(16, steady(Q));
  IbIntegrator integ(c.grid, c.params, {});
  FlowForcing forcing(c.grid, c.spec, c.params.density, c.dt);
  integ.set_body_force([&](double t, const VectorField& u, double scale, VectorField& f) { forcing.add(t, u, f, scale); });
  IbState s = make_state(c.grid, Eigen::Matrix3Xd(3, 0));  // at rest: the zone must start the flow
  const SectionProbe section(c.grid, c.spec.tube);
  std::printf("  t [s]      Q(z=0.75) / F\n");
  for (int n = 1; n <= 400; ++n) {
    integ.step(s, c.dt);
    if (n % 100 == 0) std::printf("  %.4f     %.5f\n", s.t, section.flux(s.u, 0.75) / Q);
  }
  const double q = section.flux(s.u, 0.75);
  EXPECT_NEAR(q / Q, 1.0, 0.02);
  // The flux is nearly the same through every plane of the tube: the penalised wall holds
  // the return path, up to a leak of O(dt / (rho kappa)) near the zone's ends.
  for (double z : {0.55, 0.65, 0.95}) {
    std::printf("  Q(z=%.2f) / Q(z=0.75) = %.5f\n", z, section.flux(s.u, z) / q);
    EXPECT_NEAR(section.flux(s.u, z) / q, 1.0, 5.0e-3) << "z = " << z;
  }
}

TEST(FlowForcing, FollowsAVaryingWaveformWithinTwoPercent) {
  // F(t) = F0 (1 + 0.8 sin(2 pi t / T)), T = 0.1 s = 2500 steps (a cardiac cycle is 10^5
  // steps): the flux follows the zone at once (incompressibility), up to the zone's lag.
  const double F0 = 0.05, T = 0.1;
  const auto F = [&](double t) { return F0 * (1.0 + 0.8 * std::sin(2.0 * std::numbers::pi * t / T)); };
  const auto file = test::write_waveform("ib_flow_sine.csv", T, 200, F);
  auto c = tube_case(16, read_flow_waveform(file, FlowUnit::cubic_metre_per_second, true));
  c.dt *= 0.5;  // halves the zone's lag (0.2 % of F at dt = 2.5e-4 R^2 / nu)
  IbIntegrator integ(c.grid, c.params, {});
  FlowForcing forcing(c.grid, c.spec, c.params.density, c.dt);
  integ.set_body_force([&](double t, const VectorField& u, double scale, VectorField& f) { forcing.add(t, u, f, scale); });
  IbState s = make_state(c.grid, Eigen::Matrix3Xd(3, 0));
  test::set_poiseuille(c.grid, c.spec.tube, forcing.u_max(0.0), s.u);
  const SectionProbe section(c.grid, c.spec.tube);
  double worst = 0.0;
  std::printf("  t [s]      F [m^3/s]    Q(z=0.75) / F(t)\n");
  for (int n = 1; n <= 2500; ++n) {  // one period
    integ.step(s, c.dt);
    const double ratio = section.flux(s.u, 0.75) / F(s.t);
    worst = std::max(worst, std::abs(ratio - 1.0));
    if (n % 250 == 0) std::printf("  %.4f     %.5f      %.5f\n", s.t, F(s.t), ratio);
  }
  std::printf("  worst |Q/F - 1| = %.3g\n", worst);
  EXPECT_LT(worst, 0.02);
  std::filesystem::remove(file);
}

// Steady Poiseuille flow: the pressure-drop probe between z = 0.6 and 0.9 against
// 8 mu L Q / (pi R^4), with Q the measured flux. The penalised wall holds the nodes with
// r >= R at rest, so the effective no-slip radius lies between the last node inside and the
// first node outside: an O(h) shift of R that changes dp by ~4 dR/R. The table shows the
// error and the fitted R_eff = (8 mu L Q / (pi dp))^{1/4} in cells. The test asserts the
// first-order bound |dp / exact - 1| <= 4 h / R (the wall within one cell of R), which
// tightens as the grid is refined, and that the error falls with h.
TEST(FlowForcing, PoiseuillePressureDropConvergesUnderRefinement) {
  const double Q = 0.05;
  std::printf("  n    R/h     Q/F        dp [Pa]     8muLQ/(piR^4)   rel. error   (R_eff-R)/h\n");
  std::vector<double> errors;
  std::vector<double> bounds;
  for (int n : {16, 24, 32, 48}) {
    auto c = tube_case(n, steady(Q));
    IbIntegrator integ(c.grid, c.params, {});
    FlowForcing forcing(c.grid, c.spec, c.params.density, c.dt);
    integ.set_body_force([&](double t, const VectorField& u, double scale, VectorField& f) { forcing.add(t, u, f, scale); });
    IbState s = make_state(c.grid, Eigen::Matrix3Xd(3, 0));
    test::set_poiseuille(c.grid, c.spec.tube, forcing.u_max(0.0), s.u);
    for (int k = 0; k < 300; ++k) integ.step(s, c.dt);
    const SectionProbe section(c.grid, c.spec.tube);
    const double q = section.flux(s.u, 0.75);
    const ScalarField p = integ.pressure(s);
    const double L = 0.3, R = c.spec.tube.radius, mu = c.params.viscosity;
    const double dp = section.mean(p, 0.6) - section.mean(p, 0.9);
    const double exact = 8.0 * mu * L * q / (std::numbers::pi * std::pow(R, 4));
    const double R_eff = std::pow(8.0 * mu * L * q / (std::numbers::pi * dp), 0.25);
    errors.push_back(std::abs(dp / exact - 1.0));
    bounds.push_back(4.0 * c.grid.h(0) / R);
    std::printf("  %-4d %-7.2f %-10.5f %-11.5g %-15.5g %-12.4f %.3f\n", n, R / c.grid.h(0), q / Q, dp,
                exact, errors.back(), (R_eff - R) / c.grid.h(0));
  }
  for (std::size_t i = 0; i < errors.size(); ++i) EXPECT_LT(errors[i], bounds[i]) << "grid " << i;
  EXPECT_LT(errors.back(), 0.6 * errors.front());  // 16 -> 48: the error falls
}

}  // namespace
}  // namespace ib
