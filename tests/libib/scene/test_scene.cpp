// The scene file: defaults, ranges, enums, paths, and a message naming file and key for
// every kind of bad input.

#include "scene/scene.hpp"
#include "scene_files.hpp"

#include "network/input_error.hpp"
#include "network/network_io.hpp"
#include "run/stable_dt.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::path(IB_BINARY_DIR) / "test_scene_files" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir / "nets");
    std::ofstream(dir / "nets" / "sphere.json") << "{}";  // read_scene only checks it exists
  }

  // The issue's example scene.
  json example() const {
    return json::parse(R"({
      "structures": [ { "network": "nets/sphere.json", "translate": [0.02, 0.02, 0.02] } ],
      "fluid":  { "density": 1000, "viscosity": 1.0e-3, "box": [0.04, 0.04, 0.04], "grid": [32, 32, 32], "convection": true },
      "time":   { "dt": 1.0e-5, "end": 0.01, "output_every": 0.001 },
      "kernel": "ib4",
      "probes": [ { "name": "p_in",  "type": "pressure", "at": [0.02, 0.02, 0.02] },
                  { "name": "p_out", "type": "pressure", "at": [0.002, 0.002, 0.002] } ] })");
  }

  ib::Scene parse(const json& j) const { return ib::test::parse_scene(dir, j); }
  std::string error_of(const json& j) const { return ib::test::scene_error(dir, j); }

  void expect_error(const json& j, const std::string& key, const std::string& what = "") const {
    const auto msg = error_of(j);
    ASSERT_FALSE(msg.empty()) << "no error for " << key;
    EXPECT_NE(msg.find("scene.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    if (!what.empty()) {
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  }

  // Three points in a row: segments of 100 and 400 N/m, point 0 tethered (tether [N/m]).
  static fg::Network springs_network(double tether) {
    fg::Network net;
    net.points = Eigen::Matrix3Xd::Zero(3, 3);
    net.points.row(0) << 0.0, 1e-3, 2e-3;
    net.segments = {{0, 1, 100.0, 1e-3}, {1, 2, 400.0, 1e-3}};
    net.tethers = {{0, Eigen::Vector3d::Zero(), tether}};
    return net;
  }

  // The example scene on `net` (written to nets/springs.json) with "dt": "auto".
  json springs_scene(const fg::Network& net) const {
    fg::write_network(dir / "nets" / "springs.json", net);
    json j = example();
    j["structures"][0]["network"] = "nets/springs.json";
    j["time"] = {{"dt", "auto"}, {"end", 0.01}, {"output_every", 0.001}};
    return j;
  }

  fs::path dir;
};

TEST_F(SceneTest, ExampleParsesWithDefaults) {
  const auto s = parse(example());
  EXPECT_EQ(s.mode, ib::RunMode::dynamic);
  ASSERT_EQ(s.structures.size(), 1u);
  EXPECT_EQ(s.structures[0].network, (dir / "nets" / "sphere.json").lexically_normal());
  EXPECT_EQ(s.structures[0].translate, Eigen::Vector3d(0.02, 0.02, 0.02));
  EXPECT_TRUE(s.structures[0].rotation.isIdentity());
  EXPECT_EQ(s.fluid.grid, (std::array<int, 3>{32, 32, 32}));
  EXPECT_EQ(s.time.num_steps, 1000);
  EXPECT_EQ(s.time.output_stride, 100);
  EXPECT_EQ(s.time.checkpoint_every, 0);
  EXPECT_EQ(s.kernel, ib::KernelType::ib4);
  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_EQ(s.probes[1].name, "p_out");
  EXPECT_EQ(s.probes[1].type, ib::ProbeType::pressure);
  EXPECT_EQ(s.initial_velocity.type, ib::InitialVelocity::zero);
  EXPECT_EQ(s.snapshots.stride, 0);
  EXPECT_TRUE(s.loads.empty());
  EXPECT_DOUBLE_EQ(s.guard.max_cfl, 1.0);
}

TEST_F(SceneTest, ResolvedSceneReadsBackTheSame) {
  auto j = example();
  j["structures"][0]["rotate"] = {{"axis", {0, 0, 2}}, {"angle_deg", 30}};
  j["snapshots"] = {{"every", 0.002}, {"fields", {"pressure"}}};
  j["initial_velocity"] = {{"type", "taylor-green"}, {"amplitude", 0.1}};
  j["loads"] = json::array({{{"type", "pressure"}, {"region", "leaflet"}, {"value", -16000},
                             {"ramp", 0.5}, {"ramp_shape", "smooth"}, {"side", "against-normal"},
                             {"distribution", "centre"}, {"start", 0.35}}});
  const auto s = parse(j);
  const json echoed = ib::scene_to_json(s);
  const auto again = ib::parse_scene(echoed, dir / "elsewhere" / "run.json");
  EXPECT_EQ(ib::scene_to_json(again), echoed);
  EXPECT_EQ(again.snapshots.stride, 200);
  EXPECT_FALSE(again.snapshots.velocity);
  EXPECT_EQ(again.loads[0].side, ib::PressureSide::against_normal);
  EXPECT_EQ(again.loads[0].distribution, ib::PressureSplit::centre);
  EXPECT_EQ(again.loads[0].ramp_shape, ib::RampShape::smooth);
  EXPECT_EQ(again.loads[0].start, 0.35);
  EXPECT_TRUE(again.structures[0].rotation.isApprox(s.structures[0].rotation, 1e-15));
}

TEST_F(SceneTest, RotationsAxisAngleAndEuler) {
  auto j = example();
  j["structures"][0]["rotate"] = {{"axis", {0, 0, 1}}, {"angle_deg", 90}};
  auto R = parse(j).structures[0].rotation;
  EXPECT_LT((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  // Intrinsic z-y'-x'': (90, 0, 0) is the same quarter turn about z; (0, 90, 0) takes x to -z.
  j["structures"][0]["rotate"] = {{"euler_deg", {90, 0, 0}}};
  R = parse(j).structures[0].rotation;
  EXPECT_LT((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  j["structures"][0]["rotate"] = {{"euler_deg", {0, 90, 0}}};
  R = parse(j).structures[0].rotation;
  EXPECT_LT((R * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST_F(SceneTest, StaticSceneNeedsNoFluid) {
  const auto s = parse(json::parse(R"({ "mode": "static",
      "structures": [ { "network": "nets/sphere.json" } ],
      "loads": [ { "type": "pressure", "region": "leaflet", "value": 16000, "ramp": 1.0 } ] })"));
  EXPECT_EQ(s.mode, ib::RunMode::statics);
  EXPECT_FALSE(s.needs_fluid());
  EXPECT_EQ(s.loads[0].value, 16000.0);
  EXPECT_EQ(s.loads[0].distribution, ib::PressureSplit::even);
}

// static.start: "unloaded" (default) or "loaded", the latter for the ptc method only.
TEST_F(SceneTest, StaticStartFromADeformedState) {
  json j = json::parse(R"({ "mode": "static",
      "structures": [ { "network": "nets/sphere.json" } ],
      "static": { "method": "ptc" },
      "loads": [ { "type": "pressure", "region": "leaflet", "value": 16000, "ramp": 1.0 } ] })");
  EXPECT_FALSE(parse(j).statics.loaded_start);
  EXPECT_EQ(ib::scene_to_json(parse(j)).at("static").at("start"), "unloaded");
  j["static"]["start"] = "loaded";
  EXPECT_TRUE(parse(j).statics.loaded_start);
  EXPECT_EQ(ib::scene_to_json(parse(j)).at("static").at("start"), "loaded");
  j["static"]["start"] = "deformed";
  expect_error(j, "static.start");
  j["static"]["start"] = "loaded";
  j["static"]["method"] = "newton";
  expect_error(j, "static.start", "ptc");
}

TEST_F(SceneTest, StaticIbOptions) {
  auto j = example();
  j["mode"] = "static-ib";
  auto s = parse(j);
  EXPECT_EQ(s.mode, ib::RunMode::static_ib);
  EXPECT_TRUE(s.needs_fluid());
  EXPECT_EQ(s.static_ib.velocity_tolerance, 1e-5);
  EXPECT_EQ(s.static_ib.displacement_tolerance, 1e-7);
  j["static_ib"] = {{"velocity_tolerance", 2e-4}, {"displacement_tolerance", 3e-8}};
  s = parse(j);
  EXPECT_EQ(s.static_ib.velocity_tolerance, 2e-4);
  EXPECT_EQ(s.static_ib.displacement_tolerance, 3e-8);
  const json echoed = ib::scene_to_json(s);
  EXPECT_EQ(echoed.at("static_ib").at("displacement_tolerance").get<double>(), 3e-8);

  j["static_ib"]["max_time"] = 1.0;  // the time limit is time.end
  expect_error(j, "static_ib.max_time", "unknown key");
  j["static_ib"].erase("max_time");
  j["static_ib"]["velocity_tolerance"] = -1.0;
  expect_error(j, "static_ib.velocity_tolerance");
  j["static_ib"]["velocity_tolerance"] = 1e-5;
  j.erase("fluid");
  expect_error(j, "fluid", "missing");
  j = example();
  j["static_ib"] = {{"velocity_tolerance", 1e-5}};
  expect_error(j, "static_ib", "\"dynamic\"");
}

TEST_F(SceneTest, UnknownKeysAreErrors) {
  auto j = example();
  j["fluid"]["visocsity"] = 1e-3;
  expect_error(j, "fluid.visocsity", "unknown key");
  j = example();
  j["probes"][1]["nmae"] = "x";
  expect_error(j, "probes[1].nmae", "unknown key");
  j = example();
  j["outputs"] = 1;
  expect_error(j, "outputs", "unknown key");
  j = example();
  j["structures"][0]["rotate"] = {{"axis", {0, 0, 1}}, {"angle_deg", 9}, {"angle", 9}};
  expect_error(j, "structures[0].rotate.angle", "unknown key");
}

TEST_F(SceneTest, WrongTypesAndRanges) {
  auto j = example();
  j["fluid"]["density"] = "1000";
  expect_error(j, "fluid.density", "expected a number");
  j = example();
  j["fluid"]["viscosity"] = -1;
  expect_error(j, "fluid.viscosity", "-1");
  j = example();
  j["fluid"]["convection"] = 1;
  expect_error(j, "fluid.convection", "true or false");
  j = example();
  j["kernel"] = "ib5";
  expect_error(j, "kernel", "\"ib4\", \"ib3\", \"ib6\", \"bspline4\"");
  j = example();
  j["probes"][0]["type"] = "vorticity";
  expect_error(j, "probes[0].type", "\"pressure\", \"velocity\"");
  j = example();
  j["probes"][0]["at"] = {0.02, 0.05, 0.02};
  expect_error(j, "probes[0].at[1]", "outside the box");
  j = example();
  j["probes"][1]["name"] = "p_in";
  expect_error(j, "probes[1].name", "used twice");
  j = example();
  j["structures"][0]["translate"] = {0.0, 0.0};
  expect_error(j, "structures[0].translate", "3 numbers");
  j = example();
  j["time"]["output_every"] = 1.5e-5;
  expect_error(j, "time.output_every", "whole multiple");
  j = example();
  j["loads"] = json::array({{{"type", "pressure"}, {"region", "leaflet"}, {"value", 100}, {"start", -0.1}}});
  expect_error(j, "loads[0].start", "-0.1");
  j = example();
  j["time"]["checkpoint_every"] = 2.5;
  expect_error(j, "time.checkpoint_every", "integer");
  j = example();
  j["time"].erase("dt");
  expect_error(j, "time.dt", "missing");
  j = example();
  j.erase("fluid");
  expect_error(j, "fluid", "missing");
  j = example();
  j["loads"] = json::array({{{"type", "pressure"}, {"region", "x"}, {"value", 1}, {"side", "up"}}});
  expect_error(j, "loads[0].side", "along-normal");
  j = example();
  j["mode"] = "quasistatic";
  expect_error(j, "mode", "\"static-ib\"");
}

// "dt": "auto" (docs/stability.md): dt = dt_safety x the stable estimate of the stiffest
// spring, rounded down so that output_every is a whole multiple of it.
TEST_F(SceneTest, AutoTimeStep) {
  fg::Network net = springs_network(50.0);
  json j = springs_scene(net);
  const auto s = parse(j);
  const double h = 0.04 / 32;
  const auto e = ib::stable_dt(1000.0, 1e-3, h, ib::KernelType::ib4,
                               {{"segment", 400.0}, {"tether", 50.0}});
  std::printf("    estimate %.4g s, dt %.4g s: %s\n", s.time.dt_estimate, s.time.dt, s.time.dt_set_by.c_str());
  EXPECT_TRUE(s.time.dt_auto);
  EXPECT_EQ(s.time.dt_safety, 0.5);
  EXPECT_DOUBLE_EQ(s.time.dt_estimate, e.dt);
  EXPECT_LE(s.time.dt, 0.5 * e.dt);
  // Rounded down to output_every / n with n = ceil(output_every / target): above
  // output_every / (output_every / target + 1).
  const auto floor_of = [](double target, double span) { return target / (1.0 + target / span); };
  EXPECT_GT(s.time.dt, floor_of(0.5 * e.dt, 0.001));
  EXPECT_NEAR(s.time.output_every / s.time.dt, double(s.time.output_stride), 1e-9);
  EXPECT_EQ(s.time.num_steps, 10 * s.time.output_stride);
  // The stiffest segment (400 N/m) against the stiffest tether (50 N/m, C_s 5.1 vs 6.4):
  // 6.4 sqrt(rho h^3 / 400) < 5.1 sqrt(rho h^3 / 50), so the segment sets it.
  EXPECT_NE(s.time.dt_set_by.find("segment 1 (points 1-2) of springs.json"), std::string::npos) << s.time.dt_set_by;
  EXPECT_NE(s.time.dt_set_by.find("sqrt(rho h^3 / s)"), std::string::npos) << s.time.dt_set_by;
  // A stiffer tether takes over.
  net.tethers[0].stiffness = 1e4;
  fg::write_network(dir / "nets" / "springs.json", net);
  const auto t = parse(j);
  EXPECT_NE(t.time.dt_set_by.find("tether 0 (point 0)"), std::string::npos) << t.time.dt_set_by;
  EXPECT_LT(t.time.dt, s.time.dt);
  // dt_safety; the resolved scene reads back the same; without output_every, end divides.
  j["time"]["dt_safety"] = 0.25;
  const auto q = parse(j);
  EXPECT_LE(q.time.dt, 0.25 * q.time.dt_estimate);
  EXPECT_GT(q.time.dt, floor_of(0.25 * q.time.dt_estimate, 0.001));
  const auto back = ib::parse_scene(ib::scene_to_json(q), dir / "scene.json");
  EXPECT_TRUE(back.time.dt_auto);
  EXPECT_DOUBLE_EQ(back.time.dt, q.time.dt);
  EXPECT_EQ(back.time.num_steps, q.time.num_steps);
  j["time"].erase("output_every");
  const auto r = parse(j);
  EXPECT_NEAR(r.time.end / r.time.dt, double(r.time.num_steps), 1e-6);
  EXPECT_LE(r.time.dt, 0.25 * r.time.dt_estimate);
  EXPECT_GT(r.time.dt, floor_of(0.25 * r.time.dt_estimate, 0.01));
  // Errors: another string, dt_safety out of range or without "auto", no springs at all.
  j["time"]["dt"] = "fast";
  expect_error(j, "time.dt", "or \"auto\"");
  j["time"]["dt"] = "auto";
  j["time"]["dt_safety"] = 1.5;
  expect_error(j, "time.dt_safety");
  j["time"]["dt"] = 1e-5;
  j["time"]["dt_safety"] = 0.5;
  expect_error(j, "time.dt_safety", "only with");
  fg::Network bare;
  bare.points = net.points;
  fg::write_network(dir / "nets" / "springs.json", bare);
  j["time"].erase("dt_safety");
  j["time"]["dt"] = "auto";
  expect_error(j, "time.dt", "none");
}

TEST_F(SceneTest, SemiImplicitSpringsSetNoTimeStepLimit) {
  json j = springs_scene(springs_network(5e3));
  const auto all_explicit = parse(j);
  EXPECT_EQ(all_explicit.semi_implicit_stiffer_than, 0.0);
  EXPECT_NE(all_explicit.time.dt_set_by.find("tether 0"), std::string::npos) << all_explicit.time.dt_set_by;
  // Springs of 300 N/m and more are semi-implicit: the 100 N/m segment sets the step.
  j["semi_implicit"] = {{"stiffer_than", 300.0}};
  const auto s = parse(j);
  EXPECT_EQ(s.semi_implicit_stiffer_than, 300.0);
  EXPECT_EQ(s.semi_implicit_theta, 1.0);
  EXPECT_EQ(s.semi_implicit_model, ib::StiffModel::row_sum);
  EXPECT_NE(s.time.dt_set_by.find("segment 0 (points 0-1)"), std::string::npos) << s.time.dt_set_by;
  EXPECT_GT(s.time.dt, 4.0 * all_explicit.time.dt);
  std::printf("    all explicit: dt %.4g s (%s)\n    stiffer_than 300 N/m: dt %.4g s\n", all_explicit.time.dt,
              all_explicit.time.dt_set_by.c_str(), s.time.dt);
  j["semi_implicit"] = {{"stiffer_than", 300.0}, {"theta", 0.5}, {"model", "overlap"}};
  const auto t = parse(j);
  EXPECT_EQ(t.semi_implicit_theta, 0.5);
  EXPECT_EQ(t.semi_implicit_model, ib::StiffModel::overlap);
  const auto back = ib::parse_scene(ib::scene_to_json(t), dir / "scene.json");
  EXPECT_EQ(back.semi_implicit_stiffer_than, 300.0);
  EXPECT_EQ(back.semi_implicit_theta, 0.5);
  EXPECT_EQ(back.semi_implicit_model, ib::StiffModel::overlap);
  EXPECT_DOUBLE_EQ(back.time.dt, t.time.dt);
  // Errors: no threshold, a bad one, theta outside [1/2, 1], an unknown model or key,
  // every spring semi-implicit under "auto", and mode "static" (no time steps).
  j["semi_implicit"] = json::object();
  expect_error(j, "semi_implicit.stiffer_than");
  j["semi_implicit"] = {{"stiffer_than", -1.0}};
  expect_error(j, "semi_implicit.stiffer_than");
  j["semi_implicit"] = {{"stiffer_than", 300.0}, {"theta", 0.3}};
  expect_error(j, "semi_implicit.theta");
  j["semi_implicit"] = {{"stiffer_than", 300.0}, {"model", "lumped"}};
  expect_error(j, "semi_implicit.model", "row_sum");
  j["semi_implicit"] = {{"stiffer_than", 300.0}, {"iterations", 2}};
  expect_error(j, "semi_implicit.iterations");
  j["semi_implicit"] = {{"stiffer_than", 10.0}};
  expect_error(j, "time.dt", "none");
  j["semi_implicit"] = {{"stiffer_than", 300.0}};
  j["mode"] = "static";
  j["loads"] = json::array();
  j.erase("time");
  expect_error(j, "semi_implicit", "mode \"static\"");
}

TEST_F(SceneTest, BadGrids) {
  for (const json& grid : {json{32, -3, 32}, json{32, 32}, json{32, 32.5, 32}, json{32, "32", 32},
                           json{32, 32, 8192}})
  {
    auto j = example();
    j["fluid"]["grid"] = grid;
    expect_error(j, "fluid.grid");
  }
  auto j = example();
  j["fluid"]["grid"] = {32, 32, 4};
  j["kernel"] = "ib6";
  expect_error(j, "fluid.grid[2]", "support");
  // 64 x 32 x 32 (the paper's) and 32.0 written as a float are fine.
  j = example();
  j["fluid"]["grid"] = {64, 32.0, 32};
  j["fluid"]["box"] = {0.08, 0.04, 0.04};
  EXPECT_EQ(parse(j).fluid.grid, (std::array<int, 3>{64, 32, 32}));
}

TEST_F(SceneTest, MissingFilesAndBadJson) {
  auto j = example();
  j["structures"][0]["network"] = "nets/nothere.json";
  expect_error(j, "structures[0].network", "not found");
  EXPECT_THROW(ib::read_scene(dir / "absent.json"), fg::InputError);
  std::ofstream(dir / "broken.json") << "{ \"fluid\": ";
  try {
    ib::read_scene(dir / "broken.json");
    ADD_FAILURE() << "no error";
  } catch (const fg::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
