// The `static` block's load stepping keys and a structure's `contact` block (issue 7):
// load_steps or first_step/max_step (not both), and the contact distance and stiffness.

#include "scene/scene.hpp"
#include "scene_files.hpp"

#include "network/input_error.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class SceneStaticTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::path(IB_BINARY_DIR) / "test_scene_static_files" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "valve.json") << "{}";  // read_scene only checks it exists
  }

  json scene(const json& statics) const {
    json j = json::parse(R"({ "mode": "static",
      "structures": [ { "network": "valve.json", "contact": { "distance": 5e-4 } } ],
      "loads": [ { "type": "pressure", "region": "leaflet", "value": 16000, "ramp": 1.0 } ] })");
    if (!statics.is_null()) j["static"] = statics;
    return j;
  }

  ib::Scene parse(const json& j) const { return ib::test::parse_scene(dir, j); }
  std::string error_of(const json& j) const { return ib::test::scene_error(dir, j); }

  fs::path dir;
};

TEST_F(SceneStaticTest, LoadStepsGiveEqualSteps) {
  const ib::Scene s = parse(scene(json{{"load_steps", 20}}));
  EXPECT_EQ(s.statics.load_steps, 20);
  EXPECT_DOUBLE_EQ(s.statics.first_step, 0.05);
  EXPECT_DOUBLE_EQ(s.statics.max_step, 0.05);
  // The resolved scene (run.json) reads back the same.
  const ib::Scene back = parse(ib::scene_to_json(s));
  EXPECT_EQ(back.statics.load_steps, 20);
  EXPECT_DOUBLE_EQ(back.statics.first_step, 0.05);
  EXPECT_DOUBLE_EQ(back.structures[0].contact_distance, 5e-4);
}

TEST_F(SceneStaticTest, AdaptiveStepsByDefaultAndByKeys) {
  const ib::Scene d = parse(scene(json()));
  EXPECT_EQ(d.statics.load_steps, 0);
  EXPECT_DOUBLE_EQ(d.statics.first_step, 0.1);
  EXPECT_DOUBLE_EQ(d.statics.max_step, 0.5);
  const ib::Scene s = parse(scene(json{{"first_step", 0.02}, {"max_step", 0.2}}));
  EXPECT_DOUBLE_EQ(s.statics.first_step, 0.02);
  EXPECT_DOUBLE_EQ(s.statics.max_step, 0.2);
}

TEST_F(SceneStaticTest, BadStepKeysNameTheKey) {
  const std::string both = error_of(scene(json{{"load_steps", 10}, {"first_step", 0.1}}));
  EXPECT_NE(both.find("static.first_step"), std::string::npos);
  EXPECT_NE(both.find("not both"), std::string::npos);
  EXPECT_NE(error_of(scene(json{{"first_step", 0.3}, {"max_step", 0.2}})).find("static.max_step"), std::string::npos);
  EXPECT_NE(error_of(scene(json{{"load_steps", 0}})).find("static.load_steps"), std::string::npos);
}

TEST_F(SceneStaticTest, ContactBlock) {
  json j = scene(json());
  const ib::Scene s = parse(j);
  ASSERT_EQ(s.structures.size(), 1u);
  EXPECT_DOUBLE_EQ(s.structures[0].contact_distance, 5e-4);
  EXPECT_DOUBLE_EQ(s.structures[0].contact_stiffness, 0.0);  // the median segment stiffness
  j["structures"][0]["contact"] = {{"stiffness", 100.0}};
  EXPECT_NE(error_of(j).find("structures[0].contact.distance"), std::string::npos);
  j["structures"][0]["contact"] = {{"distance", 5e-4}, {"gap", 1.0}};
  EXPECT_NE(error_of(j).find("gap"), std::string::npos);
  const ib::Scene none = parse(json::parse(R"({ "mode": "static", "structures": [ { "network": "valve.json" } ] })"));
  EXPECT_EQ(none.structures[0].contact_distance, 0.0);
}

}  // namespace
