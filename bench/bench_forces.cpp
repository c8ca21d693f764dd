// Force models and the structure-only static solver (issues 4 and 7): springs per segment,
// their tangent assembly, pressure per element, contact pair search per point, and the
// static solve of a clamped square membrane at 16 kPa with the two linear solvers.
// Run: build/bench/bench_forces --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "forces/contact_penalty.hpp"
#include "forces/network_forces.hpp"
#include "membrane_cases.hpp"
#include "quad_net.hpp"
#include "statics/static_solver.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace {

// A clamped n x n membrane (4 n^2 segments, ~3 n^2 points) bulged into a paraboloid, so
// every spring is stretched and the forces are not zero.
struct Bulged {
  ib::test::QuadNet q;
  Eigen::Matrix3Xd X;
};

Bulged bulged(int n) {
  Bulged b{ib::test::build_quad_net(ib::test::square_grid(1e-2, 1e-2, n, n), 5.4e6, 1e-4), {}};
  b.X = b.q.net.points;
  for (Eigen::Index k = 0; k < b.X.cols(); ++k) {
    const double x = b.X(0, k) / 1e-2 - 0.5, y = b.X(1, k) / 1e-2 - 0.5;
    b.X(2, k) = 2e-3 * (1 - 4 * x * x) * (1 - 4 * y * y);
  }
  return b;
}

// Springs, points numbered as the builder makes them (element by element: neighbours close
// in memory) or randomly permuted (arg 1) to show what ordering is worth.
void BM_SpringForces(benchmark::State& state) {
  Bulged b = bulged(static_cast<int>(state.range(0)));
  std::vector<fg::Segment> segs = b.q.net.segments;
  if (state.range(1) == 1) {
    std::vector<fg::Index> perm(static_cast<std::size_t>(b.X.cols()));
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(1));
    Eigen::Matrix3Xd Xp(3, b.X.cols());
    for (std::size_t k = 0; k < perm.size(); ++k) Xp.col(perm[k]) = b.X.col(static_cast<Eigen::Index>(k));
    for (fg::Segment& s : segs) s = {perm[static_cast<std::size_t>(s.i)], perm[static_cast<std::size_t>(s.j)], s.stiffness, s.rest_length};
    b.X = Xp;
  }
  ib::SpringForces springs;
  springs.append(segs);
  Eigen::Matrix3Xd F(3, b.X.cols());
  for (auto _ : state) {
    F.setZero();
    springs.add_forces(b.X, 0.0, F);
    benchmark::DoNotOptimize(F.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(springs.size()));
  state.counters["segments"] = static_cast<double>(springs.size());
  state.counters["ns/segment"] = benchmark::Counter(static_cast<double>(springs.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SpringForces)->Args({112, 0})->Args({112, 1})->Args({354, 0})->Unit(benchmark::kMicrosecond);

void BM_SpringTangent(benchmark::State& state) {
  const Bulged b = bulged(static_cast<int>(state.range(0)));
  ib::SpringForces springs;
  springs.append(b.q.net.segments);
  Eigen::SparseMatrix<double> K;
  for (auto _ : state) {
    ib::tangent_matrix(springs, b.X, 0.0, K);
    benchmark::DoNotOptimize(K.valuePtr());
  }
  state.counters["ns/segment"] = benchmark::Counter(static_cast<double>(springs.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SpringTangent)->Arg(112)->Unit(benchmark::kMillisecond);

void BM_PressureForces(benchmark::State& state) {
  const Bulged b = bulged(static_cast<int>(state.range(0)));
  const auto load = ib::make_pressure_load(b.q.net, "membrane", {16e3, 0.0, ib::RampShape::linear},
                                           ib::PressureSide::along_normal, ib::PressureSplit::even);
  Eigen::Matrix3Xd F(3, b.X.cols());
  for (auto _ : state) {
    F.setZero();
    load->add_forces(b.X, 1.0, F);
    benchmark::DoNotOptimize(F.data());
  }
  state.counters["ns/element"] = benchmark::Counter(static_cast<double>(load->size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PressureForces)->Arg(112)->Unit(benchmark::kMicrosecond);

// Contact between two flat 40 x 40 membranes 0.15 mm apart, contact distance 0.18 mm
// (1.4 x the point spacing h/2: every point has partners), forces including the pair search.
void BM_ContactForces(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ib::test::QuadMesh m = ib::test::square_grid(1e-2, 1e-2, n, n);
  const auto n0 = m.nodes.cols();
  m.nodes.conservativeResize(3, 2 * n0);
  m.nodes.rightCols(n0) = ib::test::square_grid(1e-2, 1e-2, n, n, 1.5e-4).nodes;
  m.region.assign(m.quads.size(), 0);
  for (auto Q : ib::test::square_grid(1e-2, 1e-2, n, n).quads) {
    for (auto& k : Q) k += n0;
    m.quads.push_back(Q);
    m.region.push_back(1);
  }
  const ib::test::QuadNet q = ib::test::build_quad_net(m, 5.4e6, 1e-4, {"a", "b"});
  const auto contact = ib::make_region_contact(q.net, 0, {1.8e-4, 1e3});
  Eigen::Matrix3Xd F(3, q.net.num_points());
  for (auto _ : state) {
    F.setZero();
    contact->add_forces(q.net.points, 0.0, F);
    benchmark::DoNotOptimize(F.data());
  }
  state.counters["pairs"] = static_cast<double>(contact->pairs(q.net.points).size());
  state.counters["ns/point"] = benchmark::Counter(static_cast<double>(q.net.num_points()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactForces)->Arg(40)->Unit(benchmark::kMicrosecond);

// The whole static solve from flat: clamped square n x n at 16 kPa; arg 1 picks the solver
// (0 the LU (UMFPACK), 1 BiCGSTAB + LDLT of the symmetric part).
void BM_StaticSquare(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ib::StaticOptions o;
  o.linear_solver = state.range(1) == 0 ? ib::LinearSolver::sparse_lu : ib::LinearSolver::bicgstab_ldlt;
  int iterations = 0;
  double w = 0.0;
  long dof = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ib::test::MembraneCase c = ib::test::clamped_square(1e-2, n);
    state.ResumeTiming();
    const ib::StaticResult r = ib::solve_static(c.forces, c.q.net.points, o);
    if (!r.converged) state.SkipWithError("static solve did not converge");
    iterations = r.iterations;
    w = r.X(2, c.centre);
    dof = r.X.size();
  }
  state.counters["dof"] = static_cast<double>(dof);
  state.counters["newton_it"] = iterations;
  state.counters["w_mm"] = w * 1e3;
}
BENCHMARK(BM_StaticSquare)
    ->Args({33, 0})->Args({33, 1})->Args({65, 0})->Args({65, 1})->Args({129, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
