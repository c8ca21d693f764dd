// Long runs (issue 8, docs/stability.md "Long runs and perturbed starts"), slow only.
// Ten mitral cycles are out of reach of a test (docs/stability.md gives the cost), so the
// same checks run on a closed membrane, where the enclosed volume is defined: the
// prestressed cubed-sphere net of membrane_case.hpp (rest lengths 0.9 x the sphere's),
// started as the ellipsoid of the same volume (semi-axes 1.1 R, R/sqrt(1.1), R/sqrt(1.1)),
// in water (rho = 1000 kg/m^3, mu = 1e-3 Pa s, Navier-Stokes with convection) on 32^3.
// Nothing in the scene format drives a closed membrane periodically (loads are ramps, the
// flow block drives a tube), so the drive is the free oscillation of the lowest shape mode
// (l = 2), period 0.51-0.57 s, damped by the water only; the run covers ten periods
// through the real driver (run_simulation), and everything is measured from its outputs:
// the frames (volume, shape) and log.txt (E_kinetic, E_elastic).
//   TenCyclesWithoutDrift   per cycle: enclosed volume, total energy at the same phase
//   PerturbedStarts         the same start with its points randomly perturbed (3 seeds,
//                           5 % and 20 % of the point spacing)
//   VolumeLossAgainstGrid   the volume loss of the sphere at rest against grid and viscosity
//                           (what the first test's drift is)

#include "membrane_case.hpp"

#include "forces/network_forces.hpp"
#include "network/frame_io.hpp"
#include "run/run_simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr double box = 0.04;       // [m], periodic
constexpr double water_mu = 1e-3;  // [Pa s]
// 0.06 x the stable estimate (0.0171 s, set by the stiffest segment): ~530 steps per
// period. Halving it changes the volume and energy at t = 0.6 s in the fifth digit.
constexpr double dt = 1e-3;
constexpr double output_every = 0.01;  // [s]: ~53 samples per period
constexpr double ten_cycles_end = 6.0;  // [s]: ten periods (0.51-0.57 s, lengthening as the prestress falls) and a margin

struct Sample {
  double t = 0.0;
  double V = 0.0;       // enclosed volume [m^3]
  double D = 0.0;       // signed deformation (deformation())
  double radius = 0.0;  // mean |X - centroid| [m]
  double E = 0.0;       // E_kinetic + E_elastic [J]
};

struct RunResult {
  bool ok = true;
  std::string failure;
  double wall = 0.0;  // [s]
  std::vector<Sample> samples;
};

// sqrt(M_xx / ((M_yy + M_zz) / 2)) - 1 of the points' second-moment tensor M: the ratio of
// the x semi-axis to the other two, less 1, for an axisymmetric ellipsoid sampled evenly;
// positive when stretched along x, negative when flattened, 0 for the sphere. Unlike the
// aspect ratio it changes sign every half period, so its zero crossings mark the phase.
double deformation(const Eigen::Matrix3Xd& X) {
  const Eigen::Vector3d o = X.rowwise().mean();  // once: inside the expression it would be redone per point
  const Eigen::Matrix3Xd Y = X.colwise() - o;
  const Eigen::Matrix3d M = Y * Y.transpose();
  return std::sqrt(2.0 * M(0, 0) / (M(1, 1) + M(2, 2))) - 1.0;
}

ib::test::MembraneSpec membrane_spec(int grid, double stretch) {
  ib::test::MembraneSpec spec;  // R = 8 mm, E = 1 kPa, h = 0.1 mm, rest lengths x 0.9
  spec.n = grid / 2;            // fibre points about h/3 apart
  spec.stretch = Eigen::Vector3d(stretch, 1 / std::sqrt(stretch), 1 / std::sqrt(stretch));
  return spec;
}

// The point spacing: the mean segment length of the unstretched sphere.
double point_spacing(const fg::Network& net, const ib::test::MembraneSpec& spec) {
  double sum = 0.0;
  for (const auto& g : net.segments) sum += g.rest_length;
  return sum / double(net.segments.size()) / spec.rest_factor;
}

