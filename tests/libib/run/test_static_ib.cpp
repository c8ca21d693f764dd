// Mode "static-ib" (the paper's quasi-static IB analysis) against mode "static" (the
// structure alone, Newton) on the same network file: a clamped square membrane under a
// follower pressure. Both go through the whole pipeline (network file -> scene ->
// run_simulation -> frames); the centre deflections must agree. They cannot agree exactly:
// at rest the fluid sees only the kernel-smoothed force S F, so force components the grid
// cannot represent stay unbalanced (the residual run.json reports) and the leaky IB
// membrane lets the edge region relax differently. The difference must shrink with the grid.
// The default case runs one coarse grid; the slow case refines grid and net together
// (fibre points about h/2 apart on every grid) and prints the table of docs/validation.md.

#include "membrane_case.hpp"
#include "quad_net.hpp"

#include "network/frame_io.hpp"
#include "network/network_io.hpp"
#include "run/run_simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The case (stated choices): a 10 mm square of the paper's material (E = 5.4 MPa,
// h = 0.1 mm) at 16 kPa, ramped linearly over 5 ms, clamped by tethers 10 x the stiffest
// segment (stiff enough to hold the edge, soft enough for the explicit IB step), at the
// centre of a 20 mm periodic box of a very viscous Stokes fluid (mu = 10 Pa s, rho = 1000
// kg/m^3): the membrane's deflection mode is then about critically damped and the centre
// settles within some 10 ms after the ramp.
//
// "At rest" here means max |u| < 1 cm/s (about 1 % of the peak speed during the ramp) and
// no point moving more than 1 um per ms (4e-4 of the deflection). Tighter tolerances are not
// reached in reasonable time: the zig-zag of the element centre points against their edge
// midpoints (0.56 mm apart, under half a cell) is nearly invisible to the 4-point kernel, so
// the fluid hardly resists it and it relaxes over seconds, dragging a slow flow along
// (max |u| falls roughly like 1/t). The centre deflection it moves by less than 0.1 % per
// 50 ms (docs/validation.md "static-ib vs static").
constexpr double side = 0.01, box = 0.02, E = 5.4e6, thickness = 1e-4, pressure = 16e3;
constexpr double tether_factor = 10.0, viscosity = 10.0;

struct Config {
  int grid = 16;   // cells per box edge
  int n = 9;       // quads per membrane edge (odd: the centre is a centre point)
  double dt = 2e-5;
  double ramp = 5e-3;      // load ramp [s]
  double end = 0.1;        // the time limit [s]
  double output_every = 1e-3;
};

struct Result {
  double w_static = 0.0, w_ib = 0.0;  // centre deflections [m]
  double residual = 0.0, relative_residual = 0.0, max_speed = 0.0, t_end = 0.0;
  double seconds_static = 0.0, seconds_ib = 0.0;
  std::int64_t steps = 0;
  bool ib_ok = false, static_ok = false;
};

double centre_deflection(const fs::path& results, fg::Index centre, double z0) {
  const auto frames = fg::list_frames(results);
  return fg::read_frame(frames.back().path).points(2, centre) - z0;
}

ib::RunSummary run(const fs::path& scene_file, const fs::path& out) {
  const auto scene = ib::read_scene(scene_file);
  ib::RunOptions opt;
  opt.output_dir = out;
  opt.quiet = true;
  opt.fft_planning = ib::FftPlanning::estimate;
  return ib::run_simulation(scene, opt);
}

Result run_case(const Config& c) {
  using namespace ib::test;
  QuadNet q = build_quad_net(square_grid(side, side, c.n, c.n), E, thickness);
  double s_max = 0.0;
  for (const auto& s : q.net.segments) s_max = std::max(s_max, s.stiffness);
  clamp_boundary(q, tether_factor * s_max);
  Eigen::Index centre = 0;
  (q.net.points.colwise() - Eigen::Vector3d(side / 2, side / 2, 0)).colwise().squaredNorm().minCoeff(&centre);

  const auto dir = fresh_test_dir("static_ib_" + std::to_string(c.grid));
  fg::write_network(dir / "membrane.json", q.net);
  const double mid = box / 2;
  const json structures = json::array({{{"network", "membrane.json"}, {"translate", {mid - side / 2, mid - side / 2, mid}}}});
  const json loads = json::array({{{"type", "pressure"}, {"region", "membrane"}, {"value", pressure}, {"ramp", c.ramp}}});

  json s_static = {{"mode", "static"}, {"structures", structures}, {"loads", loads}};
  std::ofstream(dir / "static.json") << s_static.dump(2) << '\n';
  json s_ib = {{"mode", "static-ib"},
               {"structures", structures},
               {"loads", loads},
               {"fluid", {{"density", 1000.0}, {"viscosity", viscosity}, {"box", {box, box, box}},
                          {"grid", {c.grid, c.grid, c.grid}}, {"convection", false}}},
               {"time", {{"dt", c.dt}, {"end", c.end}, {"output_every", c.output_every}}},
               {"static_ib", {{"velocity_tolerance", 1e-2}, {"displacement_tolerance", 1e-6}}}};
  std::ofstream(dir / "static_ib.json") << s_ib.dump(2) << '\n';

  Result r;
  const auto a = run(dir / "static.json", dir / "static.results");
  r.static_ok = a.ok;
  EXPECT_TRUE(a.ok) << a.failure;
  r.seconds_static = a.wall_seconds;
  r.w_static = centre_deflection(dir / "static.results", centre, mid);

  const auto b = run(dir / "static_ib.json", dir / "static_ib.results");
  r.ib_ok = b.ok;
  EXPECT_TRUE(b.ok) << b.failure;
  r.seconds_ib = b.wall_seconds;
  r.w_ib = centre_deflection(dir / "static_ib.results", centre, mid);
  r.residual = b.residual;
  r.relative_residual = b.relative_residual;
  r.max_speed = b.max_speed;
  r.t_end = b.time;
  r.steps = b.steps;
  // run.json reports the settling.
  std::ifstream in(dir / "static_ib.results" / "run.json");
  const json rj = json::parse(in);
  EXPECT_EQ(rj.at("static_ib").at("converged").get<bool>(), b.ok);
  EXPECT_EQ(rj.at("static_ib").at("residual").get<double>(), b.residual);
  return r;
}

