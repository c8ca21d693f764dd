// The IB time step as a whole: exact transport by a uniform flow, momentum conservation
// with internal forces, the momentum an external force puts in, second-order convergence in
// time of the coupled fluid-structure problem, fixed points, bit-identical restart, threads.

#include "integrators/ib_integrator.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace ib {
namespace {

// Test-only linear springs between point pairs: equal and opposite forces (internal).
class PairSprings : public ForceModel {
 public:
  struct Spring {
    Index i, j;
    double k, rest;
  };
  explicit PairSprings(std::vector<Spring> springs) : springs_(std::move(springs)) {}
  void add_forces(const Eigen::Matrix3Xd& X, double, Eigen::Matrix3Xd& F) const override {
    for (const Spring& s : springs_) {
      const Eigen::Vector3d d = X.col(s.j) - X.col(s.i);
      const double len = d.norm();
      const Eigen::Vector3d f = s.k * (len - s.rest) / len * d;
      F.col(s.i) += f;
      F.col(s.j) -= f;
    }
  }
  double energy(const Eigen::Matrix3Xd& X, double) const override {
    double e = 0.0;
    for (const Spring& s : springs_) e += 0.5 * s.k * std::pow((X.col(s.j) - X.col(s.i)).norm() - s.rest, 2);
    return e;
  }
  std::string name() const override { return "test springs"; }

 private:
  std::vector<Spring> springs_;
};

// Test-only constant external force on one point.
class PointLoad : public ForceModel {
 public:
  PointLoad(Index point, Eigen::Vector3d force) : point_(point), force_(std::move(force)) {}
  void add_forces(const Eigen::Matrix3Xd&, double, Eigen::Matrix3Xd& F) const override { F.col(point_) += force_; }
  double energy(const Eigen::Matrix3Xd&, double) const override { return 0.0; }
  std::string name() const override { return "test load"; }

 private:
  Index point_;
  Eigen::Vector3d force_;
};

const Grid grid({1.0, 0.75, 0.5}, {16, 12, 8});

IbParams test_params(bool convection = true, int threads = 1, Predictor predictor = Predictor::interpolate) {
  IbParams p;
  p.predictor = predictor;
  p.density = 1.0;
  p.viscosity = 0.05;
  p.convection = convection;
  p.threads = threads;
  p.fft_planning = FftPlanning::estimate;
  return p;
}

Eigen::Matrix3Xd random_cloud(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::Matrix3Xd X(3, n);
  for (int p = 0; p < n; ++p)
    for (int d = 0; d < 3; ++d) X(d, p) = u(rng) * grid.L[std::size_t(d)];
  return X;
}

Eigen::Vector3d momentum(const IbState& s, double rho) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int d = 0; d < 3; ++d)
    for (Index c = 0; c < s.u.size(); ++c) m[d] += s.u[d][c];
  return rho * grid.cell_volume() * m;
}

// An elliptical ring of n points in the plane z = L_z/2, springs between neighbours with
// rest lengths 0.8 of the circle's: it contracts and relaxes towards a circle.
std::pair<Eigen::Matrix3Xd, std::vector<PairSprings::Spring>> ring(int n, double k) {
  Eigen::Matrix3Xd X(3, n);
  const double R = 0.2;
  for (int p = 0; p < n; ++p) {
    const double a = 2 * std::numbers::pi * p / n;
    X.col(p) << 0.5 + 1.3 * R * std::cos(a), 0.375 + 0.8 * R * std::sin(a), 0.25;
  }
  std::vector<PairSprings::Spring> springs;
  const double rest = 0.8 * 2 * std::numbers::pi * R / n;
  for (int p = 0; p < n; ++p) springs.push_back({p, (p + 1) % n, k, rest});
  return {X, springs};
}

TEST(IbIntegrator, UniformFlowCarriesForceFreePointsExactly) {
  for (KernelType kernel : {KernelType::ib4, KernelType::ib3, KernelType::ib6, KernelType::bspline4}) {
    IbParams params = test_params(true);
    params.kernel = kernel;
    IbIntegrator integrator(grid, params, {});
    const Eigen::Vector3d V(0.3, -0.2, 0.1);
    IbState s = make_state(grid, random_cloud(300, 1));
    const Eigen::Matrix3Xd X0 = s.X;
    for (int d = 0; d < 3; ++d) s.u[d].fill(V[d]);
    const double dt = 0.01;
    for (int n = 0; n < 50; ++n) integrator.step(s, dt);
    Eigen::Matrix3Xd expected = X0;
    expected.colwise() += V * s.t;
    const double err = (s.X - expected).cwiseAbs().maxCoeff();
    double uerr = 0.0;
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < grid.size(); ++c) uerr = std::max(uerr, std::abs(s.u[d][c] - V[d]));
    fmt::print("{:>8}: uniform flow, 50 steps: max |X - (X0 + V t)| = {:.1e} m, max |u - V| = {:.1e}\n",
               to_string(kernel), err, uerr);
    EXPECT_LT(err, 1e-14);
    EXPECT_LT(uerr, 1e-15);
    EXPECT_NEAR(integrator.max_speed(s), V.norm(), 1e-15);
    EXPECT_NEAR(integrator.kinetic_energy(s) / (0.5 * V.squaredNorm() * 0.375), 1.0, 1e-12);
  }
}