// Every coordinate of every point moved by a uniform random amount in [-a, a].
void perturb(fg::Network& net, double a, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index k = 0; k < net.points.cols(); ++k)
    for (int d = 0; d < 3; ++d) net.points(d, k) += a * u(rng);
}

double elastic_energy(const fg::Network& net) { return ib::make_springs(net)->energy(net.points, 0.0); }

RunResult run_case(const fg::Network& net, const std::string& name, int grid, double mu, double end, double every) {
  const auto dir = ib::test::fresh_test_dir(name);
  auto j = ib::test::membrane_scene(dir, net, box, grid, dt, end, every);
  j["fluid"]["viscosity"] = mu;
  j["fluid"]["convection"] = true;
  const auto summary = ib::test::run_scene(dir, j);
  const auto results = ib::test::results_dir(dir);
  RunResult r;
  r.ok = summary.ok;
  r.failure = summary.failure;
  r.wall = summary.wall_seconds;
  // log.txt has one row per output (step, time, max|u|, CFL, E_kinetic, E_elastic), in
  // the order of the frames.
  std::ifstream log(results / "log.txt");
  std::string line;
  std::vector<std::pair<long long, double>> energy;
  while (std::getline(log, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    long long step = 0;
    double t = 0, speed = 0, cfl = 0, ek = 0, ee = 0;
    s >> step >> t >> speed >> cfl >> ek >> ee;
    energy.emplace_back(step, ek + ee);
  }
  const auto frames = fg::list_frames(results);
  EXPECT_EQ(frames.size(), energy.size()) << name;
  for (std::size_t i = 0; i < std::min(frames.size(), energy.size()); ++i) {
    EXPECT_EQ(frames[i].step, energy[i].first) << name;
    const auto f = fg::read_frame(frames[i].path);
    r.samples.push_back({f.time, ib::test::enclosed_volume(net, f.points), deformation(f.points),
                         ib::test::mean_radius(f.points), energy[i].second});
  }
  return r;
}

bool all_finite(const RunResult& r) {
  for (const auto& s : r.samples)
    if (!std::isfinite(s.V) || !std::isfinite(s.D) || !std::isfinite(s.radius) || !std::isfinite(s.E)) return false;
  return !r.samples.empty();
}

// The largest relative rise of the total energy from one output to the next.
double largest_energy_rise(const RunResult& r) {
  double rise = -HUGE_VAL;
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    rise = std::max(rise, (r.samples[i].E - r.samples[i - 1].E) / r.samples[i - 1].E);
  return rise;
}

// The downward zero crossings of D (linearly interpolated): the same phase of every cycle
// (a quarter period after the stretched start). The state there, interpolated likewise.
std::vector<Sample> downward_crossings(const std::vector<Sample>& s) {
  std::vector<Sample> c;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (!(s[i - 1].D >= 0.0 && s[i].D < 0.0)) continue;
    const double w = s[i - 1].D / (s[i - 1].D - s[i].D);
    const auto lerp = [&](double a, double b) { return a + w * (b - a); };
    c.push_back({lerp(s[i - 1].t, s[i].t), lerp(s[i - 1].V, s[i].V), 0.0, lerp(s[i - 1].radius, s[i].radius),
                 lerp(s[i - 1].E, s[i].E)});
  }
  return c;
}

