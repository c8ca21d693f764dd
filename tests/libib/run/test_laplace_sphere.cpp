// Whole pipeline (network file -> scene -> ibsolve's driver -> probes.csv and frames): a
// closed spherical membrane whose rest lengths are shorter than its lengths holds a
// pressure jump. At rest the fluid balances the membrane force, so the jump between the
// probes inside and outside must match the Laplace law 2T/R, with T derived from the
// spring forces themselves (membrane_pressure_jump: sum of the inward forces over 4 pi R^2).
// The default case runs one grid; the slow case refines it and prints the rate.

#include "membrane_case.hpp"

#include "network/frame_io.hpp"
#include "run/run_simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct LaplaceResult {
  double dp_ib = 0.0;        // p_in - p_out from probes.csv, last row [Pa]
  double dp_membrane = 0.0;  // the jump the spring forces balance [Pa]
  double R = 0.0;            // mean radius [m]
  double dV_rate = 0.0;      // (V_end - V_0) / (V_0 (t_end - t_0)) [1/s]
  double seconds = 0.0;
};

std::vector<double> last_row(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<double> v;
  std::stringstream s(last);
  for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::stod(cell));
  return v;
}

LaplaceResult run_case(int grid, int steps) {
  ib::test::MembraneSpec spec;
  spec.n = grid / 2;  // fibre points about h/3 apart at every grid
  const auto net = ib::test::membrane_network(spec);
  const auto dir = ib::test::fresh_test_dir("laplace_" + std::to_string(grid));
  const double dt = 1e-4;
  const auto summary = ib::test::run_scene(dir, ib::test::membrane_scene(dir, net, 0.04, grid, dt, steps * dt, 5 * dt));
  const auto results = ib::test::results_dir(dir);
  EXPECT_TRUE(summary.ok) << summary.failure;

  LaplaceResult r;
  r.seconds = summary.wall_seconds;
  const auto row = last_row(results / "probes.csv");
  EXPECT_EQ(row.size(), 3u);
  r.dp_ib = row[1] - row[2];
  const auto frames = fg::list_frames(results);
  const auto first = fg::read_frame(frames.front().path), last = fg::read_frame(frames.back().path);
  r.dp_membrane = ib::test::membrane_pressure_jump(net, last.points);
  r.R = ib::test::mean_radius(last.points);
  const double V0 = ib::test::enclosed_volume(net, first.points);
  const double V1 = ib::test::enclosed_volume(net, last.points);
  r.dV_rate = (V1 - V0) / (V0 * (last.time - first.time));
  return r;
}

void print_header() {
  std::printf("    grid   R/h   dp_ib [Pa]  2T/R [Pa]   rel.error   T [N/m]    dV/dt/V [1/s]  wall [s]\n");
}
void print_row(int grid, const LaplaceResult& r) {
  const double h = 0.04 / grid;
  std::printf("    %4d  %5.2f  %10.5f  %10.5f  %+10.3e  %9.5f  %+12.4e  %7.2f\n", grid, r.R / h, r.dp_ib,
              r.dp_membrane, r.dp_ib / r.dp_membrane - 1, r.dp_membrane * r.R / 2, r.dV_rate, r.seconds);
}

#ifndef IB_SLOW_CASES
TEST(LaplaceSphere, PressureJumpMatchesTwoTOverR) {
  print_header();
  const auto r = run_case(24, 20);
  print_row(24, r);
  EXPECT_GT(r.dp_membrane, 0.0);
  EXPECT_NEAR(r.dp_ib / r.dp_membrane, 1.0, 0.05);
}

#else
TEST(LaplaceSphereSlow, ConvergesWithTheGrid) {
  print_header();
  std::vector<std::pair<int, LaplaceResult>> rows;
  for (const int grid : {16, 24, 32, 48}) {
    rows.emplace_back(grid, run_case(grid, 200));
    print_row(grid, rows.back().second);
  }
  std::printf("    observed order of the jump error:");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double e0 = std::abs(rows[i - 1].second.dp_ib / rows[i - 1].second.dp_membrane - 1);
    const double e1 = std::abs(rows[i].second.dp_ib / rows[i].second.dp_membrane - 1);
    std::printf("  %.2f", std::log(e0 / e1) / std::log(double(rows[i].first) / rows[i - 1].first));
  }
  std::printf("\n");
  const auto& finest = rows.back().second;
  EXPECT_NEAR(finest.dp_ib / finest.dp_membrane, 1.0, 0.03);
  EXPECT_LT(std::abs(finest.dp_ib / finest.dp_membrane - 1),
            std::abs(rows.front().second.dp_ib / rows.front().second.dp_membrane - 1));
}
#endif

}  // namespace
