// Stability of the explicit IB scheme (issue 8, docs/stability.md). The structure is
// advanced explicitly, so a step above a limit set by the stiffest spring blows up. Each
// trial runs the prestressed cubed-sphere membrane (membrane_case.hpp), started as an
// ellipsoid with its points randomly perturbed (a seed in every mode, the grid-scale ones
// included), for N steps straight through IbIntegrator; it is stable when the blow-up guard
// (run/blowup_guard.hpp, checked every step) never fires and the total energy at the end is
// not above the initial one (a passive membrane in a viscous fluid can only lose energy).
// The largest stable dt is found by bisection in log(dt) and compared with the estimate
// max(dt_s, dt_v) of run/stable_dt.hpp.
//   default: two points of the map (stable at 0.5 x the estimate, unstable at 4 x), for a
//            segment-limited and a tether-limited membrane, with the default predictor;
//            "dt": "auto" on a scene whose explicit dt blows up
//   IB_SLOW_CASES: the map against spring stiffness, grid, kernel, viscosity and tethers
//                  (the interpolating predictor; the other two on 13 of its rows), printed as
//                  tables with the ratio dt_max / sqrt(rho h^3 / s_max).

#include "membrane_case.hpp"

#include "forces/force_sum.hpp"
#include "forces/network_forces.hpp"
#include "integrators/ib_integrator.hpp"
#include "run/blowup_guard.hpp"
#include "run/run_simulation.hpp"
#include "run/stable_dt.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

namespace {

struct Case {
  double E = 1.0e5;       // membrane modulus [Pa] (with thickness 1e-4 m)
  int grid = 16;          // cells per side of the 0.04 m box
  ib::KernelType kernel = ib::KernelType::ib4;
  double mu = 0.01;       // viscosity [Pa s]
  bool convection = false;
  double tether_factor = 0.0;  // > 0: every tether_stride-th point tethered to its start,
  int tether_stride = 4;       //      stiffness tether_factor x the stiffest segment
  int steps = 300;
  ib::Predictor predictor = ib::IbParams{}.predictor;  // the default (previous_weights)
};

constexpr double box = 0.04, rho = 1000.0;

struct Prepared {
  fg::Network net;
  double s_max = 0.0;  // the stiffest spring (segment or tether) [N/m]
  ib::StiffestSprings springs;
  double h = 0.0;
  double spacing = 0.0;  // mean rest length of the segments / rest_factor: the point spacing [m]
};

Prepared prepare(const Case& c) {
  ib::test::MembraneSpec spec;
  spec.n = 6;
  spec.E = c.E;
  spec.stretch = Eigen::Vector3d(1.15, 1.0, 0.9);
  Prepared p;
  p.net = ib::test::membrane_network(spec);
  p.net.points.colwise() += Eigen::Vector3d::Constant(box / 2);
  // Random perturbation of 5 % of the mean rest length: seeds the grid-scale modes.
  double mean_rest = 0.0;
  for (const auto& g : p.net.segments) mean_rest += g.rest_length;
  mean_rest /= double(p.net.segments.size());
  p.spacing = mean_rest / spec.rest_factor;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index k = 0; k < p.net.points.cols(); ++k)
    for (int d = 0; d < 3; ++d) p.net.points(d, k) += 0.05 * mean_rest * u(rng);
  double s_seg = 0.0;
  for (const auto& g : p.net.segments) s_seg = std::max(s_seg, g.stiffness);
  if (c.tether_factor > 0.0)
    for (Eigen::Index k = 0; k < p.net.points.cols(); k += c.tether_stride)
      p.net.tethers.push_back({k, p.net.points.col(k), c.tether_factor * s_seg});
  p.springs = ib::stiffest_springs(p.net, "membrane");
  std::vector<ib::TetherSite> sites;
  ib::add_tether_sites(p.net, "membrane", Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), sites);
  ib::tether_cells(sites, Eigen::Vector3d::Constant(box), {c.grid, c.grid, c.grid}, p.springs);
  p.s_max = std::max(p.springs.segment.stiffness, p.springs.tether.stiffness);
  p.h = box / c.grid;
  return p;
}

// sqrt(rho h^3 / s_max): the time unit of the map.
double spring_time(const Prepared& p) { return std::sqrt(rho * p.h * p.h * p.h / p.s_max); }

