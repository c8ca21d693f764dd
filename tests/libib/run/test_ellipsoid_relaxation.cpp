// Whole pipeline: a prestressed membrane whose rest shape is a sphere, started as an
// ellipsoid of the same volume (semi-axes 1.3 R, R/sqrt(1.3), R/sqrt(1.3)), relaxes in
// Stokes flow (a light viscous fluid: rho = 1 kg/m^3, mu = 0.01 Pa s) towards the sphere of
// the enclosed volume. Measured from the frames: the
// aspect ratio (longest / shortest semi-axis) and the enclosed volume over time.

#include "membrane_case.hpp"

#include "network/frame_io.hpp"
#include "run/run_simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

struct RelaxResult {
  double aspect0 = 0.0, aspect_end = 0.0;
  double volume_change = 0.0;   // (V_end - V_0) / V_0
  double radius_error = 0.0;    // mean radius at the end / radius of the sphere of V_end - 1
  // The aspect ratio fell at every frame until within 1 % of 1, and stayed within 1 % after
  // (near the sphere a slight overshoot of ~0.3 % decays slowly: Oh ~ 1 is not overdamped).
  bool monotone = true;
};

RelaxResult run_case(int grid, int steps, bool print) {
  ib::test::MembraneSpec spec;
  spec.n = grid / 2;
  spec.stretch = Eigen::Vector3d(1.3, 1 / std::sqrt(1.3), 1 / std::sqrt(1.3));
  const auto net = ib::test::membrane_network(spec);
  const auto dir = ib::test::fresh_test_dir("ellipsoid_" + std::to_string(grid));
  const double dt = 1e-4;
  auto j = ib::test::membrane_scene(dir, net, 0.04, grid, dt, steps * dt, (steps / 10) * dt);
  // A light viscous fluid (Ohnesorge number mu / sqrt(rho T R) ~ 1): the shape relaxes in
  // some ten milliseconds instead of oscillating for seconds as in water.
  j["fluid"]["density"] = 1.0;
  const auto summary = ib::test::run_scene(dir, j);
  const auto results = ib::test::results_dir(dir);
  EXPECT_TRUE(summary.ok) << summary.failure;

  RelaxResult r;
  const auto frames = fg::list_frames(results);
  double V0 = 0.0, previous = 1e300;
  if (print) std::printf("    grid %d:      t [s]   aspect   V/V0 - 1     mean radius / R_eq(V)\n", grid);
  for (const auto& info : frames) {
    const auto f = fg::read_frame(info.path);
    const double V = ib::test::enclosed_volume(net, f.points);
    if (V0 == 0.0) V0 = V;
    const double aspect = ib::test::aspect_ratio(f.points);
    const double R_eq = std::cbrt(3 * V / (4 * std::numbers::pi));
    const double radius = ib::test::mean_radius(f.points);
    if (print) std::printf("              %8.4f  %7.4f  %+10.3e  %8.5f\n", f.time, aspect, V / V0 - 1, radius / R_eq);
    if (info.step == 0) r.aspect0 = aspect;
    r.monotone = r.monotone && (previous > 1.01 ? aspect < previous : aspect < 1.01);
    previous = aspect;
    r.aspect_end = aspect;
    r.volume_change = V / V0 - 1;
    r.radius_error = radius / R_eq - 1;
  }
  return r;
}

#ifndef IB_SLOW_CASES
TEST(EllipsoidRelaxation, BecomesTheSphereOfItsVolume) {
  const auto r = run_case(16, 300, true);
  EXPECT_NEAR(r.aspect0, 1.3 * std::sqrt(1.3), 0.02);  // the sampled ellipsoid's semi-axis ratio
  EXPECT_TRUE(r.monotone);
  EXPECT_LT(r.aspect_end, 1.01);
  EXPECT_LT(std::abs(r.volume_change), 0.02);
  // The fibre points of a cubed sphere are not all at one radius (the sampled sphere is not
  // a perfect one): within 1 %.
  EXPECT_LT(std::abs(r.radius_error), 0.01);
}
#else
TEST(EllipsoidRelaxationSlow, RefinedGrids) {
  for (const int grid : {16, 24, 32}) {
    const auto r = run_case(grid, 600, true);
    EXPECT_TRUE(r.monotone);
    EXPECT_LT(r.aspect_end, 1.02);
    EXPECT_LT(std::abs(r.volume_change), 0.02);
  }
}
#endif

}  // namespace