void print_header() {
  std::printf("    grid  net    h [mm]  w static [mm]  w static-ib [mm]  difference  t_rest [s]  steps  "
              "|F| [N]     |F|/|F_m|   static [s]  static-ib [s]\n");
}
void print_row(const Config& c, const Result& r) {
  std::printf("    %4d  %2dx%-2d  %6.4f  %13.6f  %16.6f  %+9.3f %%  %10.4f  %5lld  %.3e  %.3e  %10.3f  %13.2f\n",
              c.grid, c.n, c.n, 1e3 * box / c.grid, 1e3 * r.w_static, 1e3 * r.w_ib,
              100.0 * (r.w_ib / r.w_static - 1.0), r.t_end, static_cast<long long>(r.steps), r.residual,
              r.relative_residual, r.seconds_static, r.seconds_ib);
}

#ifndef IB_SLOW_CASES
TEST(StaticIb, ClampedSquareAgreesWithStatic) {
  print_header();
  const Config c;
  const Result r = run_case(c);
  print_row(c, r);
  ASSERT_TRUE(r.ib_ok && r.static_ok);
  EXPECT_GT(r.w_static, 0.0);
  // Stated tolerance at this coarse grid (h = 1.25 mm, 8 cells across the membrane):
  // 1 % (measured: +0.28 %).
  EXPECT_NEAR(r.w_ib / r.w_static, 1.0, 0.01);
  EXPECT_GT(r.t_end, c.ramp);  // at rest only under the full load
  EXPECT_GT(r.residual, 0.0);
}

// A run that is not at rest by time.end fails, says so, and keeps its last frame.
TEST(StaticIb, NotAtRestByTheEndFails) {
  const Config c;
  const auto dir = ib::test::fresh_test_dir("static_ib_short");
  using namespace ib::test;
  QuadNet q = build_quad_net(square_grid(side, side, 5, 5), E, thickness);
  clamp_boundary(q, tether_factor * q.net.segments.front().stiffness);
  fg::write_network(dir / "membrane.json", q.net);
  json s = {{"mode", "static-ib"},
            {"structures", json::array({{{"network", "membrane.json"}, {"translate", {0.005, 0.005, 0.01}}}})},
            {"loads", json::array({{{"type", "pressure"}, {"region", "membrane"}, {"value", pressure}, {"ramp", c.ramp}}})},
            {"fluid", {{"viscosity", viscosity}, {"box", {box, box, box}}, {"grid", {16, 16, 16}}, {"convection", false}}},
            {"time", {{"dt", c.dt}, {"end", 2 * c.ramp}, {"output_every", c.output_every}}}};
  std::ofstream(dir / "scene.json") << s.dump(2) << '\n';
  const auto r = run(dir / "scene.json", dir / "results");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("not at rest by time.end"), std::string::npos) << r.failure;
  EXPECT_GT(r.max_speed, 1e-5);  // the default velocity tolerance
  std::ifstream in(dir / "results" / "run.json");
  const json rj = json::parse(in);
  EXPECT_EQ(rj.at("status"), "failed");
  EXPECT_FALSE(rj.at("static_ib").at("converged").get<bool>());
  EXPECT_EQ(fg::list_frames(dir / "results").back().step, r.steps);
  EXPECT_TRUE(fs::exists(dir / "results" / "checkpoint.bin"));
}

#else
TEST(StaticIbSlow, DifferenceShrinksWithTheGrid) {
  print_header();
  std::vector<std::pair<Config, Result>> rows;
  for (const auto& [grid, n, dt] : {std::tuple{16, 9, 2e-5}, std::tuple{24, 13, 1e-5}, std::tuple{32, 17, 1e-5}}) {
    Config c;
    c.grid = grid;
    c.n = n;
    c.dt = dt;
    rows.emplace_back(c, run_case(c));
    print_row(rows.back().first, rows.back().second);
  }
  const auto diff = [](const Result& r) { return std::abs(r.w_ib / r.w_static - 1.0); };
  EXPECT_LT(diff(rows.back().second), diff(rows.front().second));
  EXPECT_LT(diff(rows.back().second), 0.005);
}
#endif

}  // namespace
