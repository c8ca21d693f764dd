// The ibsolve command: exit codes (0 success, 1 bad input or blow-up, 2 bad command line),
// the default results folder, --resume through the command line, and mode "static"
// (structure only) whose equilibrium balances the pressure it was given.

#include "membrane_case.hpp"

#include "network/frame_io.hpp"
#include "element/quad_reconstruction.hpp"
#include "network/network_io.hpp"
#include "quad_net.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct ToolRun {
  int code = -1;
  std::string output;  // stdout, then stderr
  std::string errors;  // stderr alone
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// 'path', for the shell (built by appends: GCC 12's -Wrestrict misfires on "'" + s + "'").
std::string quoted(const fs::path& p) {
  std::string q(1, '\'');
  q += p.string();
  q += '\'';
  return q;
}

ToolRun ibsolve(const std::string& args, const fs::path& dir) {
  const auto out = dir / "ibsolve.out", err = dir / "ibsolve.err";
  const std::string cmd =
      std::string(IBSOLVE_EXE) + " " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  ToolRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  r.output += r.errors;
  return r;
}

class IbsolveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = "cli_";
    name += ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir = ib::test::fresh_test_dir(name);
    ib::test::MembraneSpec spec;
    spec.n = 6;
    scene = ib::test::membrane_scene(dir, ib::test::membrane_network(spec), 0.04, 16, 1e-4, 10e-4, 5e-4);
  }
  std::string scene_arg() const { return quoted(dir / "scene.json"); }

  void expect_scene_error(json s, const std::string& key) {
    ib::test::write_scene(dir, s);
    const auto r = ibsolve(scene_arg() + " --fft-planning estimate", dir);
    std::printf("    exit %d: %s", r.code, r.output.c_str());
    EXPECT_EQ(r.code, 1);
    std::string expected = "scene.json: ";  // (not "..." + key: GCC 12's -Wrestrict misfires)
    expected += key;
    EXPECT_NE(r.errors.find(expected), std::string::npos) << "not on stderr: " << r.output;
  }

  fs::path dir;
  json scene;
};

#ifndef IB_SLOW_CASES  // the quick tests; test_ibsolve_cli_slow has only the slow one
TEST_F(IbsolveCli, HelpVersionAndBadArguments) {
  auto r = ibsolve("--help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--resume"), std::string::npos);
  r = ibsolve("--version", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("ibsolve 0."), std::string::npos) << r.output;
  EXPECT_EQ(ibsolve("", dir).code, 2);
  EXPECT_EQ(ibsolve(scene_arg() + " --frobnicate", dir).code, 2);
  EXPECT_EQ(ibsolve(scene_arg() + " --threads 0", dir).code, 2);
  EXPECT_EQ(ibsolve(scene_arg() + " --fft-planning fast", dir).code, 2);
  EXPECT_FALSE(fs::exists(dir / "scene.results"));
}

TEST_F(IbsolveCli, SceneErrorsExitOneNamingFileAndKey) {
  auto s = scene;
  s["fluid"]["visocsity"] = 1;
  expect_scene_error(s, "fluid.visocsity: unknown key");
  s = scene;
  s["time"]["dt"] = "1e-4";
  expect_scene_error(s, "time.dt: expected a number");
  s = scene;
  s["structures"][0]["network"] = "absent.json";
  expect_scene_error(s, "structures[0].network: network file \"absent.json\" not found");
  s = scene;
  s["fluid"]["grid"] = {16, 0, 16};
  expect_scene_error(s, "fluid.grid[1]");
  s = scene;
  s["loads"] = json::array({{{"type", "pressure"}, {"region", "leaflet"}, {"value", 1.0}}});
  expect_scene_error(s, "loads[0].region: no network has a region \"leaflet\"");
  s = scene;
  s["structures"][0]["hold"] = "some";
  expect_scene_error(s, "structures[0].hold");
  s = scene;
  s["hold_iterations"] = 0;
  expect_scene_error(s, "hold_iterations");
  s = scene;
  s["predictor"] = "midpoint";
  expect_scene_error(s, "predictor");
  s = scene;
  s["mode"] = "static";
  s["structures"][0]["hold"] = "tethered";
  expect_scene_error(s, "structures[0].hold: points are held by direct forcing of the fluid");
  const auto r = ibsolve(quoted(dir / "missing.json"), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("missing.json: cannot open scene file"), std::string::npos) << r.output;
}