ib::StableDt estimate(const Case& c, const Prepared& p) {
  return ib::stable_dt(rho, c.mu, p.h, c.kernel, p.springs, c.predictor);
}

// One trial: true when N steps of dt stay stable.
bool stable(const Case& c, const Prepared& p, double dt) {
  const ib::Grid grid({box, box, box}, {c.grid, c.grid, c.grid});
  ib::IbParams params;
  params.density = rho;
  params.viscosity = c.mu;
  params.convection = c.convection;
  params.kernel = c.kernel;
  params.fft_planning = ib::FftPlanning::estimate;
  params.predictor = c.predictor;
  ib::ForceSum forces;
  forces.add(ib::make_springs(p.net));
  if (!p.net.tethers.empty()) forces.add(ib::make_tethers(p.net));
  ib::IbIntegrator integ(grid, params, {&forces});
  ib::IbState s = ib::make_state(grid, p.net.points);
  const double e0 = integ.kinetic_energy(s) + integ.elastic_energy(s);
  ib::GuardSpec spec;
  ib::BlowupGuard guard(spec, false, e0);
  double e = e0;
  for (int n = 1; n <= c.steps; ++n) {
    integ.step(s, dt);
    if (guard.check_positions(s.X)) return false;
    const double speed = integ.max_speed(s);
    const double kin = integ.kinetic_energy(s), el = integ.elastic_energy(s);
    if (guard.check({s.step, s.t, speed, speed * dt / p.h, kin, el})) return false;
    e = kin + el;
  }
  return e <= e0;
}

#ifndef IB_SLOW_CASES  // the quick tests; test_stability_slow has only the map
TEST(Stability, StableBelowTheEstimateUnstableAboveIt) {
  const Case c;  // ib4, 16^3, E = 1e5 Pa, mu = 0.01 Pa s
  const Prepared p = prepare(c);
  const auto est = estimate(c, p);
  std::printf("    s_max = %.4g N/m, h = %.4g m, sqrt(rho h^3/s_max) = %.4g s, estimate %.4g s\n    %s\n",
              p.s_max, p.h, spring_time(p), est.dt, est.formula.c_str());
  EXPECT_TRUE(stable(c, p, 0.5 * est.dt)) << "0.5 x the estimate";
  EXPECT_FALSE(stable(c, p, 4.0 * est.dt)) << "4 x the estimate";
  // Tethers 10 x the stiffest segment: the tether sets the estimate.
  Case t;
  t.tether_factor = 10.0;
  const Prepared q = prepare(t);
  const auto est_t = estimate(t, q);
  std::printf("    tethered: %s\n", est_t.formula.c_str());
  EXPECT_EQ(est_t.kind, ib::SpringKind::tether);
  EXPECT_TRUE(stable(t, q, 0.5 * est_t.dt)) << "0.5 x the estimate, tethers";
  EXPECT_FALSE(stable(t, q, 4.0 * est_t.dt)) << "4 x the estimate, tethers";
}