TEST(LongRuns, TenCyclesWithoutDrift) {
  const auto spec = membrane_spec(32, 1.1);
  const auto net = ib::test::membrane_network(spec);
  const RunResult r = run_case(net, "long_ten_cycles", 32, water_mu, ten_cycles_end, output_every);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_TRUE(all_finite(r)) << "NaN or Inf in the outputs";
  const double V0 = r.samples.front().V, E0 = r.samples.front().E;
  const auto c = downward_crossings(r.samples);
  std::printf("    water, 32^3, dt = %g s, %zu outputs, wall %.1f s; V0 = %.6e m^3, E0 = %.6e J, D0 = %+.4f\n", dt,
              r.samples.size(), r.wall, V0, E0, r.samples.front().D);
  std::printf("    cycle  t_start [s]  period [s]  V/V0 - 1    dV/V0 in cycle  E [J]         E/E_prev  max|D| in cycle\n");
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double period = k + 1 < c.size() ? c[k + 1].t - c[k].t : NAN;
    const double dV = k + 1 < c.size() ? (c[k + 1].V - c[k].V) / V0 : NAN;
    double amp = 0.0;
    for (const auto& s : r.samples)
      if (s.t >= c[k].t && (k + 1 >= c.size() || s.t <= c[k + 1].t)) amp = std::max(amp, std::abs(s.D));
    std::printf("    %5zu  %11.4f  %10.4f  %+10.4e  %+14.4e  %.6e  %8.5f  %.4f\n", k, c[k].t, period, c[k].V / V0 - 1,
                dV, c[k].E, k > 0 ? c[k].E / c[k - 1].E : NAN, amp);
  }
  ASSERT_GE(c.size(), 11u) << "fewer than ten full cycles in " << ten_cycles_end << " s";
  const double loss = 1.0 - c[10].V / c[0].V;  // over the ten cycles
  const double last_cycle = (c[9].V - c[10].V) / c[0].V;
  std::printf("    volume lost over the ten cycles: %.4f of V (first cycle %.4f, last %.4f; mean %.4f per cycle)\n",
              loss, (c[0].V - c[1].V) / c[0].V, last_cycle, loss / 10);
  std::printf("    largest rise of E between outputs: %+.3e (relative)\n", largest_energy_rise(r));

  // Total energy: the membrane is passive and nothing drives the fluid, so E may only fall
  // (viscous dissipation), at every output and from cycle to cycle.
  EXPECT_LE(largest_energy_rise(r), 1e-6);  // 1e-6: the rounding of log.txt's 7 digits
  for (std::size_t k = 1; k <= 10; ++k) EXPECT_LT(c[k].E, c[k - 1].E) << "cycle " << k;
  // Volume: the IB leak (the membrane holds a Laplace jump of ~2.5 Pa, and in water the
  // interface lets fluid through: VolumeLossAgainstGrid) drains the membrane towards its
  // stress-free volume, 0.9^3 = 0.729 V0. Measured: 0.196 of V0 over the ten cycles, 0.071
  // in the first, 0.0027 in the last (the jump falls with the prestress). The bounds hold
  // that order of magnitude (a factor ~1.3 either way): a larger loss is a regression, a
  // smaller one a changed leak that docs/stability.md must then report.
  EXPECT_GT(loss, 0.15) << "the leak changed: update docs/stability.md";
  EXPECT_LT(loss, 0.25);
  EXPECT_GT(c[10].V / V0, 0.729) << "lost more than the stress-free volume";
  EXPECT_LT(last_cycle, 0.005);  // the drift slows down: 0.0027 measured
}