TEST(IbIntegrator, InternalForcesLeaveTheFluidMomentumZero) {
  for (bool convection : {false, true}) {
    const Eigen::Matrix3Xd X = random_cloud(200, 2);
    std::vector<PairSprings::Spring> springs;
    std::mt19937 rng(3);
    std::uniform_int_distribution<Index> pick(0, 199);
    for (int q = 0; q < 400; ++q) springs.push_back({pick(rng), pick(rng), 0.01, 0.05});
    std::erase_if(springs, [](const auto& s) { return s.i == s.j; });
    PairSprings model(springs);
    IbIntegrator integrator(grid, test_params(convection), {&model});
    IbState s = make_state(grid, X);
    double worst = 0.0, scale = 0.0;
    for (int n = 0; n < 20; ++n) {
      integrator.step(s, 0.01);
      worst = std::max(worst, momentum(s, 1.0).cwiseAbs().maxCoeff());
    }
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < grid.size(); ++c) scale += std::abs(s.u[d][c]) * grid.cell_volume();
    fmt::print("internal forces, convection {}: max |total momentum| over 20 steps {:.1e} (sum |u| h^3 = {:.1e})\n",
               convection, worst, scale);
    EXPECT_GT(scale, 1e-6);
    EXPECT_LT(worst, 1e-14 * scale);
  }
}

TEST(IbIntegrator, AnExternalForceAddsMomentumFdt) {
  const Eigen::Vector3d F0(2e-3, -1e-3, 5e-4);
  PointLoad load(7, F0);
  IbIntegrator integrator(grid, test_params(true), {&load});
  IbState s = make_state(grid, random_cloud(20, 4));
  for (int n = 0; n < 10; ++n) integrator.step(s, 0.02);
  const Eigen::Vector3d P = momentum(s, 1.0);
  const double err = (P - F0 * s.t).norm() / (F0 * s.t).norm();
  fmt::print("external point force: total fluid momentum vs F t: relative error {:.1e}\n", err);
  EXPECT_LT(err, 1e-12);
}

TEST(IbIntegrator, BodyForceAddsMomentum) {
  IbIntegrator integrator(grid, test_params(true), {});
  const Eigen::Vector3d b(1.0, 0.0, -2.0);  // N/m^3
  integrator.set_body_force([&](double, const VectorField&, double scale, VectorField& f) {
    for (int d = 0; d < 3; ++d)
      for (Index c = 0; c < f.size(); ++c) f[d][c] += scale * b[d];
  });
  IbState s = make_state(grid, Eigen::Matrix3Xd(3, 0));
  for (int n = 0; n < 5; ++n) integrator.step(s, 0.1);
  const Eigen::Vector3d P = momentum(s, 1.0);
  EXPECT_LT((P - b * 0.375 * s.t).norm(), 1e-14);
}

// Self-convergence in dt of the ring's positions at T (Peskin's midpoint rule + CN/AB2),
// with either predictor.
TEST(IbIntegrator, CoupledProblemIsSecondOrderInTime) {
  for (Predictor predictor : {Predictor::interpolate, Predictor::extrapolate, Predictor::previous_weights})
    for (bool convection : {false, true}) {
      auto [X0, springs] = ring(64, 1.0);
      PairSprings model(springs);
      const double T = 0.4;
      auto run = [&](int steps) {
        IbIntegrator integrator(grid, test_params(convection, 1, predictor), {&model});
        IbState s = make_state(grid, X0);
        for (int n = 0; n < steps; ++n) integrator.step(s, T / steps);
        return s.X;
      };
      const std::vector<int> steps{10, 20, 40, 80};
      std::vector<Eigen::Matrix3Xd> X;
      for (int n : steps) X.push_back(run(n));
      const Eigen::Matrix3Xd ref = run(640);
      fmt::print("elastic ring, {} predictor, convection {}: |X(T) - X_ref(T)|_max (ref: 640 steps), "
                 "max displacement {:.3e} m\n",
                 predictor == Predictor::interpolate    ? "interpolating"
                 : predictor == Predictor::extrapolate ? "extrapolating"
                                                       : "previous-weights",
                 convection,
                 (ref - X0).cwiseAbs().maxCoeff());
      fmt::print("  {:>6} {:>12} {:>7}\n", "steps", "error", "order");
      double prev = 0.0;
      for (std::size_t i = 0; i < steps.size(); ++i) {
        const double e = (X[i] - ref).cwiseAbs().maxCoeff();
        if (i == 0) {
          fmt::print("  {:>6} {:>12.4e}\n", steps[i], e);
        } else {
          const double order = std::log2(prev / e);
          fmt::print("  {:>6} {:>12.4e} {:>7.3f}\n", steps[i], e, order);
          EXPECT_NEAR(order, 2.0, 0.2);
        }
        prev = e;
      }
    }
}

