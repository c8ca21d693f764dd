// The flow-waveform reader (flow/flow_waveform.hpp): values and unit conversion, linear
// interpolation, periodicity, and the errors for bad files.

#include "flow/flow_waveform.hpp"

#include "network/input_error.hpp"

#include <unistd.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ib {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  // The process id in the name: ctest -j runs this binary's tests in parallel processes.
  const auto file = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(file) << text;
  return file;
}

// Expects read_flow_waveform to throw an InputError whose message contains each of `parts`.
void expect_error(const std::string& text, const std::vector<std::string>& parts) {
  const auto file = write("ib_flow_bad.csv", text);
  try {
    read_flow_waveform(file, FlowUnit::litre_per_minute, true);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const fg::InputError& e) {
    const std::string msg = e.what();
    std::printf("  %s\n", msg.c_str());
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "missing \"" << p << "\" in " << msg;
  }
  fs::remove(file);
}

TEST(FlowWaveform, ConvertsLitresPerMinuteAndInterpolatesLinearly) {
  const auto file = write("ib_flow_ok.csv", "time_s,flow_l_per_min\n0,0\n0.1,6\n0.3,-6\n0.4,0\n");
  const auto w = read_flow_waveform(file, FlowUnit::litre_per_minute, true);
  const double lpm = 1.0e-3 / 60.0;
  ASSERT_EQ(w.time.size(), 4u);
  EXPECT_DOUBLE_EQ(w.flow[1], 6.0 * lpm);  // 6 L/min = 1e-4 m^3/s
  EXPECT_DOUBLE_EQ(w.flow[1], 1.0e-4);
  EXPECT_DOUBLE_EQ(w.period(), 0.4);
  EXPECT_NEAR(w.at(0.05), 3.0 * lpm, 1e-18);
  EXPECT_NEAR(w.at(0.2), 0.0, 1e-18);
  EXPECT_NEAR(w.at(0.25), -3.0 * lpm, 1e-18);
  fs::remove(file);
}

TEST(FlowWaveform, IsPeriodicOrHeldAtTheEnds) {
  const auto file = write("ib_flow_ok2.csv", "0,1\n0.5,3\n1.0,1\n");
  const auto w = read_flow_waveform(file, FlowUnit::cubic_metre_per_second, true);
  for (double t : {0.1, 0.25, 0.5, 0.8})
    for (int k : {-2, 1, 3, 100}) EXPECT_NEAR(w.at(t + k * 1.0), w.at(t), 1e-12) << t << " + " << k;
  EXPECT_DOUBLE_EQ(w.at(0.25), 2.0);
  const auto held = read_flow_waveform(file, FlowUnit::millilitre_per_second, false);
  EXPECT_DOUBLE_EQ(held.at(-1.0), 1.0e-6);
  EXPECT_DOUBLE_EQ(held.at(1.75), 1.0e-6);
  EXPECT_DOUBLE_EQ(held.at(0.75), 2.0e-6);
  fs::remove(file);
}

TEST(FlowWaveform, BadFilesNameTheFileAndLine) {
  expect_error("time,flow\n0,1\n0.1,abc\n", {"line 3", "abc"});
  expect_error("0,1\n0.1,2,3\n", {"line 2", "two numbers"});
  expect_error("0,1\n0.2,2\n0.1,3\n", {"line 3", "does not increase"});
  expect_error("0,1\n0,2\n", {"line 2", "does not increase"});
  expect_error("time,flow\n0,1\n", {"at least two"});
  expect_error("", {"at least two"});
  expect_error("0,nan\n1,2\n", {"line 1"});
  try {
    read_flow_waveform("/nonexistent/flow.csv", FlowUnit::litre_per_minute, true);
    ADD_FAILURE();
  } catch (const fg::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/flow.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace ib