// A small clamped membrane with every 4th point tethered by a stiff (1e6 N/m) spring.
fg::Network stiff_tether_membrane() {
  ib::test::MembraneSpec spec;
  spec.n = 6;
  fg::Network net = ib::test::membrane_network(spec);
  for (fg::Index p = 0; p < net.num_points(); p += 4) net.tethers.push_back({p, net.points.col(p), 1e6});
  return net;
}

// The largest displacement between the first and the last frame of the points that are not
// tethered by stiff_tether_membrane, and of those that are (every 4th) [m].
std::pair<double, double> largest_moves(const std::vector<fg::FrameInfo>& frames, fg::Index points) {
  const auto first = fg::read_frame(frames.front().path), last = fg::read_frame(frames.back().path);
  double free = 0.0, tethered = 0.0;
  for (fg::Index p = 0; p < points; ++p) {
    const double d = (last.points.col(p) - first.points.col(p)).norm();
    double& m = p % 4 == 0 ? tethered : free;
    m = std::max(m, d);
  }
  return {free, tethered};
}

// structures[i].hold (issue 8): a membrane with every 4th point tethered by a stiff spring
// blows up at a dt 5x its stable estimate; holding the tethered points by direct forcing
// instead runs the same scene, the held points stay exactly where they are, the stable
// estimate no longer names a tether, and run.json reports the held points and their slip.
TEST_F(IbsolveCli, HeldTetheredPointsLiftTheTimeStepLimit) {
  const fg::Network net = stiff_tether_membrane();
  auto s = ib::test::membrane_scene(dir, net, 0.04, 16, 1e-4, 5e-3, 1e-3);
  auto r = ibsolve(scene_arg() + " --fft-planning estimate -q", dir);
  std::printf("    tethers, exit %d: %s", r.code, r.output.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("blow-up at step"), std::string::npos) << r.output;

  s["structures"][0]["hold"] = "tethered";
  ib::test::write_scene(dir, s);
  r = ibsolve(scene_arg() + " --fft-planning estimate -o " + quoted(dir / "held"), dir);
  std::printf("    held, exit %d: %s", r.code, r.output.c_str());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("above the stable estimate"), std::string::npos) << r.output;
  const auto run = json::parse(slurp(dir / "held" / "run.json"));
  EXPECT_EQ(run["status"], "completed");
  const std::size_t held = std::size_t((net.num_points() + 3) / 4);
  EXPECT_EQ(run["hold"]["points"], held);
  const double slip = run["hold"]["max_slip"];
  std::printf("    %zu held points, max slip %.3e m/s\n", held, slip);
  EXPECT_TRUE(std::isfinite(slip));
  const auto frames = fg::list_frames(dir / "held");
  ASSERT_GE(frames.size(), 2u);
  const auto [moved, held_moved] = largest_moves(frames, net.num_points());
  std::printf("    largest displacement: free points %.3e m, held points %.3e m\n", moved, held_moved);
  EXPECT_EQ(held_moved, 0.0);
  EXPECT_GT(moved, 0.0);
}