TEST(IbIntegrator, FixedPointsStayWhereTheyAre) {
  auto [X0, springs] = ring(32, 0.05);
  PairSprings model(springs);
  IbParams params = test_params(true);
  params.fixed_points = {0, 5, 17};
  IbIntegrator integrator(grid, params, {&model});
  IbState s = make_state(grid, X0);
  for (int n = 0; n < 10; ++n) integrator.step(s, 0.01);
  for (Index p : params.fixed_points) EXPECT_EQ(s.X.col(p), X0.col(p));
  EXPECT_GT((s.X.col(1) - X0.col(1)).norm(), 1e-6);
  // The springs to the fixed points are internal forces too: they move the fluid, but give it
  // no net momentum.
  EXPECT_GT(integrator.kinetic_energy(s), 1e-12);
  EXPECT_LT(momentum(s, 1.0).norm(), 1e-15);
  params.fixed_points = {32};
  IbIntegrator bad(grid, params, {&model});
  IbState t = make_state(grid, X0);
  EXPECT_THROW(bad.step(t, 0.01), std::invalid_argument);
}

TEST(IbIntegrator, RestartFromAStateIsBitIdentical) {
  for (Predictor predictor : {Predictor::interpolate, Predictor::extrapolate, Predictor::previous_weights}) {
    auto [X0, springs] = ring(48, 0.05);
    PairSprings model(springs);
    const IbParams params = test_params(true, 1, predictor);
    IbIntegrator whole(grid, params, {&model});
    IbState a = make_state(grid, X0);
    for (int n = 0; n < 12; ++n) whole.step(a, 0.01);

    IbState b = make_state(grid, X0);
    {
      IbIntegrator first(grid, params, {&model});
      for (int n = 0; n < 5; ++n) first.step(b, 0.01);
    }
    IbState copy = b;  // what a checkpoint holds
    IbIntegrator second(grid, params, {&model});
    for (int n = 0; n < 7; ++n) second.step(copy, 0.01);
    EXPECT_EQ(copy.step, a.step);
    EXPECT_EQ(copy.t, a.t);
    EXPECT_TRUE(copy.X == a.X);
    EXPECT_TRUE(copy.u == a.u);
    EXPECT_TRUE(copy.convection_prev == a.convection_prev);
    EXPECT_TRUE(copy.velocity_prev == a.velocity_prev);
    EXPECT_EQ(a.velocity_prev.cols(), predictor == Predictor::interpolate ? 0 : 48);
  }
}

TEST(IbIntegrator, TwoThreadsAgreeWithOne) {
  auto [X0, springs] = ring(400, 0.05);
  PairSprings model(springs);
  IbState one = make_state(grid, X0), two = make_state(grid, X0);
  IbIntegrator i1(grid, test_params(true, 1), {&model});
  IbIntegrator i2(grid, test_params(true, 2), {&model});
  for (int n = 0; n < 10; ++n) {
    i1.step(one, 0.01);
    i2.step(two, 0.01);
  }
  const double dx = (one.X - two.X).cwiseAbs().maxCoeff();
  fmt::print("1 vs 2 threads after 10 steps: max |dX| = {:.1e} m\n", dx);
  EXPECT_LT(dx, 1e-14);
  const PhaseTimes& t = i2.timings();
  EXPECT_EQ(t.steps, 10);
  EXPECT_GT(t.total, 0.0);
  EXPECT_NEAR(t.fft + t.spread + t.interpolate + t.weights + t.forces + t.rest, t.total, 1e-12);
}

TEST(IbIntegrator, ProbesInterpolateWithTheKernel) {
  IbIntegrator integrator(grid, test_params(true), {});
  ScalarField q(grid, 4.0);
  const Eigen::VectorXd v = integrator.interpolate(q, random_cloud(10, 5));
  for (Index p = 0; p < v.size(); ++p) EXPECT_NEAR(v[p], 4.0, 1e-14);
  VectorField u(grid, -1.0);
  const Eigen::Matrix3Xd U = integrator.interpolate(u, random_cloud(10, 6));
  EXPECT_NEAR(U.maxCoeff(), -1.0, 1e-14);
}

}  // namespace
}  // namespace ib
