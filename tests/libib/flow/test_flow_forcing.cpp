// The forcing zone and the wall penalisation (flow/flow_forcing.hpp) in an empty tube: the
// flow rate through a section away from the zone against the prescribed F(t), and the
// pressure drop of steady Poiseuille flow against 8 mu L Q / (pi R^4) under refinement.

#include "flow/flow_forcing.hpp"
#include "probes/section_probes.hpp"
#include "tube_case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
    forcing.update(s.t, s.u);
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
    forcing.update(s.t, s.u);
    const double ratio = section.flux(s.u, 0.75) / F(s.t);
    worst = std::max(worst, std::abs(ratio - 1.0));
    if (n % 250 == 0) std::printf("  %.4f     %.5f      %.5f\n", s.t, F(s.t), ratio);
  }
  std::printf("  worst |Q/F - 1| = %.3g\n", worst);
  EXPECT_LT(worst, 0.02);
  std::filesystem::remove(file);
}

// The forcing plus a porous plug: Darcy drag f = -c u_axis over z in [0.6, 0.7) inside the
// tube, explicit like the wall, c dt / rho = 0.5.
BodyForce with_plug(const FlowForcing& forcing, const test::TubeCase& c) {
  return [&forcing, &c, nodes = plane_nodes(c.grid, c.spec.tube), drag = 0.5 * c.params.density / c.dt](
             double t, const VectorField& u, double scale, VectorField& f) {
    forcing.add(t, u, f, scale);
    for (int k = 0; k < c.grid.n[2]; ++k) {
      const double z = c.grid.h(2) * k;
      if (z < 0.6 || z >= 0.7) continue;
      for (Index o : nodes.inside) f[2][k * nodes.axial_stride + o] -= scale * drag * u[2][k * nodes.axial_stride + o];
    }
  };
}

// A resistance downstream of the zone: a porous plug (Darcy drag f = -c u over z in [0.6,
// 0.7) inside the tube, explicit like the wall: c dt / rho = 0.5). Without flux control the
// zone's proportional force holds the plug's pressure drop only with a slip of
// ~ Dp dt / (rho penalty L_zone) (flow_forcing.hpp): the zone's flux falls short of F by a
// quarter. With it the zone's flux is F to round-off in steady state. What still falls short
// downstream of the plug is the flow that bypasses it through the penalised wall (r >= R),
// which holds a pressure gradient only with a slip of dt |grad p| / rho as well: printed and
// bounded here, measured on the mitral valve in docs/validation.md ("Flux control").
TEST(FlowForcing, FluxControlHoldsTheFlowAgainstAResistance) {
  const double Q = 0.05;
  std::printf("  integral       zone Q / F   Q(z=0.85) / F   max b [m/s]  dp(0.55 - 0.8) [Pa]\n");
  double zone_on = 0.0, zone_off = 0.0, down_on = 0.0, down_off = 0.0;
  for (bool control : {false, true}) {
    auto c = tube_case(16, steady(Q));
    c.spec.zone_length = 0.125;  // two planes of 16: alpha = 1/8, as short as the examples' zones
    c.spec.integral_control = control;
    IbIntegrator integ(c.grid, c.params, {});
    FlowForcing forcing(c.grid, c.spec, c.params.density, c.dt);
    integ.set_body_force(with_plug(forcing, c));
    const IbState s = test::run_from_poiseuille(integ, forcing, c, 1000);
    const SectionProbe section(c.grid, c.spec.tube);
    const double zone = forcing.zone_flux(s.u) / Q, down = section.flux(s.u, 0.85) / Q;
    const ScalarField p = integ.pressure(s);
    const auto& b = forcing.integral();
    std::printf("  %-14s %-12.7f %-15.6f %-12.4f %.5g\n", control ? "on" : "off", zone, down,
                b.empty() ? 0.0 : *std::max_element(b.begin(), b.end()), section.mean(p, 0.55) - section.mean(p, 0.8));
    (control ? zone_on : zone_off) = zone;
    (control ? down_on : down_off) = down;
  }
  EXPECT_LT(zone_off, 0.8);  // the slip the control removes (it would pass unnoticed otherwise)
  EXPECT_NEAR(zone_on, 1.0, 1.0e-6);
  EXPECT_GT(down_on, down_off + 0.15);  // and most of it reaches the far side of the plug
}