// "semi_implicit" (issue 8): the same membrane whose stiff tethers blow up at 5x their
// stable estimate runs when springs of 1e5 N/m and more are semi-implicit; run.json counts
// them and times their solve, and the tethered points stay closer to their anchors than the
// free points move.
TEST_F(IbsolveCli, SemiImplicitTethersLiftTheTimeStepLimit) {
  const fg::Network net = stiff_tether_membrane();
  auto s = ib::test::membrane_scene(dir, net, 0.04, 16, 1e-4, 5e-3, 1e-3);
  s["semi_implicit"] = {{"stiffer_than", 1e5}};
  ib::test::write_scene(dir, s);
  const auto r = ibsolve(scene_arg() + " --fft-planning estimate -o " + quoted(dir / "semi"), dir);
  std::printf("    semi-implicit tethers, exit %d: %s", r.code, r.output.c_str());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("above the stable estimate"), std::string::npos) << r.output;
  const auto run = json::parse(slurp(dir / "semi" / "run.json"));
  EXPECT_EQ(run["status"], "completed");
  const std::size_t tethered = std::size_t((net.num_points() + 3) / 4);
  EXPECT_EQ(run["semi_implicit"]["tethers"], tethered);
  EXPECT_EQ(run["semi_implicit"]["segments"], 0u);
  EXPECT_GT(run["timings"]["integrator"]["stiff_springs"].get<double>(), 0.0);
  const auto frames = fg::list_frames(dir / "semi");
  ASSERT_GE(frames.size(), 2u);
  const auto [moved, tether_moved] = largest_moves(frames, net.num_points());
  std::printf("    largest displacement: free points %.3e m, tethered points %.3e m\n", moved, tether_moved);
  EXPECT_TRUE(std::isfinite(moved));
  EXPECT_LT(tether_moved, moved);
}

