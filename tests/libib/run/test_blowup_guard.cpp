// The blow-up guard: unit checks of each criterion, and a deliberately unstable run (a dt
// far too large for a stiff membrane) stopped within a few steps with a message naming the
// step, the time, what blew up and the stiffest spring; the last good checkpoint is kept.

#include "run/blowup_guard.hpp"

#include "membrane_case.hpp"

#include "output/checkpoint_io.hpp"
#include "run/run_simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace {

namespace fs = std::filesystem;

TEST(BlowupGuard, EachCriterion) {
  ib::GuardSpec spec;  // max_cfl 1, growth 100 per 10 steps, bound 10 x initial
  Eigen::Matrix3Xd X = Eigen::Matrix3Xd::Zero(3, 4);
  ib::BlowupGuard g(spec, false, 1.0);
  EXPECT_FALSE(g.check_positions(X));
  X(1, 2) = std::numeric_limits<double>::quiet_NaN();
  const auto nan = g.check_positions(X);
  ASSERT_TRUE(nan);
  EXPECT_NE(nan->find("point 2"), std::string::npos) << *nan;

  EXPECT_FALSE(g.check({1, 0.1, 0.5, 0.5, 0.1, 0.8}));
  const auto cfl = g.check({2, 0.2, 5.0, 1.5, 0.1, 0.8});
  ASSERT_TRUE(cfl);
  EXPECT_NE(cfl->find("CFL"), std::string::npos);
  const auto bound = g.check({3, 0.3, 0.5, 0.5, 9.0, 2.0});
  ASSERT_TRUE(bound);
  EXPECT_NE(bound->find("energy_bound"), std::string::npos) << *bound;
  const auto inf = g.check({4, 0.4, std::numeric_limits<double>::infinity(), 0.5, 0.1, 0.8});
  ASSERT_TRUE(inf);

  // With loads there is no bound, but exponential growth is caught; a ramp's early
  // polynomial growth (steps < 4 window) is not.
  ib::BlowupGuard loaded(spec, true, 0.0);
  for (int n = 1; n <= 39; ++n) EXPECT_FALSE(loaded.check({n, 0.0, 0.0, 0.0, 0.0, 1e-9 * n * n * n * n})) << n;
  double e = 1.0;
  std::optional<std::string> growth;
  int n = 40;
  for (; n < 100 && !growth; ++n, e *= 2.0) growth = loaded.check({n, 0.0, 0.0, 0.0, e, 1.0});
  ASSERT_TRUE(growth);
  std::printf("    exponential growth (x2 per step) caught at step %d: %s\n", n - 1, growth->c_str());
  EXPECT_LT(n - 1, 40 + 12);
}

TEST(BlowupGuard, StopsAnUnstableRunNamingTheStiffestSpring) {
  ib::test::MembraneSpec spec;
  spec.n = 6;
  spec.E = 1e7;  // 1e4 times the Laplace case's stiffness ...
  const auto dir = ib::test::fresh_test_dir("unstable");
  const double dt = 1e-3;  // ... with a step 10 times larger
  auto j = ib::test::membrane_scene(dir, ib::test::membrane_network(spec), 0.04, 16, dt, 200 * dt, 10 * dt);
  j["time"]["checkpoint_every"] = 1;
  const auto scene = ib::read_scene(ib::test::write_scene(dir, j));
  ib::RunOptions opt;
  opt.quiet = true;
  opt.fft_planning = ib::FftPlanning::estimate;
  opt.output_dir = dir / "results";
  const auto s = ib::run_simulation(scene, opt);
  std::printf("    %s\n", s.failure.c_str());
  ASSERT_FALSE(s.ok);
  EXPECT_LT(s.steps, 50);
  for (const char* what : {"blow-up at step", "t = ", "stiffest spring is segment", "N/m",
                           "last good checkpoint"})
    EXPECT_NE(s.failure.find(what), std::string::npos) << what;
  // The checkpoint holds a finite state from before the blow-up.
  const auto c = ib::read_checkpoint(dir / "results" / "checkpoint.bin");
  EXPECT_LT(c.step, s.steps);
  for (const auto& [name, a] : c.arrays)
    for (const double v : a) ASSERT_TRUE(std::isfinite(v)) << name;
}

}  // namespace
