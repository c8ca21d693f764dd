// ContactPenalty: the hashed pair search finds exactly the brute-force pairs, F = -dE/dX,
// the tangent matches finite differences, and regions sharing points are not partners.
#include "forces/contact_penalty.hpp"

#include "fd_check.hpp"
#include "network/input_error.hpp"
#include "quad_net.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <utility>

namespace {

struct Cloud {
  Eigen::Matrix3Xd X;
  std::vector<fg::Index> points;
  std::vector<int> group;
};

Cloud random_cloud(int n, double box, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-box, box);  // negative coordinates too
  Cloud c;
  c.X = Eigen::Matrix3Xd::NullaryExpr(3, n, [&] { return u(rng); });
  for (int k = 0; k < n; ++k) {
    c.points.push_back(k);
    c.group.push_back(k % 3);
  }
  return c;
}

// Groups 0-1 and 1-2 in contact; 0-2 not; no contact within a group.
const std::vector<char> partners{0, 1, 0, 1, 0, 1, 0, 1, 0};

// The search hashes each group and queries it from its partner groups' points; a group may
// also be its own partner (the second table: group 0 with itself), found within its hash.
TEST(ContactPenalty, HashedPairsAreTheBruteForcePairs) {
  const Cloud c = random_cloud(2000, 1.0, 3);
  const double d = 0.08;
  const std::vector<char> with_self{1, 1, 0, 1, 0, 1, 0, 1, 0};
  for (const auto& table : {partners, with_self}) {
    const ib::ContactPenalty contact(c.points, c.group, table, {d, 1.0});
    auto found = contact.pairs(c.X);
    for (auto& [p, q] : found)
      if (p > q) std::swap(p, q);  // (not tie = minmax: its references alias p and q)
    std::sort(found.begin(), found.end());
    std::vector<std::pair<fg::Index, fg::Index>> brute;
    for (int p = 0; p < 2000; ++p)
      for (int q = p + 1; q < 2000; ++q)
        if (table[static_cast<std::size_t>(c.group[p] * 3 + c.group[q])] && (c.X.col(p) - c.X.col(q)).norm() < d)
          brute.emplace_back(p, q);
    std::printf("%zu pairs within %.2f (brute force %zu)\n", found.size(), d, brute.size());
    EXPECT_GT(brute.size(), 100u);
    EXPECT_EQ(found, brute);
  }
}

// Force = -dE/dX and tangent = finite differences of the force, on a cloud with > 5 pairs.
void expect_consistent(const ib::ContactPenalty& contact, const Cloud& c, const char* label) {
  ASSERT_GT(contact.pairs(c.X).size(), 5u);
  const double ef = ib::test::force_energy_error(contact, c.X, 0.0, 1e-7);
  const double et = ib::test::tangent_error(contact, c.X, 0.0, 1e-7);
  std::printf("%s: force vs -dE/dX %.2e, tangent vs FD %.2e\n", label, ef, et);
  EXPECT_LT(ef, 1e-6);
  EXPECT_LT(et, 1e-6);
}

TEST(ContactPenalty, ForceEnergyAndTangentAreConsistent) {
  const Cloud c = random_cloud(40, 0.3, 4);
  const ib::ContactPenalty contact(c.points, c.group, partners, {0.25, 100.0});
  expect_consistent(contact, c, "contact");
  const Eigen::Matrix3Xd F = ib::total_force(contact, c.X, 0.0);
  EXPECT_LT(F.rowwise().sum().norm(), 1e-12 * F.cwiseAbs().maxCoeff());
}

// The smooth law (static valves): F = -dE/dX, tangent = FD, and force and tangent both vanish
// at r = d (the linear law's tangent jumps there from 0 to k).
TEST(ContactPenalty, SmoothLawIsConsistentAndC1AtTheContactDistance) {
  const Cloud c = random_cloud(40, 0.3, 4);
  const double d = 0.25, k = 100.0;
  const ib::ContactPenalty contact(c.points, c.group, partners, {d, k, ib::ContactLaw::smooth});
  expect_consistent(contact, c, "smooth contact");
  // Two points of partner groups: force k (d - r)^2 / d, and the tangent -> 0 as r -> d.
  Eigen::Matrix3Xd X = Eigen::Matrix3Xd::Zero(3, 2);
  const ib::ContactPenalty pair({0, 1}, {0, 1}, partners, {d, k, ib::ContactLaw::smooth});
  for (const double r : {0.5 * d, 0.999 * d}) {
    X(0, 1) = r;
    const Eigen::Matrix3Xd F = ib::total_force(pair, X, 0.0);
    EXPECT_NEAR(F(0, 1), k * (d - r) * (d - r) / d, 1e-12);
    Eigen::SparseMatrix<double> K;
    ib::tangent_matrix(pair, X, 0.0, K);
    std::printf("  r = %.3f d: force %.3e, max |K| %.3e (k = %.0f)\n", r / d, F(0, 1), Eigen::MatrixXd(K).cwiseAbs().maxCoeff(), k);
    if (r > 0.99 * d) {
      EXPECT_LT(Eigen::MatrixXd(K).cwiseAbs().maxCoeff(), 0.01 * k);
    }
  }
}

TEST(ContactPenalty, RegionsThatShareNoPointArePartners) {
  // Two 2 x 2 grids 1 mm apart and one glued to the first along an edge.
  ib::test::QuadMesh m = ib::test::two_sheets(1e-2, 1e-2, 2, 1e-3);
  // region 2: a quad sharing the edge x = 1e-2 of region 0
  const auto n = m.nodes.cols();
  m.nodes.conservativeResize(3, n + 2);
  m.nodes.col(n) << 2e-2, 0, 0;
  m.nodes.col(n + 1) << 2e-2, 5e-3, 0;
  m.quads.push_back({2, n, n + 1, 5});
  m.region.push_back(2);
  const ib::test::QuadNet q = ib::test::build_quad_net(m, 1e6, 1e-4, {"a", "b", "c"});
  const auto contact = ib::make_region_contact(q.net, 0, {2e-3, 1.0});
  ASSERT_NE(contact, nullptr);
  bool a_b = false;
  for (const auto& [p, r] : contact->pairs(q.net.points)) {
    const double zp = q.net.points(2, p), zr = q.net.points(2, r);
    EXPECT_NE(zp, zr) << "points of touching regions a and c must not interact";
    a_b = true;
  }
  EXPECT_TRUE(a_b);
}

TEST(ContactPenalty, BadParametersAreInputErrors) {
  EXPECT_THROW(ib::ContactPenalty({0, 1}, {0, 1}, {0, 1, 1, 0}, {0.0, 1.0}), fg::InputError);
  EXPECT_THROW(ib::ContactPenalty({0, 1}, {0}, {0, 1, 1, 0}, {1.0, 1.0}), fg::InputError);
  EXPECT_THROW(ib::ContactPenalty({0, 1}, {0, 2}, {0, 1, 1, 0}, {1.0, 1.0}), fg::InputError);
  EXPECT_THROW(ib::ContactPenalty({0, 1}, {0, 1}, {0, 1, 1}, {1.0, 1.0}), fg::InputError);
}

}  // namespace