TEST_F(IbsolveCli, BendingBeamsOfTheNetworkActInTheRun) {
  // The prestressed sphere with beams across its elements (a1-c-a3 and b1-c-b3) that are
  // curved at rest by 0.2 mm along their n (the fibres through the element centres are
  // nearly straight): they bend every element from the start, so the run must differ from
  // the same run without them, and run.json must count them.
  ib::test::MembraneSpec spec;
  spec.n = 6;
  fg::Network net = ib::test::membrane_network(spec);
  auto s = ib::test::membrane_scene(dir, net, 0.04, 16, 1e-4, 2e-3, 1e-3);
  auto r = ibsolve(scene_arg() + " --fft-planning estimate -q -o " + quoted(dir / "plain"), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const fg::Element& e : net.elements) {
    const Eigen::Vector3d curved(0.0, 0.0, 2e-4);
    net.beams.push_back({e.points[0], e.points[4], e.points[1], e.points[2], 0.05, curved});
    net.beams.push_back({e.points[2], e.points[4], e.points[3], e.points[0], 0.05, curved});
  }
  s = ib::test::membrane_scene(dir, net, 0.04, 16, 1e-4, 2e-3, 1e-3);
  r = ibsolve(scene_arg() + " --fft-planning estimate -q -o " + quoted(dir / "bent"), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto run = json::parse(slurp(dir / "bent" / "run.json"));
  EXPECT_EQ(run["structures"][0]["beams"], net.beams.size());
  const auto plain = fg::read_frame(fg::list_frames(dir / "plain").back().path);
  const auto bent = fg::read_frame(fg::list_frames(dir / "bent").back().path);
  const double differ = (plain.points - bent.points).cwiseAbs().maxCoeff();
  std::printf("    %zu beams: largest difference from the run without them %.3e m\n", net.beams.size(), differ);
  EXPECT_GT(differ, 1e-9);
}

TEST_F(IbsolveCli, RunsIntoTheDefaultFolderAndResumes) {
  auto r = ibsolve(scene_arg() + " --fft-planning estimate --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto results = dir / "scene.results";
  const auto run = json::parse(slurp(results / "run.json"));
  EXPECT_EQ(run["status"], "completed");
  EXPECT_EQ(run["steps"], 10);
  EXPECT_EQ(run["scene"]["fluid"]["grid"], json({16, 16, 16}));
  EXPECT_EQ(fg::list_frames(results).size(), 3u);
  EXPECT_EQ(slurp(results / "probes.csv").substr(0, 15), "time,p_in,p_out");

  auto s = scene;
  s["time"]["checkpoint_every"] = 4;
  ib::test::write_scene(dir, s);
  r = ibsolve(scene_arg() + " --fft-planning estimate -q -o '" + (dir / "split").string() + "' --stop-after 6", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  r = ibsolve(scene_arg() + " --fft-planning estimate -q --resume '" + (dir / "split").string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto a = fg::list_frames(results), b = fg::list_frames(dir / "split");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(slurp(a[k].path), slurp(b[k].path)) << k;
  EXPECT_EQ(slurp(results / "probes.csv"), slurp(dir / "split" / "probes.csv"));
  EXPECT_EQ(ibsolve(scene_arg() + " --resume " + quoted(dir / "nothing"), dir).code, 1);
}

// run.json records each structure's placement, and it is the one the frames hold: the first
// frame is R X + translate of the network's points (ibpost --export-network undoes it).
TEST_F(IbsolveCli, RunJsonRecordsThePlacement) {
  auto s = scene;
  s["structures"][0]["rotate"] = {{"axis", {0, 0, 1}}, {"angle_deg", 90}};
  s["structures"][0]["translate"] = {0.021, 0.019, 0.02};
  ib::test::write_scene(dir, s);
  const auto r = ibsolve(scene_arg() + " --fft-planning estimate -q -o " + quoted(dir / "placed"), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto run = json::parse(slurp(dir / "placed" / "run.json"));
  const auto& placed = run["structures"][0];
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  for (int a = 0; a < 3; ++a) {
    t[a] = placed["translate"][a].get<double>();
    for (int b = 0; b < 3; ++b) R(a, b) = placed["rotation"][a][b].get<double>();
  }
  EXPECT_EQ(t, Eigen::Vector3d(0.021, 0.019, 0.02));
  EXPECT_NEAR(R(1, 0), 1.0, 1e-15);
  EXPECT_NEAR(R(0, 1), -1.0, 1e-15);
  const fg::Network net = fg::read_network(placed["network"].get<std::string>());
  const auto frames = fg::list_frames(dir / "placed");
  ASSERT_FALSE(frames.empty());
  const fg::Frame first = fg::read_frame(frames.front().path);
  const Eigen::Matrix3Xd expected = (R * net.points).colwise() + t;
  EXPECT_LT((first.points - expected).cwiseAbs().maxCoeff(), 1e-15);

  // Placed a thousand box lengths away (a wrong translate or unit): refused at setup, naming
  // the point, with no results folder.
  s["structures"][0]["translate"] = {0.02, 0.02, 1.0e3};
  ib::test::write_scene(dir, s);
  const auto far = ibsolve(scene_arg() + " --fft-planning estimate -q -o " + quoted(dir / "far"), dir);
  EXPECT_EQ(far.code, 1);
  EXPECT_NE(far.errors.find("box lengths from the"), std::string::npos) << far.output;
  EXPECT_NE(far.errors.find("structures[0]"), std::string::npos) << far.output;
  EXPECT_FALSE(fs::exists(dir / "far"));
}

// SIGTERM (as SIGINT) stops a run after the step it arrives in: that step is checkpointed,
// run.json says "interrupted", stderr says how to go on, the exit code is 128 + 15; --resume
// then starts from exactly that step.
TEST_F(IbsolveCli, SignalStopsTheRunWithACheckpointOfItsLastStep) {
  auto s = scene;
  s["time"]["end"] = 100.0;  // 10^6 steps: the signal comes long before the end
  s["time"]["output_every"] = 1e-2;
  ib::test::write_scene(dir, s);
  const auto results = dir / "signalled";
  // Started in the background; signalled once its log shows the loop running (at most 20 s).
  const std::string script = std::string(IBSOLVE_EXE) + " " + scene_arg() + " --fft-planning estimate -q -o " +
                             quoted(results) + " > " + quoted(dir / "ibsolve.out") + " 2> " +
                             quoted(dir / "ibsolve.err") + " & pid=$!; i=0; while [ $i -lt 400 ] && [ \"$(wc -l < " +
                             quoted(results / "log.txt") + " 2>/dev/null || echo 0)\" -lt 3 ]; do sleep 0.05; " +
                             "i=$((i+1)); done; kill -TERM $pid; wait $pid; echo $? > " + quoted(dir / "code");
  ASSERT_EQ(std::system(script.c_str()), 0);
  const std::string errors = slurp(dir / "ibsolve.err");
  std::printf("    exit %s    %s", slurp(dir / "code").c_str(), errors.c_str());
  EXPECT_EQ(std::stoi(slurp(dir / "code")), 143);
  const auto run = json::parse(slurp(results / "run.json"));
  EXPECT_EQ(run["status"], "interrupted");
  const long stopped = run["steps"].get<long>();
  EXPECT_GE(stopped, 100);  // the log had its row of step 100 (after the header and step 0) before the signal
  EXPECT_NE(errors.find("stopped by signal 15 after step " + std::to_string(stopped)), std::string::npos);
  EXPECT_NE(errors.find("--resume"), std::string::npos);

  const auto r = ibsolve(scene_arg() + " --fft-planning estimate -q --resume " + quoted(results) + " --stop-after " +
                         std::to_string(stopped + 3), dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto resumed = json::parse(slurp(results / "run.json"));
  EXPECT_EQ(resumed["resumed_from_step"].get<long>(), stopped);
  EXPECT_EQ(resumed["steps"].get<long>(), stopped + 3);
}

TEST_F(IbsolveCli, BlowUpExitsOne) {
  ib::test::MembraneSpec spec;
  spec.n = 6;
  spec.E = 1e7;
  auto s = ib::test::membrane_scene(dir, ib::test::membrane_network(spec), 0.04, 16, 1e-3, 0.1, 1e-2);
  const auto r = ibsolve(scene_arg() + " --fft-planning estimate -q", dir);
  std::printf("    exit %d: %s", r.code, r.output.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("blow-up at step"), std::string::npos);
  EXPECT_NE(r.output.find("stiffest spring"), std::string::npos);
  EXPECT_EQ(json::parse(slurp(dir / "scene.results" / "run.json"))["status"], "failed");
}

// Mode "static" through the command line: a clamped square membrane under 16 kPa. At the
// equilibrium the springs' forces are internal (they sum to zero), so the tethers' reaction
// must balance the pressure's total force p sum_E A_E n_E on the deformed, rebuilt quads.
// A dt above the stable estimate (docs/stability.md) is warned about, naming the stiffest
// spring and the estimate; "dt": "auto" says what set the step.
TEST_F(IbsolveCli, TimeStepWarningAndAuto) {
  auto s = scene;  // E = 1e3 Pa membrane on 16^3: estimate 6.4 sqrt(rho h^3 / 0.256 N/m) = 0.05 s
  s["time"] = {{"dt", 0.1}, {"end", 0.2}, {"output_every", 0.1}};
  ib::test::write_scene(dir, s);
  auto r = ibsolve(scene_arg() + " --fft-planning estimate", dir);
  std::printf("    exit %d: %s", r.code, r.output.c_str());
  for (const char* what : {"time.dt = 0.1 s is above the stable estimate", "set by the stiffest segment",
                           "of membrane.json", "N/m", "\"dt\": \"auto\""})
    EXPECT_NE(r.output.find(what), std::string::npos) << what;
  s["time"] = {{"dt", "auto"}, {"end", 0.2}, {"output_every", 0.1}};
  ib::test::write_scene(dir, s);
  r = ibsolve(scene_arg() + " --fft-planning estimate", dir);
  std::printf("    exit %d: %s", r.code, r.output.c_str());
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.output.find("above the stable estimate"), std::string::npos);
  for (const char* what : {"time.dt = \"auto\": dt = ", "x the stable estimate", "set by the stiffest segment"})
    EXPECT_NE(r.output.find(what), std::string::npos) << what;
}

// A clamped square membrane of n x n quads (10 mm, E h = 540 N/m) under 16 kPa, mode "static"
// with the given "static" block, written to dir and solved by ibsolve -q; returns the net.
ib::test::QuadNet solve_clamped_membrane(const fs::path& dir, int n, const json& statics) {
  ib::test::QuadNet q = ib::test::build_quad_net(ib::test::square_grid(0.01, 0.01, n, n), 5.4e6, 1e-4);
  ib::test::clamp_boundary(q, 1e4);
  fg::write_network(dir / "membrane.json", q.net);
  json s = {{"mode", "static"},
            {"structures", json::array({{{"network", "membrane.json"}}})},
            {"loads", json::array({{{"type", "pressure"}, {"region", "membrane"}, {"value", 16000.0},
                                    {"ramp", 1.0}, {"side", "along-normal"}}})}};
  if (!statics.is_null()) s["static"] = statics;
  ib::test::write_scene(dir, s);
  const auto r = ibsolve(quoted(dir / "scene.json") + " -q", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  return q;
}

TEST_F(IbsolveCli, StaticModeBalancesThePressure) {
  const double p = 16000.0;
  const ib::test::QuadNet q = solve_clamped_membrane(dir, 10, json());
  ASSERT_FALSE(HasFailure());
  const auto results = dir / "scene.results";
  const auto run = json::parse(slurp(results / "run.json"));
  EXPECT_EQ(run["status"], "completed");
  const auto frames = fg::list_frames(results);
  ASSERT_EQ(frames.size(), 2u);
  const Eigen::Matrix3Xd X = fg::read_frame(frames.back().path).points;
  Eigen::Vector3d pressure = Eigen::Vector3d::Zero(), reaction = Eigen::Vector3d::Zero();
  for (const auto& e : q.net.elements) {
    const auto& k = e.points;
    const fg::ElementPoints fp{X.col(k[0]), X.col(k[1]), X.col(k[2]), X.col(k[3]), X.col(k[4])};
    pressure += p * fg::quad_vector_area(fg::reconstruct_quad(fp, e.recon));
  }
  for (const auto& t : q.net.tethers) reaction += t.stiffness * (t.anchor - X.col(t.point));
  const double deflection = X.row(2).maxCoeff();
  const double imbalance = (pressure + reaction).norm() / pressure.norm();
  std::printf("    static: %d Newton iterations, residual %.3e N; max deflection %.4f mm; pressure force "
              "%.6e N, tether reaction %.6e N, imbalance %.2e\n",
              run["static"]["iterations"].get<int>(), run["static"]["residual"].get<double>(),
              deflection * 1e3, pressure.z(), reaction.z(), imbalance);
  EXPECT_GT(deflection, 1e-4);  // "along-normal" with normals +z bulges the membrane up
  EXPECT_LT(imbalance, 1e-6);
}

// Mode "static" with the ptc method writes its step trace, ptc.csv (docs/results-format.md):
// one row per pseudo-time step tried, the accepted ones counted as run.json counts them, the
// last at run.json's residual.
TEST_F(IbsolveCli, StaticPtcWritesTheStepTrace) {
  solve_clamped_membrane(dir, 8, {{"method", "ptc"}});
  ASSERT_FALSE(HasFailure());
  const auto results = dir / "scene.results";
  const auto run = json::parse(slurp(results / "run.json"));
  std::istringstream csv(slurp(results / "ptc.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "attempt,accepted,dtau,residual,longest_move,fastest_point,move_limit,krylov_iterations,lu,outcome");
  int rows = 0, accepted = 0;
  std::string last;
  while (std::getline(csv, line)) {
    ++rows;
    accepted += line.ends_with(",accepted");
    EXPECT_TRUE(line.starts_with(std::to_string(rows) + ",")) << line;
    last = line;
  }
  std::printf("    ptc.csv: %d rows, %d accepted; last: %s\n", rows, accepted, last.c_str());
  EXPECT_EQ(accepted, run["static"]["iterations"].get<int>());
  std::vector<std::string> fields;
  std::istringstream row(last);
  for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 10u);
  EXPECT_EQ(fields[9], "accepted");
  const double residual = std::stod(fields[3]);  // written with 7 digits
  EXPECT_NEAR(residual, run["static"]["residual"].get<double>(), 1e-6 * residual);
}

// "static": {"start_from": RESULTS}: a clamped membrane solved on a 6 x 6 mesh, its
// displacements carried over to a 12 x 12 mesh of the same membrane as the start. Its
// equilibrium is unique, so the two-level solve must land where the direct 12 x 12 solve
// does, in fewer pseudo-time steps; frame 0 stays the unloaded mesh. Then the refusals: a
// results folder that is not one, one with another number of structures, a load-stepped
// method, a dynamic scene.
TEST_F(IbsolveCli, StaticStartFromACoarserSolution) {
  const json ptc = {{"method", "ptc"}};
  fs::create_directories(dir / "coarse");
  fs::create_directories(dir / "direct");
  fs::create_directories(dir / "two_level");
  solve_clamped_membrane(dir / "coarse", 6, ptc);
  const ib::test::QuadNet fine = solve_clamped_membrane(dir / "direct", 12, ptc);
  solve_clamped_membrane(dir / "two_level", 12, {{"method", "ptc"}, {"start_from", "../coarse/scene.results"}});
  ASSERT_FALSE(HasFailure());
  const auto direct = json::parse(slurp(dir / "direct/scene.results/run.json"));
  const auto two = json::parse(slurp(dir / "two_level/scene.results/run.json"));
  const auto frames = fg::list_frames(dir / "two_level/scene.results");
  ASSERT_EQ(frames.size(), 2u);
  const Eigen::Matrix3Xd X_direct = fg::read_frame(fg::list_frames(dir / "direct/scene.results").back().path).points;
  const Eigen::Matrix3Xd X_two = fg::read_frame(frames.back().path).points;
  const double deflection = X_direct.row(2).maxCoeff();
  const double apart = (X_two - X_direct).colwise().norm().maxCoeff();
  const int steps_direct = direct["static"]["iterations"].get<int>(), steps_two = two["static"]["iterations"].get<int>();
  std::printf("    12 x 12 membrane: direct %d pseudo-time steps, from the 6 x 6 solution %d; max deflection %.4f mm, "
              "the two equilibria %.2e mm apart\n", steps_direct, steps_two, 1e3 * deflection, 1e3 * apart);
  EXPECT_EQ(two["scene"]["static"]["start_from"], fs::absolute(dir / "coarse/scene.results").lexically_normal().string());
  EXPECT_TRUE(two["static"]["converged"].get<bool>());
  EXPECT_LT(steps_two, steps_direct);
  EXPECT_LT(apart, 1e-5 * deflection);
  EXPECT_EQ((fg::read_frame(frames.front().path).points - fine.net.points).cwiseAbs().maxCoeff(), 0.0);

  json s = json::parse(slurp(dir / "two_level/scene.json"));
  s["static"]["start_from"] = "../nowhere";
  ib::test::write_scene(dir / "two_level", s);
  auto r = ibsolve(quoted(dir / "two_level/scene.json") + " -q -o " + quoted(dir / "bad"), dir);
  std::printf("    exit %d: %s", r.code, r.errors.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.errors.find("scene.json: static.start_from"), std::string::npos);
  EXPECT_NE(r.errors.find("no run.json there"), std::string::npos);
  auto two_structures = json::parse(slurp(dir / "coarse/scene.json"));
  two_structures["structures"].push_back(two_structures["structures"][0]);
  two_structures["structures"][1]["translate"] = {0.0, 0.0, 0.01};
  ib::test::write_scene(dir / "coarse", two_structures);
  ASSERT_EQ(ibsolve(quoted(dir / "coarse/scene.json") + " -q -o " + quoted(dir / "coarse2"), dir).code, 0);
  s["static"]["start_from"] = "../coarse2";
  ib::test::write_scene(dir / "two_level", s);
  r = ibsolve(quoted(dir / "two_level/scene.json") + " -q -o " + quoted(dir / "bad"), dir);
  std::printf("    exit %d: %s", r.code, r.errors.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.errors.find("lists 2 structures, this scene has 1"), std::string::npos);
  s["static"] = {{"start_from", "../coarse/scene.results"}};
  ib::test::write_scene(dir / "two_level", s);
  r = ibsolve(quoted(dir / "two_level/scene.json") + " -q -o " + quoted(dir / "bad"), dir);
  std::printf("    exit %d: %s", r.code, r.errors.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.errors.find("static.start_from: needs \"method\": \"ptc\""), std::string::npos);
  json dynamic = scene;  // the fixture's membrane in fluid
  dynamic["static"] = {{"method", "ptc"}, {"start_from", "coarse/scene.results"}};
  ib::test::write_scene(dir, dynamic);
  r = ibsolve(scene_arg() + " -q -o " + quoted(dir / "bad"), dir);
  std::printf("    exit %d: %s", r.code, r.errors.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.errors.find("static.start_from: a start for mode \"static\" only"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "bad/run.json"));
}

#endif  // !IB_SLOW_CASES

// A closed, stress-free sphere under internal pressure: the tangent at the start is singular
// (a shear-free fibre net under no tension has mechanisms), and mode "static" does not find
// this equilibrium yet: it must then say so (exit 1), never report a false one. A known
// limitation (docs/validation.md, "Static valves at 16 kPa" has the same cause); slow: the
// solver tries its fallbacks for about 30 s before it gives up: built into
// test_ibsolve_cli_slow only (IB_SLOW_CASES).
#ifdef IB_SLOW_CASES
TEST_F(IbsolveCli, StaticModeNeverReportsAFalseEquilibriumOfAStressFreeSphere) {
  ib::test::MembraneSpec spec;
  spec.n = 8;
  spec.rest_factor = 1.0;
  const auto net = ib::test::membrane_network(spec);
  ib::test::membrane_scene(dir, net, 0.04, 16, 1e-4, 1e-3, 1e-3);
  const double p = 2.0;
  const json s = {{"mode", "static"},
                  {"structures", json::array({{{"network", "membrane.json"}}})},
                  {"loads", json::array({{{"type", "pressure"}, {"region", "membrane"}, {"value", p},
                                          {"ramp", 1.0}, {"side", "along-normal"}}})},
                  {"static", {{"max_iterations", 30}, {"dynamic_relaxation", false}}}};
  ib::test::write_scene(dir, s);
  const auto r = ibsolve(scene_arg() + " -q", dir);
  const auto results = dir / "scene.results";
  const auto frames = fg::list_frames(results);
  ASSERT_EQ(frames.size(), 2u);
  const auto eq = fg::read_frame(frames.back().path);
  const double R0 = ib::test::mean_radius(net.points), R = ib::test::mean_radius(eq.points);
  const double jump = ib::test::membrane_pressure_jump(net, eq.points);
  std::printf("    exit %d; R %.4f -> %.4f mm; spring force per area %.5f Pa for p = %.1f Pa\n    %s",
              r.code, R0 * 1e3, R * 1e3, jump, p, r.output.c_str());
  if (r.code == 0) {  // converged: then it must be Laplace's equilibrium
    EXPECT_GT(R, R0);
    EXPECT_NEAR(jump / p, 1.0, 0.02);
  } else {
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find("the static solver stopped at"), std::string::npos);
  }
}
#endif  // IB_SLOW_CASES

}  // namespace
