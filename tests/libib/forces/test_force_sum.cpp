// ForceSum: adds forces, energies and tangents of its models; null models are skipped; a
// model without an analytic tangent makes add_tangent report false.
#include "forces/force_sum.hpp"

#include "forces/network_forces.hpp"
#include "quad_net.hpp"

#include <gtest/gtest.h>

namespace {

class NoTangent final : public ib::ForceModel {
 public:
  void add_forces(const Eigen::Matrix3Xd&, double, Eigen::Matrix3Xd& F) const override { F.array() += 1.0; }
  double energy(const Eigen::Matrix3Xd&, double) const override { return 2.0; }
  std::string name() const override { return "ones"; }
};

TEST(ForceSum, SumsModelsAndSkipsNull) {
  ib::test::QuadNet q = ib::test::build_quad_net(ib::test::square_grid(1, 1, 2, 2), 1e3, 1e-3);
  ib::test::clamp_boundary(q, 50.0);
  Eigen::Matrix3Xd X = q.net.points;
  X.row(2).setConstant(0.1);
  ib::ForceSum sum;
  auto springs = ib::make_springs(q.net);
  auto tethers = ib::make_tethers(q.net);
  const Eigen::Matrix3Xd F = ib::total_force(*springs, X, 0) + ib::total_force(*tethers, X, 0);
  const double E = springs->energy(X, 0) + tethers->energy(X, 0);
  sum.add(std::move(springs));
  sum.add(std::move(tethers));
  sum.add(nullptr);
  EXPECT_EQ(sum.models().size(), 2u);
  EXPECT_EQ(sum.name(), "springs+tethers");
  EXPECT_LT((ib::total_force(sum, X, 0) - F).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(sum.energy(X, 0), E);
  Eigen::SparseMatrix<double> K;
  EXPECT_TRUE(ib::tangent_matrix(sum, X, 0, K));
  sum.add(std::make_unique<NoTangent>());
  EXPECT_FALSE(ib::tangent_matrix(sum, X, 0, K));
  EXPECT_DOUBLE_EQ(sum.energy(X, 0), E + 2.0);
  EXPECT_EQ(ib::ForceSum{}.name(), "none");
}

TEST(ForceSum, BuildersReturnNullForEmptySets) {
  const ib::test::QuadNet q = ib::test::build_quad_net(ib::test::square_grid(1, 1, 1, 1), 1e3, 1e-3);
  EXPECT_EQ(ib::make_tethers(q.net), nullptr);  // no tethers in this network
  EXPECT_NE(ib::make_springs(q.net), nullptr);
}

}  // namespace
