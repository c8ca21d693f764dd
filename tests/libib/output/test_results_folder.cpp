// The results folder: probes.csv and log.txt rows, frames, and a resume that trims what
// an interrupted run wrote after its checkpoint.

#include "output/results_folder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_steps(ib::ResultsFolder& r, int from, int to) {
  for (int n = from; n <= to; ++n) {
    const double t = n * 1e-3;
    fg::Frame f{t, n, Eigen::Matrix3Xd::Constant(3, 2, n)};
    r.write_frame(f);
    r.add_probe_row(t, {n * 0.5, -n * 1.0});
    r.add_log_row({n, t, 0.1 * n, 0.01 * n, 1e-6 * n, 2e-6});
  }
}

TEST(ResultsFolder, ResumeGivesTheSameFolderAsOneRun) {
  const auto base = fs::path(IB_BINARY_DIR) / "test_results_folder";
  fs::remove_all(base);
  {
    ib::ResultsFolder one(base / "one", {"p_in", "p_out"});
    write_steps(one, 0, 10);
    one.write_run_json({{"status", "completed"}});
  }
  {
    ib::ResultsFolder first(base / "two", {"p_in", "p_out"});
    write_steps(first, 0, 7);  // interrupted after step 7, checkpoint at step 5
  }
  {
    ib::ResultsFolder resumed(base / "two", {"p_in", "p_out"}, 5, 5 * 1e-3);
    // the rows up to the resume time come back parsed: what a probe with a history restores
    const auto& kept = resumed.kept_probe_rows();
    ASSERT_EQ(kept.size(), 6u);
    EXPECT_EQ(kept[3], (std::vector<double>{3 * 1e-3, 1.5, -3.0}));
    EXPECT_FALSE(fs::exists(base / "two" / "frames" / fg::frame_file_name(6)));
    EXPECT_TRUE(fs::exists(base / "two" / "frames" / fg::frame_file_name(5)));
    write_steps(resumed, 6, 10);
    resumed.write_run_json({{"status", "completed"}});
  }
  for (const auto* f : {"probes.csv", "log.txt", "run.json"})
    EXPECT_EQ(slurp(base / "one" / f), slurp(base / "two" / f)) << f;
  EXPECT_EQ(fg::list_frames(base / "two").size(), 11u);
  const auto probes = slurp(base / "one" / "probes.csv");
  EXPECT_EQ(probes.substr(0, probes.find('\n')), "time,p_in,p_out");
  std::cout << "    probes.csv row 3: " << probes.substr(probes.find("0.0030"), 40) << "\n";
  EXPECT_NE(probes.find("\n0.0030000000000000001,1.5,-3\n"), std::string::npos);
}

// A probes.csv row that does not parse (hand-edited, or cut off by a crash) is not handed to
// the probes on resume; the rows around it are.
TEST(ResultsFolder, ResumeSkipsProbeRowsThatDoNotParse) {
  const auto base = fs::path(IB_BINARY_DIR) / "test_results_folder_bad_rows";
  fs::remove_all(base);
  {
    ib::ResultsFolder first(base, {"p_in", "p_out"});
    write_steps(first, 0, 2);
  }
  // a garbled number and a row one value short, both before the resume time
  std::ofstream(base / "probes.csv", std::ios::app) << "0.001x,1,2\n0.0015,1\n";
  const ib::ResultsFolder resumed(base, {"p_in", "p_out"}, 2, 1.0);
  const auto& kept = resumed.kept_probe_rows();
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[2], (std::vector<double>{2 * 1e-3, 1.0, -2.0}));
}

}  // namespace
