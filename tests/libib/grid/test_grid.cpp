// The grid's geometry and layout, field storage, field operations and the thread pool.

#include "grid/field.hpp"
#include "grid/field_ops.hpp"
#include "grid/grid.hpp"
#include "grid/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace ib {
namespace {

TEST(Grid, NodeBasedLayoutXFastest) {
  const Grid g({0.04, 0.02, 0.03}, {64, 32, 24});
  EXPECT_DOUBLE_EQ(g.h(0), 0.04 / 64);
  EXPECT_DOUBLE_EQ(g.h(2), 0.03 / 24);
  EXPECT_DOUBLE_EQ(g.cell_volume(), g.h(0) * g.h(1) * g.h(2));
  EXPECT_EQ(g.size(), 64 * 32 * 24);
  EXPECT_EQ(g.index(1, 0, 0), 1);
  EXPECT_EQ(g.index(0, 1, 0), 64);
  EXPECT_EQ(g.index(0, 0, 1), 64 * 32);
  EXPECT_EQ(g.node(0, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(g.node(3, 2, 1)[1], 2 * g.h(1));
  EXPECT_EQ(g.spectral_size(), 33 * 32 * 24);
}

TEST(Grid, RejectsBadSizes) {
  EXPECT_THROW(Grid({1.0, 1.0, 1.0}, {1, 8, 8}), std::invalid_argument);
  EXPECT_THROW(Grid({1.0, 0.0, 1.0}, {8, 8, 8}), std::invalid_argument);
  EXPECT_THROW(Grid({1.0, 1.0, -2.0}, {8, 8, 8}), std::invalid_argument);
}

TEST(Fields, AlignedAndIndexedLikeTheGrid) {
  const Grid g({1.0, 2.0, 3.0}, {5, 6, 7});
  VectorField u(g, 1.5);
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(u[d].data()) % 64, 0u);
    EXPECT_EQ(u[d].size(), g.size());
  }
  u[1](2, 3, 4) = 7.0;
  EXPECT_EQ(u[1][g.index(2, 3, 4)], 7.0);
  EXPECT_EQ(u[0][g.index(2, 3, 4)], 1.5);
  VectorField v = u;
  EXPECT_EQ(u, v);
  v.fill(0.0);
  EXPECT_NE(u, v);
}

TEST(ThreadPool, RunsEveryTaskOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (int round = 0; round < 50; ++round) {
      std::vector<std::atomic<int>> hits(17);
      pool.run_tasks(17, [&](int t) { hits[std::size_t(t)]++; });
      for (auto& h : hits) EXPECT_EQ(h.load(), 1);
      std::atomic<std::int64_t> sum{0};
      pool.parallel_for(1000, [&](std::int64_t b, std::int64_t e, int) {
        for (std::int64_t i = b; i < e; ++i) sum += i;
      });
      EXPECT_EQ(sum.load(), 999 * 1000 / 2);
    }
  }
  EXPECT_THROW(ThreadPool(0), std::invalid_argument);
}

// average_in_place is the node-wise mean on any thread count, and refuses fields of
// different sizes.
TEST(FieldOps, AverageInPlaceIsTheNodeMean) {
  const Grid g({1.0, 1.0, 1.0}, {5, 3, 4});
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    VectorField a(g), b(g);
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < g.size(); ++c) {
        a[d][c] = double(c) + 0.25 * d;
        b[d][c] = 3.0 - double(c);
      }
    average_in_place(a, b, pool);
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < g.size(); ++c) EXPECT_EQ(a[d][c], 1.5 + 0.125 * d);
    EXPECT_THROW(average_in_place(a, VectorField(Grid({1.0, 1.0, 1.0}, {2, 2, 2})), pool), std::invalid_argument);
  }
}

}  // namespace
}  // namespace ib
