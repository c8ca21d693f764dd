// Slow validation runs (LABELS slow): the clamped membranes under refinement, for
// docs/validation.md ("Static membranes"). Run: ctest --test-dir build -R test_static_refinement
#include "membrane_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(StaticRefinement, ClampedCircle) {
  const std::vector<double> e = ib::test::circle_table({4, 8, 16, 32});
  EXPECT_LT(std::abs(e.back()), 0.005);
}

TEST(StaticRefinement, ClampedSquare) { ib::test::square_table({5, 9, 17, 33, 65}); }

TEST(StaticRefinement, EvenSplitAgainstCentreOnly) { ib::test::split_table({9, 17, 33, 65}); }

}  // namespace
