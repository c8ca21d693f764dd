// The scene's "flow" block and flow probes (scene/flow_scene.hpp): values, defaults, the
// resolved echo, and a message naming file and key for bad input.

#include "scene/scene.hpp"

#include "network/input_error.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class FlowSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder per test: ctest -j runs the tests in parallel processes.
    dir = fs::path(IB_BINARY_DIR) / "test_flow_scene_files" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "valve.json") << "{}";  // parse_scene only checks that it exists
    std::ofstream(dir / "flow.csv") << "time_s,flow_l_per_min\n0,0\n0.5,12\n1.0,0\n";
  }

  json scene() const {
    return json::parse(R"({
      "structures": [ { "network": "valve.json" } ],
      "fluid": { "box": [0.08, 0.08, 0.16], "grid": [16, 16, 32] },
      "time": { "dt": 1e-5, "end": 1e-4 },
      "probes": [ { "name": "p_in", "type": "pressure", "at": [0.04, 0.04, 0.03] },
                  { "type": "pressure_drop", "upstream": 0.03, "downstream": 0.07 },
                  { "name": "q", "type": "flow_rate", "at": 0.02 },
                  { "type": "orifice_area", "regions": ["anterior", "posterior"] },
                  { "name": "tip", "type": "displacement", "point": 12 } ],
      "flow": { "axis": [0, 0, 1], "centre": [0.04, 0.04], "radius": 0.028, "waveform": "flow.csv",
                "zone_centre": 0.13 } })");
  }

  ib::Scene parse(const json& j) const { return ib::parse_scene(j, dir / "scene.json"); }

  void expect_error(const json& j, const std::vector<std::string>& parts) const {
    try {
      parse(j);
      ADD_FAILURE() << "no error for " << j.dump();
    } catch (const fg::InputError& e) {
      const std::string msg = e.what();
      std::printf("  %s\n", msg.c_str());
      EXPECT_NE(msg.find("scene.json"), std::string::npos) << msg;
      for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "missing \"" << p << "\" in " << msg;
    }
  }

  fs::path dir;
};

TEST_F(FlowSceneTest, ParsesTheFlowBlockAndProbes) {
  const auto s = parse(scene());
  ASSERT_TRUE(s.flow);
  EXPECT_EQ(s.flow->tube.axis, 2);
  EXPECT_DOUBLE_EQ(s.flow->tube.radius, 0.028);
  EXPECT_DOUBLE_EQ(s.flow->zone_centre, 0.13);
  EXPECT_EQ(s.flow->zone_length, 0.0);  // default: four cells
  EXPECT_EQ(s.flow->wall, ib::WallTreatment::penalty);
  EXPECT_TRUE(s.flow->integral_control);  // default on
  EXPECT_DOUBLE_EQ(s.flow->waveform.at(0.5), 12.0e-3 / 60.0);
  EXPECT_DOUBLE_EQ(s.flow->waveform.at(1.5), 12.0e-3 / 60.0);  // periodic by default
  ASSERT_EQ(s.probes.size(), 1u);
  ASSERT_EQ(s.flow_probes.size(), 4u);
  EXPECT_EQ(s.flow_probes[0].name, "dp_valve");  // the names ibpost reads by default
  EXPECT_EQ(s.flow_probes[2].name, "orifice_area");
  EXPECT_EQ(s.flow_probes[3].point, 12);
  EXPECT_EQ(ib::flow_probe_columns(s.flow_probes),
            (std::vector<std::string>{"dp_valve", "dp_valve_mmHg", "q", "orifice_area", "tip_dx", "tip_dy", "tip_dz"}));
  // The resolved echo parses back to the same flow set-up.
  const auto again = parse(ib::scene_to_json(s));
  ASSERT_TRUE(again.flow);
  EXPECT_EQ(again.flow->waveform.flow, s.flow->waveform.flow);
  EXPECT_EQ(again.flow_probes.size(), 4u);
  EXPECT_EQ(ib::flow_probe_columns(again.flow_probes), ib::flow_probe_columns(s.flow_probes));
  auto off = scene();
  off["flow"]["integral_control"] = false;
  EXPECT_FALSE(parse(off).flow->integral_control);
  EXPECT_FALSE(parse(ib::scene_to_json(parse(off))).flow->integral_control);
  auto bp = scene();
  bp["flow"]["back_pressure"] = {{"start", 0.35}, {"value", 13332}, {"ramp", 0.02}};
  const auto b = parse(ib::scene_to_json(parse(bp))).flow->back_pressure;
  EXPECT_TRUE(b.active);
  EXPECT_EQ(b.start, 0.35);
  EXPECT_EQ(b.value, 13332);
  EXPECT_EQ(b.ramp, 0.02);
  EXPECT_FALSE(b.periodic);
  EXPECT_FALSE(parse(scene()).flow->back_pressure.active);
  bp["flow"]["back_pressure"]["periodic"] = true;
  EXPECT_TRUE(parse(ib::scene_to_json(parse(bp))).flow->back_pressure.periodic);
}

TEST_F(FlowSceneTest, BadInputNamesTheKey) {
  auto j = scene();
  j["flow"]["inflow"] = 1;
  expect_error(j, {"flow", "inflow"});
  j = scene();
  j["flow"]["wall"] = "fixed-points";
  expect_error(j, {"flow.wall", "not available"});
  j = scene();
  j["flow"]["axis"] = {0, 1, 1};
  expect_error(j, {"flow.axis", "coordinate axis"});
  j = scene();
  j["flow"]["radius"] = 0.05;
  expect_error(j, {"flow.radius", "does not fit"});
  j = scene();
  j["flow"]["waveform"] = "missing.csv";
  expect_error(j, {"missing.csv", "cannot open"});
  j = scene();
  j["flow"]["penalty"] = 2.5;
  expect_error(j, {"flow.penalty"});
  j = scene();
  j["flow"]["integral_control"] = "yes";
  expect_error(j, {"flow.integral_control"});
  j = scene();
  j["flow"]["back_pressure"] = {{"start", 0.35}};
  expect_error(j, {"flow.back_pressure.value"});
  j = scene();
  j["flow"]["back_pressure"] = {{"start", 0.35}, {"value", 1}, {"hold", 1}};
  expect_error(j, {"flow.back_pressure", "hold"});
  j = scene();
  j["flow"]["back_pressure"] = {{"start", 1.2}, {"value", 1}, {"periodic", true}};  // the cycle ends at 1 s
  expect_error(j, {"flow.back_pressure.start", "within the waveform's cycle, which ends at 1 s"});
  j = scene();
  j["flow"]["periodic"] = false;
  j["flow"]["back_pressure"] = {{"start", 0.5}, {"value", 1}, {"periodic", true}};
  expect_error(j, {"flow.back_pressure.periodic", "not periodic"});
  j = scene();
  j.erase("flow");
  expect_error(j, {"probes[1]", "needs the scene's \"flow\" block"});
  j = scene();
  j["probes"][2]["name"] = "p_in";
  expect_error(j, {"probes[2]", "used twice"});
  j = scene();
  j["probes"][3]["regions"] = json::array();
  expect_error(j, {"probes[3].regions"});
  j = scene();
  j["probes"][4]["structure"] = 1;
  expect_error(j, {"probes[4].structure"});
}

}  // namespace
