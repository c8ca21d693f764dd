// A run interrupted at a checkpoint and resumed gives bit-identical frames, probes and log
// to an uninterrupted run (convection on, a Taylor-Green flow through a prestressed
// membrane, so that every part of the state matters: positions, velocity and the previous
// convective term of Adams-Bashforth 2).

#include "membrane_case.hpp"

#include "network/frame_io.hpp"
#include "network/input_error.hpp"
#include "run/run_simulation.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs scene j in DIR whole, then interrupted at step 23 and resumed, and expects the same
// frames, probes and log, bit for bit. Interrupted by --stop-after's option, the run resumes
// from its last regular checkpoint (step 20); by a stop request (ibsolve: a signal), from the
// checkpoint of the step it stopped at.
void expect_bit_identical_resume(const fs::path& dir, const nlohmann::json& j, bool by_stop_request = false) {
  const auto scene = ib::read_scene(ib::test::write_scene(dir, j));

  ib::RunOptions opt;
  opt.quiet = true;
  opt.fft_planning = ib::FftPlanning::estimate;

  opt.output_dir = dir / "whole";
  ASSERT_TRUE(ib::run_simulation(scene, opt).ok);

  opt.output_dir = dir / "pieces";
  int asked = 0;
  if (by_stop_request) opt.stop_requested = [&asked] { return ++asked >= 23; };  // asked after every step
  else opt.stop_after_step = 23;
  const auto part = ib::run_simulation(scene, opt);
  ASSERT_TRUE(part.ok);
  EXPECT_EQ(part.steps, 23);
  EXPECT_TRUE(part.interrupted);
  EXPECT_NE(slurp(dir / "pieces" / "run.json").find("\"interrupted\""), std::string::npos);
  opt.stop_after_step = -1;
  opt.stop_requested = nullptr;
  opt.resume_dir = dir / "pieces";
  const auto rest = ib::run_simulation(scene, opt);
  ASSERT_TRUE(rest.ok);
  EXPECT_EQ(rest.steps, 40);
  EXPECT_FALSE(rest.interrupted);
  const auto resumed = nlohmann::json::parse(slurp(dir / "pieces" / "run.json"));
  EXPECT_EQ(resumed["resumed_from_step"], by_stop_request ? 23 : 20);

  const auto whole = fg::list_frames(dir / "whole"), pieces = fg::list_frames(dir / "pieces");
  ASSERT_EQ(whole.size(), 9u);
  ASSERT_EQ(pieces.size(), whole.size());
  int identical = 0;
  for (std::size_t k = 0; k < whole.size(); ++k) {
    EXPECT_EQ(whole[k].step, pieces[k].step);
    const bool same = slurp(whole[k].path) == slurp(pieces[k].path);
    EXPECT_TRUE(same) << "frame of step " << whole[k].step << " differs";
    identical += same;
  }
  const auto a = fg::read_frame(whole.back().path), b = fg::read_frame(pieces.back().path);
  const double moved = (a.points - fg::read_frame(whole.front().path).points).cwiseAbs().maxCoeff();
  std::printf("    %d of %zu frames bit-identical; max |X_whole - X_resumed| at the end = %.3e m "
              "(points moved up to %.3e m)\n",
              identical, whole.size(), (a.points - b.points).cwiseAbs().maxCoeff(), moved);
  EXPECT_GT(moved, 1e-7);  // the comparison means something only if the points moved
  EXPECT_EQ(slurp(dir / "whole" / "probes.csv"), slurp(dir / "pieces" / "probes.csv"));
  EXPECT_EQ(slurp(dir / "whole" / "log.txt"), slurp(dir / "pieces" / "log.txt"));
}

nlohmann::json resume_scene(const fs::path& dir, double dt) {
  ib::test::MembraneSpec spec;
  spec.n = 6;
  auto j = ib::test::membrane_scene(dir, ib::test::membrane_network(spec), 0.04, 16, dt, 40 * dt, 5 * dt);
  j["fluid"]["convection"] = true;
  j["time"]["checkpoint_every"] = 10;
  j["probes"].push_back({{"name", "u_mid"}, {"type", "velocity"}, {"at", {0.01, 0.013, 0.02}}});
  return j;
}

class ResumeWithPredictor : public ::testing::TestWithParam<const char*> {};

// With every predictor (the extrapolating and previous-weights ones keep a point velocity from
// the last step in the checkpoint).
TEST_P(ResumeWithPredictor, InterruptedAndResumedRunIsBitIdentical) {
  const auto dir = ib::test::fresh_test_dir(std::string("resume_") + GetParam());
  auto j = resume_scene(dir, 1e-4);
  j["predictor"] = GetParam();
  j["initial_velocity"] = {{"type", "taylor-green"}, {"amplitude", 0.02}};
  expect_bit_identical_resume(dir, j);
}

// Flow driving with flux control: the forcing's integral term rides in the checkpoint.
TEST(Resume, FlowSceneWithFluxControlIsBitIdentical) {
  const auto dir = ib::test::fresh_test_dir("resume_flow");
  auto j = resume_scene(dir, 1e-4);
  {
    std::ofstream w(dir / "flow.csv");
    w << "time,flow\n0,0\n0.002,2e-6\n0.004,1e-6\n";
  }
  j["flow"] = {{"centre", {0.02, 0.02}}, {"radius", 0.015}, {"waveform", "flow.csv"}, {"flow_unit", "m^3/s"},
               {"zone_centre", 0.035}, {"zone_length", 0.005}};
  j["probes"].push_back({{"name", "q"}, {"type", "flow_rate"}, {"at", 0.02}});
  expect_bit_identical_resume(dir, j);  // fails if the resumed run starts with C = 0
}

// A stop request (what ibsolve does on SIGINT or SIGTERM) checkpoints the step it stops at, so
// the resumed run repeats no step and still ends as the uninterrupted one, bit for bit.
TEST(Resume, StopRequestCheckpointsTheStepItStopsAt) {
  const auto dir = ib::test::fresh_test_dir("resume_stop_request");
  auto j = resume_scene(dir, 1e-4);
  j["initial_velocity"] = {{"type", "taylor-green"}, {"amplitude", 0.02}};
  expect_bit_identical_resume(dir, j, true);
}

INSTANTIATE_TEST_SUITE_P(Predictors, ResumeWithPredictor, ::testing::Values("interpolate", "extrapolate", "previous_weights"));

TEST(Resume, RefusesACheckpointOfAnotherScene) {
  ib::test::MembraneSpec spec;
  spec.n = 4;
  const auto dir = ib::test::fresh_test_dir("resume_mismatch");
  const double dt = 1e-4;
  auto j = ib::test::membrane_scene(dir, ib::test::membrane_network(spec), 0.04, 16, dt, 10 * dt, 5 * dt);
  ib::RunOptions opt;
  opt.quiet = true;
  opt.fft_planning = ib::FftPlanning::estimate;
  opt.output_dir = dir / "results";
  ASSERT_TRUE(ib::run_simulation(ib::read_scene(dir / "scene.json"), opt).ok);
  j["fluid"]["grid"] = {20, 20, 20};
  const auto other = ib::read_scene(ib::test::write_scene(dir, j));
  opt.resume_dir = dir / "results";
  try {
    ib::run_simulation(other, opt);
    ADD_FAILURE() << "resumed on another grid";
  } catch (const fg::InputError& e) {
    std::printf("    %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("checkpoint.bin"), std::string::npos);
  }
}

}  // namespace