// The stiff membrane of test_blowup_guard: its scene's dt = 1e-3 s blows up; "dt": "auto"
// runs the same scene to the end, says what set dt, and records it in run.json.
TEST(Stability, AutoTimeStepRunsWhereTheScenesDtBlewUp) {
  ib::test::MembraneSpec spec;
  spec.n = 6;
  spec.E = 1e7;
  const auto dir = ib::test::fresh_test_dir("auto_dt");
  const double dt = 1e-3;
  auto j = ib::test::membrane_scene(dir, ib::test::membrane_network(spec), 0.04, 16, dt, 0.1, 0.01);
  ib::RunOptions opt;
  opt.quiet = true;
  opt.fft_planning = ib::FftPlanning::estimate;
  opt.output_dir = dir / "explicit";
  const auto bad = ib::run_simulation(ib::read_scene(ib::test::write_scene(dir, j)), opt);
  std::printf("    dt = %g s: %s\n", dt, bad.failure.c_str());
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.failure.find("stable estimate"), std::string::npos) << bad.failure;
  const auto run_bad = nlohmann::json::parse(std::ifstream(dir / "explicit" / "run.json"));
  EXPECT_GT(run_bad["time_step"]["dt_over_estimate"].get<double>(), 1.0);

  j["time"]["dt"] = "auto";
  const auto scene = ib::read_scene(ib::test::write_scene(dir, j));
  opt.output_dir = dir / "auto";
  const auto good = ib::run_simulation(scene, opt);
  std::printf("    auto: dt = %.4g s (%lld steps), %s\n", scene.time.dt, static_cast<long long>(good.steps),
              scene.time.dt_set_by.c_str());
  EXPECT_TRUE(good.ok) << good.failure;
  EXPECT_EQ(good.steps, scene.time.num_steps);
  EXPECT_LE(scene.time.dt, 0.5 * scene.time.dt_estimate);
  const auto run = nlohmann::json::parse(std::ifstream(dir / "auto" / "run.json"));
  const auto& ts = run["time_step"];
  EXPECT_TRUE(ts["auto"].get<bool>());
  EXPECT_EQ(ts["safety"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(ts["dt"].get<double>(), scene.time.dt);
  EXPECT_NE(ts["set_by"]["spring"].get<std::string>().find("membrane.json"), std::string::npos);
  EXPECT_EQ(run["scene"]["time"]["dt"], "auto");
}

#endif  // !IB_SLOW_CASES

#ifdef IB_SLOW_CASES
struct Limit {
  double dt = 0.0;       // largest stable dt found [s]
  double unstable = 0.0; // smallest unstable dt found [s]
  int trials = 0;
};

// Bisection in log(dt) from a bracket around `guess`, down to a ratio of 1.04.
Limit largest_stable_dt(const Case& c, const Prepared& p, double guess) {
  Limit L;
  double lo = guess, hi = guess;
  if (stable(c, p, guess)) {
    do { lo = hi; hi *= 2.0; ++L.trials; } while (stable(c, p, hi) && hi < 1e4 * guess);
  } else {
    do { hi = lo; lo /= 2.0; ++L.trials; } while (!stable(c, p, lo) && lo > 1e-4 * guess);
  }
  ++L.trials;
  while (hi / lo > 1.04) {
    const double mid = std::sqrt(lo * hi);
    ++L.trials;
    (stable(c, p, mid) ? lo : hi) = mid;
  }
  L.dt = lo;
  L.unstable = hi;
  return L;
}

const char* kname(ib::KernelType k) {
  switch (k) {
    case ib::KernelType::ib4: return "ib4";
    case ib::KernelType::ib3: return "ib3";
    case ib::KernelType::ib6: return "ib6";
    case ib::KernelType::bspline4: return "bspline4";
  }
  return "?";
}

void row(const char* sweep, const Case& c) {
  const auto t0 = std::chrono::steady_clock::now();
  const Prepared p = prepare(c);
  const double ts = spring_time(p);
  const auto est = estimate(c, p);
  const Limit L = largest_stable_dt(c, p, est.dt);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double tv = rho * p.h * p.h / c.mu;  // viscous time of a cell
  std::printf("| %s | %.3g | %.4g | %d | %.2f | %s | %.3g | %s | %.3g | %d | %.4g | %.3f | %.4g | %.4g | %.3f | %.3f | %.3g | %.3f | %d | %.1f |\n",
              sweep, c.E, p.s_max, c.grid, p.spacing / p.h, kname(c.kernel), c.mu, c.convection ? "on" : "off", c.tether_factor,
              p.springs.tether_cell_count, p.springs.tether_cell > 0 ? std::sqrt(rho * p.h * p.h * p.h / p.springs.tether_cell) : 0.0,
              L.dt / (p.springs.tether_cell > 0 ? std::sqrt(rho * p.h * p.h * p.h / std::max(p.springs.tether_cell, p.s_max)) : ts),
              ts, L.dt, L.dt / ts, L.unstable / ts, ts / tv,
              L.dt / est.dt, L.trials, secs);
  std::fflush(stdout);
  // The fitted constants are the smallest measured ratios: the estimate is stable everywhere.
  EXPECT_GE(L.dt / est.dt, 1.0) << sweep;
}

TEST(StabilityMap, PrintsTheMapAndTheEstimateIsStableOnEveryRow) {
  std::printf("| sweep | E [Pa] | s_max [N/m] | grid | spacing/h | kernel | mu [Pa s] | convection | tethers | "
              "tethers per cell | sqrt(rho h^3/s_cell) [s] | dt_max/sqrt(rho h^3/max(s, s_cell)) | "
              "sqrt(rho h^3/s) [s] | dt_max [s] | dt_max/sqrt(rho h^3/s) | dt_unstable/sqrt(.) | "
              "sqrt(rho h^3/s)/(rho h^2/mu) | dt_max/estimate | trials | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  Case base;
  base.predictor = ib::Predictor::interpolate;  // the map of docs/stability.md
  for (double E : {1e3, 1e4, 1e5, 1e6, 1e7}) { Case c = base; c.E = E; row("stiffness", c); }
  for (int n : {12, 16, 24, 32}) { Case c = base; c.grid = n; row("grid", c); }
  for (auto k : {ib::KernelType::ib3, ib::KernelType::ib4, ib::KernelType::ib6, ib::KernelType::bspline4}) {
    for (int n : {16, 32}) { Case c = base; c.kernel = k; c.grid = n; row("kernel", c); }
  }
  for (double mu : {1e-3, 1e-1, 1.0, 10.0, 100.0, 1000.0}) { Case c = base; c.mu = mu; row("viscosity", c); }
  for (double mu : {10.0, 100.0, 1000.0}) { Case c = base; c.mu = mu; c.E = 1e7; row("viscosity", c); }
  for (double f : {1.0, 10.0}) { Case c = base; c.tether_factor = f; row("tethers", c); }
  for (auto k : {ib::KernelType::ib3, ib::KernelType::ib6, ib::KernelType::bspline4}) {
    Case c = base; c.kernel = k; c.tether_factor = 10.0; row("tethers", c);
  }
  for (int n : {12, 24, 32}) { Case c = base; c.grid = n; c.tether_factor = 10.0; row("tethers", c); }
  { Case c = base; c.tether_factor = 10.0; c.mu = 1e4; row("tethers", c); }
  for (int n : {16, 32}) { Case c = base; c.grid = n; c.tether_factor = 10.0; c.tether_stride = 1; row("all tethered", c); }
  for (auto k : {ib::KernelType::ib3, ib::KernelType::ib6, ib::KernelType::bspline4}) {
    Case c = base; c.kernel = k; c.mu = 1000.0; row("viscosity", c);
  }
  { Case c = base; c.mu = 1e4; row("viscosity", c); }
  { Case c = base; c.convection = true; row("convection", c); }
  { Case c = base; c.steps = 1000; row("1000 steps", c); }
}

// The rows of the map above that the other predictors (scene key "predictor") are run on.
void predictor_rows(const char* name, ib::Predictor predictor) {
  std::printf("| sweep (%s predictor) | E [Pa] | s_max [N/m] | grid | spacing/h | kernel | mu [Pa s] | convection | tethers | "
              "tethers per cell | sqrt(rho h^3/s_cell) [s] | dt_max/sqrt(rho h^3/max(s, s_cell)) | "
              "sqrt(rho h^3/s) [s] | dt_max [s] | dt_max/sqrt(rho h^3/s) | dt_unstable/sqrt(.) | "
              "sqrt(rho h^3/s)/(rho h^2/mu) | dt_max/estimate | trials | seconds |\n", name);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  Case base;
  base.predictor = predictor;
  for (double E : {1e3, 1e5, 1e7}) { Case c = base; c.E = E; row("stiffness", c); }
  for (int n : {12, 32}) { Case c = base; c.grid = n; row("grid", c); }
  for (auto k : {ib::KernelType::ib3, ib::KernelType::ib6, ib::KernelType::bspline4}) { Case c = base; c.kernel = k; row("kernel", c); }
  for (double mu : {1.0, 1000.0}) { Case c = base; c.mu = mu; row("viscosity", c); }
  { Case c = base; c.tether_factor = 10.0; row("tethers", c); }
  { Case c = base; c.convection = true; row("convection", c); }
  { Case c = base; c.steps = 1000; row("1000 steps", c); }
}

// The extrapolating predictor: its limit measured 0.30-0.65 of the interpolating predictor's
// estimate, so its estimate carries the factor ib::extrapolating_factor; every row must be
// stable at it.
TEST(StabilityMap, ExtrapolatingPredictorRows) { predictor_rows("extrapolating", ib::Predictor::extrapolate); }

// The previous-weights predictor (U = J(X^{n-1/2}) u^n, the default): it uses the fluid's
// current velocity, so it must be stable at the interpolating predictor's own estimate (no
// factor).
TEST(StabilityMap, PreviousWeightsPredictorRows) { predictor_rows("previous-weights", ib::Predictor::previous_weights); }
#endif

}  // namespace