// The start of TenCyclesWithoutDrift with every point moved randomly: the run must stay
// finite, its total energy never exceed what it starts with (the reference's E0 plus the
// elastic energy the perturbation adds: there is no kinetic energy at t = 0), and its shape
// at the end agree with the unperturbed run's. (E_end - E_end,ref) / dE_el is the share of
// the perturbation's energy still there at the end: point-to-point modes at the spacing
// (~h/3) are nearly invisible to the kernel, so the fluid hardly damps them.
TEST(LongRuns, PerturbedStarts) {
  const auto spec = membrane_spec(32, 1.1);
  const auto net = ib::test::membrane_network(spec);
  const RunResult ref = run_case(net, "long_perturbed_reference", 32, water_mu, ten_cycles_end, output_every);
  ASSERT_TRUE(ref.ok) << ref.failure;
  ASSERT_TRUE(all_finite(ref));
  const double spacing = point_spacing(net, spec);
  const double E_el0 = elastic_energy(net);
  const Sample& ref_end = ref.samples.back();
  std::printf("    point spacing %.4e m; reference (unperturbed): E0 = %.6e J, at t = %.2f s: V/V0 = %.5f, D = %+.5f, "
              "mean radius %.6e m, E = %.4e J\n", spacing, ref.samples.front().E, ref_end.t,
              ref_end.V / ref.samples.front().V, ref_end.D, ref_end.radius, ref_end.E);
  std::printf("    amplitude  seed  dE_el(perturbation) [J]  max E / (E0_ref + dE_el)  largest rise  "
              "V_end/V_end,ref-1  D_end-D_end,ref  radius_end/ref-1  (E_end - E_end,ref) / dE_el  wall [s]\n");
  // Final-shape tolerances per amplitude: the measured spread of the three seeds (docs/
  // stability.md) with a margin of ~1.3-2. The larger perturbation stores 2.3 E0 in the
  // springs, so its membrane is under more tension and leaks more (V, radius).
  struct Tolerance {
    double fraction, V, D, radius;
  };
  for (const Tolerance tol : {Tolerance{0.05, 0.01, 0.01, 0.003}, Tolerance{0.20, 0.06, 0.01, 0.02}}) {
    const double fraction = tol.fraction;
    for (const unsigned seed : {1u, 2u, 3u}) {
      auto p = net;
      perturb(p, fraction * spacing, seed);
      const double dE = elastic_energy(p) - E_el0;
      const auto name = "long_perturbed_" + std::to_string(int(fraction * 100)) + "_" + std::to_string(seed);
      const RunResult r = run_case(p, name, 32, water_mu, ten_cycles_end, output_every);
      ASSERT_TRUE(r.ok) << name << ": " << r.failure;
      ASSERT_TRUE(all_finite(r)) << name;
      ASSERT_EQ(r.samples.size(), ref.samples.size());
      double E_max = 0.0;
      for (const auto& s : r.samples) E_max = std::max(E_max, s.E);
      const double bound = ref.samples.front().E + dE;
      const Sample& end = r.samples.back();
      const double dV = end.V / ref_end.V - 1, dD = end.D - ref_end.D, dR = end.radius / ref_end.radius - 1;
      std::printf("    %9.2f  %4u  %23.4e  %24.9f  %+12.3e  %+17.3e  %+15.3e  %+16.3e  %26.3f  %8.1f\n", fraction, seed, dE,
                  E_max / bound, largest_energy_rise(r), dV, dD, dR, (end.E - ref_end.E) / dE, r.wall);
      // log.txt carries 7 significant digits: 1e-6 is its rounding, not a tolerance on physics.
      EXPECT_LE(E_max, bound * (1 + 1e-6)) << name;
      EXPECT_LE(largest_energy_rise(r), 1e-6) << name;
      EXPECT_LT(std::abs(dV), tol.V) << name;
      EXPECT_LT(std::abs(dD), tol.D) << name;
      EXPECT_LT(std::abs(dR), tol.radius) << name;
    }
  }
}

// The sphere at rest (its own prestressed rest state, no oscillation) for 0.6 s: the volume
// it loses on three grids, in water and in a fluid 100 times as viscous.
TEST(LongRuns, VolumeLossAgainstGrid) {
  std::printf("    grid   mu [Pa s]  R/h    V(0.6 s)/V0 - 1  wall [s]\n");
  std::vector<double> viscous;
  for (const double mu : {water_mu, 0.1}) {
    for (const int grid : {24, 32, 48}) {
      const auto net = ib::test::membrane_network(membrane_spec(grid, 1.0));
      const auto name = "long_leak_" + std::to_string(grid) + (mu > water_mu ? "_viscous" : "_water");
      const RunResult r = run_case(net, name, grid, mu, 0.6, 0.1);
      ASSERT_TRUE(r.ok) << name << ": " << r.failure;
      ASSERT_TRUE(all_finite(r)) << name;
      const double dV = r.samples.back().V / r.samples.front().V - 1;
      std::printf("    %4d  %9.0e  %5.2f  %+15.4e  %8.1f\n", grid, mu, 0.008 / (box / grid), dV, r.wall);
      if (mu > water_mu) viscous.push_back(-dV);
    }
  }
  std::printf("    viscous: observed order of the loss %.2f (24 -> 32), %.2f (32 -> 48)\n",
              std::log(viscous[0] / viscous[1]) / std::log(32.0 / 24.0),
              std::log(viscous[1] / viscous[2]) / std::log(48.0 / 32.0));
  // Where viscosity dominates, the loss is the first-order IB leak: it halves from 24^3 to 48^3.
  EXPECT_GT(viscous[0], viscous[1]);
  EXPECT_GT(viscous[1], viscous[2]);
  EXPECT_LT(viscous[2] / viscous[0], 0.65);
}

}  // namespace