// The back-pressure phase: from its start the zone is a pump of head p against the flow. With
// a porous plug in the loop the flow reverses and settles where the plug's resistance carries
// the head: the pressure across the zone is then p, less the zone's own small viscous drop.
TEST(FlowForcing, BackPressurePumpsAgainstTheFlowWithItsHead) {
  const double Q = 0.05, head = 50.0;  // [m^3/s], [Pa]
  auto c = tube_case(16, steady(Q));
  c.spec.zone_length = 0.125;
  const int before = 300, after = 1500;
  c.spec.back_pressure = {true, before * c.dt, head, 0.0};
  IbIntegrator integ(c.grid, c.params, {});
  FlowForcing forcing(c.grid, c.spec, c.params.density, c.dt);
  integ.set_body_force(with_plug(forcing, c));
  IbState s = test::run_from_poiseuille(integ, forcing, c, before);
  const SectionProbe section(c.grid, c.spec.tube);
  const double q_before = section.flux(s.u, 0.85) / Q;
  for (int k = 0; k < after; ++k) {
    integ.step(s, c.dt);
    forcing.update(s.t, s.u);
  }
  const double q_after = section.flux(s.u, 0.85) / Q;
  const ScalarField p = integ.pressure(s);
  // The zone covers z in [0.1875, 0.3125): the pump raises the pressure towards -z.
  const double dp_zone = section.mean(p, 0.125) - section.mean(p, 0.375);
  std::printf("  Q / F before the start %.5f, after %.5f (reversed); pressure across the zone %.4f Pa "
              "(head %.1f Pa); flux at z = 0.45 / 0.85: %.6f\n",
              q_before, q_after, dp_zone, head, section.flux(s.u, 0.45) / section.flux(s.u, 0.85));
  EXPECT_NEAR(q_before, 1.0, 1e-2);  // the zone imposed F until then (still settling after 300 steps)
  EXPECT_LT(q_after, -0.01);
  EXPECT_NEAR(dp_zone / head, 1.0, 0.05);
  EXPECT_NEAR(section.flux(s.u, 0.45) / section.flux(s.u, 0.85), 1.0, 1e-3);  // the wall still holds
  EXPECT_EQ(forcing.back_pressure(0.0), 0.0);
  EXPECT_EQ(forcing.back_pressure(s.t), head);
}

// A periodic back pressure repeats in every waveform cycle, from its start within the cycle to
// the cycle's end, ramped up after the start and down before the end; without "periodic" it
// stays on once started.
TEST(FlowForcing, PeriodicBackPressureRepeatsEveryCycle) {
  auto c = tube_case(8, FlowWaveform{{0.0, 0.75}, {1e-3, 1e-3}, true});
  c.spec.back_pressure = {true, 0.35, 100.0, 0.02, true};
  const FlowForcing periodic(c.grid, c.spec, c.params.density, c.dt);
  c.spec.back_pressure.periodic = false;
  const FlowForcing once(c.grid, c.spec, c.params.density, c.dt);
  double worst = 0.0;
  for (int cycle = 0; cycle < 10; ++cycle)
    for (double s : {0.0, 0.2, 0.3499, 0.3501, 0.355, 0.36, 0.37, 0.5, 0.72, 0.73, 0.74, 0.7499}) {  // off the switch: t carries rounding
      const double t = cycle * 0.75 + s;
      // the ramp down over the last 20 ms mirrors the ramp up after the start
      const double expected = s < 0.73 ? once.back_pressure(s) : once.back_pressure(0.35 + (0.75 - s));
      worst = std::max(worst, std::abs(periodic.back_pressure(t) - expected));
      EXPECT_EQ(periodic.pumping(t), s >= 0.35) << "t = " << t;
    }
  std::printf("  periodic back pressure: largest difference from the first cycle's %.2e Pa over 10 cycles\n", worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(periodic.back_pressure(0.36), 0.0);
  EXPECT_LT(periodic.back_pressure(0.36), 100.0);  // within the ramp
  EXPECT_NEAR(periodic.back_pressure(0.74), 50.0, 1e-9);  // halfway down
  EXPECT_NEAR(periodic.back_pressure(0.7499), 50.0 * (1.0 - std::cos(std::numbers::pi * 1e-4 / 0.02)), 1e-9);
  EXPECT_EQ(once.back_pressure(0.74), 100.0);  // one phase: no ramp down
  EXPECT_TRUE(once.pumping(0.75 + 0.1));  // one phase: on to the end of the run
  EXPECT_FALSE(periodic.pumping(0.75 + 0.1));
  c.spec.back_pressure = {true, 0.8, 100.0, 0.0, true};  // after the cycle's end
  EXPECT_THROW(FlowForcing(c.grid, c.spec, c.params.density, c.dt), std::invalid_argument);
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
    const IbState s = test::run_from_poiseuille(integ, forcing, c, 300);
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
