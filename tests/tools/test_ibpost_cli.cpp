// The ibpost command: exit codes 0/1/2, the files of a run, --frames, --positions,
// --export-network, pictures, and no partial output on bad input.
#include "network/frame_io.hpp"
#include "network/network_io.hpp"

#include "../libfibregen/post/test_networks.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <sys/wait.h>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace fg {
namespace {

struct ToolRun {
  int code = -1;
  std::string output;  // stdout, then stderr
  std::string errors;  // stderr alone
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs ibpost with stdout into `log` and stderr into log + ".err".
ToolRun ibpost(const std::string& args, const fs::path& log) {
  const fs::path err = log.string() + ".err";
  const std::string cmd = std::string(IBPOST_EXE) + " " + args + " > '" + log.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  ToolRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(log), slurp(err)};
  r.output += r.errors;
  return r;
}

std::size_t count_lines(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

bool has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import numpy, matplotlib' >/dev/null 2>&1") == 0;
}

// A results folder: the planar test net stretched by lambda = 1, 1.1, 1.2 along x at
// t = 0, 0.1, 0.2, with probes.csv and one fluid snapshot.
class IbpostCli : public ::testing::Test {
 protected:
  fs::path root, net_file, results;
  Network net = testing::planar_network(6, 5);

  void SetUp() override {
    root = fs::temp_directory_path() /
           ("ibpost_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "results" / "frames");
    net_file = root / "net.json";
    results = root / "results";
    write_network(net_file, net);
    for (int step = 0; step < 3; ++step) {
      Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
      A(0, 0) = 1 + 0.1 * step;
      Frame f;
      f.step = step;
      f.time = 0.1 * step;
      f.points = testing::mapped(net.points, A);
      write_frame(results / "frames" / frame_file_name(step), f);
    }
    std::ofstream(results / "probes.csv")
        << "time,dp_valve,flow,orifice_area\n0,1000,0,0\n0.05,500,1e-5,1e-5\n0.1,100,4e-5,4e-5\n"
           "0.15,50,2e-5,2e-5\n0.2,-200,0,0\n";
  }
  void TearDown() override {
    if (!std::getenv("IBPOST_TEST_KEEP")) fs::remove_all(root);  // keep for a look at the files
  }

  void write_snapshot(const fs::path& file) {
    vtkNew<vtkImageData> image;
    image->SetDimensions(9, 7, 11);
    image->SetOrigin(-2e-3, -3e-3, -5e-3);
    image->SetSpacing(1e-3, 1e-3, 1e-3);
    vtkNew<vtkDoubleArray> u;
    u->SetName("velocity");
    u->SetNumberOfComponents(3);
    u->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType k = 0; k < image->GetNumberOfPoints(); ++k) {
      double x[3];
      image->GetPoint(k, x);
      u->SetTuple3(k, 0, 0, std::exp(-(x[0] * x[0]) / 4e-6));  // a jet along z
    }
    image->GetPointData()->AddArray(u);
    vtkNew<vtkXMLImageDataWriter> w;
    w->SetFileName(file.c_str());
    w->SetInputData(image);
    ASSERT_EQ(w->Write(), 1);
  }
};

TEST_F(IbpostCli, HelpVersionAndBadArguments) {
  EXPECT_EQ(ibpost("--help", root / "log").code, 0);
  const ToolRun v = ibpost("--version", root / "log");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("ibpost"), std::string::npos);
  EXPECT_EQ(ibpost("", root / "log").code, 2);
  EXPECT_EQ(ibpost(net_file.string(), root / "log").code, 2);  // neither results nor --positions
  EXPECT_EQ(ibpost(net_file.string() + " " + results.string() + " --positions " + net_file.string(), root / "log").code, 2);
  const ToolRun bad = ibpost(net_file.string() + " " + results.string() + " --frames 0.1,x", root / "log");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--frames"), std::string::npos);
  EXPECT_EQ(ibpost(net_file.string() + " " + results.string() + " --no-such-option", root / "log").code, 2);
  EXPECT_FALSE(fs::exists(results / "post"));
}

TEST_F(IbpostCli, AllFramesWriteTheSeriesTableAndSummary) {
  const ToolRun r = ibpost(net_file.string() + " " + results.string() + " --frames all --no-plots", root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path out = results / "post";
  for (const char* f : {"surface.pvd", "fibres.pvd", "elements.csv", "summary.json",
                        "surface/surface_000000000.vtp", "surface/surface_000000002.vtp",
                        "fibres/fibres_000000001.vtp"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_EQ(count_lines(out / "elements.csv"), net.elements.size() + 1);
  const auto j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(j["frame"]["step"], 2);
  EXPECT_EQ(j["frames"].size(), 3u);
  const double e1 = j["frame"]["regions"]["leaflet"]["maxima"]["principal_green_strain"]["max"];
  std::printf("summary: max principal Green strain %.15f (exact %.15f)\n", e1, (1.2 * 1.2 - 1) / 2);
  EXPECT_NEAR(e1, (1.2 * 1.2 - 1) / 2, 1e-13);
  EXPECT_NEAR(j["frames"][1]["max_principal_green_strain"].get<double>(), (1.1 * 1.1 - 1) / 2, 1e-13);
  EXPECT_EQ(j["probes"]["peak_pressure_difference"]["value"], 1000);
  EXPECT_EQ(j["probes"]["opening_times"].size(), 1u);
  EXPECT_EQ(j["probes"]["closing_times"].size(), 1u);
  // Nothing but the outputs is left beside the results.
  EXPECT_EQ(std::distance(fs::directory_iterator(results), fs::directory_iterator()), 3);
}

TEST_F(IbpostCli, FramesByTimeAndOnlyWhatIsAskedFor) {
  const ToolRun r = ibpost(net_file.string() + " " + results.string() +
                       " --frames 0.09 --no-vtk --no-plots --no-summary -o " + (root / "out").string(), root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(root / "out" / "elements.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(root / "out"), fs::directory_iterator()), 1);
  std::ifstream in(root / "out" / "elements.csv");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);  // element 0: stretch 1.1 (frame at t = 0.1)
  EXPECT_NE(line.find(",1.1"), std::string::npos) << line;
  EXPECT_EQ(ibpost(net_file.string() + " " + results.string() + " --frames 7 --no-plots -o " +
                   (root / "late").string(), root / "log").code, 1);
  EXPECT_FALSE(fs::exists(root / "late"));
}

// Stages run only for the outputs asked for (issue 9): elements.csv alone needs the last of
// the chosen frames, the .vtp series or summary.json needs every one.
TEST_F(IbpostCli, FramesAllComputesOnlyTheFramesItsOutputsNeed) {
  const ToolRun csv = ibpost(net_file.string() + " " + results.string() +
                                 " --frames all --no-vtk --no-summary --no-plots -o " + (root / "csv").string(),
                             root / "log");
  ASSERT_EQ(csv.code, 0) << csv.output;
  EXPECT_NE(csv.output.find("3 frame(s) chosen, 1 computed"), std::string::npos) << csv.output;
  std::ifstream in(root / "csv" / "elements.csv");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);  // element 0: stretch 1.2, the last frame's
  EXPECT_NE(line.find(",1.2"), std::string::npos) << line;
  for (const char* only : {"--no-vtk", "--no-summary"}) {
    const ToolRun r = ibpost(net_file.string() + " " + results.string() + " --frames all --no-csv --no-plots " +
                                 only + " -o " + (root / "all").string(),
                             root / "log");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("3 frame(s) chosen, 3 computed"), std::string::npos) << only << ": " << r.output;
  }
}

TEST_F(IbpostCli, PositionsAndExportNetwork) {
  Network moved = net;
  moved.points = testing::mapped(net.points, 1.25 * Eigen::Matrix3d::Identity());
  write_network(root / "moved.json", moved);
  const ToolRun r = ibpost(net_file.string() + " --positions " + (root / "moved.json").string() +
                       " --no-plots --export-network " + (root / "exported.json").string(), root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(root / "moved_post" / "summary.json"));
  EXPECT_NEAR(j["frame"]["regions"]["leaflet"]["maxima"]["fibre1_strain"]["max"].get<double>(), 0.25, 1e-13);
  const Network exported = read_network(root / "exported.json");
  EXPECT_EQ(exported.points, moved.points);
  EXPECT_EQ(exported.segments.size(), net.segments.size());

  // Only the export: no output folder at all.
  fs::remove(root / "exported.json");
  ASSERT_EQ(ibpost(net_file.string() + " " + results.string() + " --no-vtk --no-csv --no-summary --no-plots "
                   "--export-network " + (root / "exported.json").string() + " -o " + (root / "none").string(),
                   root / "log").code, 0);
  EXPECT_TRUE(fs::exists(root / "exported.json"));
  EXPECT_FALSE(fs::exists(root / "none"));
}

// A run whose scene rotated (90 degrees about z) and translated the network: the frames hold
// R X + t, the export undoes the placement (run.json's rotation and translate), so that its
// points are in the network's own coordinates like its tether anchors. A run.json without the
// placement (older runs) gets the frame points and a warning.
TEST_F(IbpostCli, ExportNetworkUndoesTheScenesPlacement) {
  Eigen::Matrix3d R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Eigen::Vector3d t(0.02, 0.03, 0.04);
  Eigen::Matrix3d stretch = Eigen::Matrix3d::Identity();
  stretch(0, 0) = 1.1;  // the deformation, in the network's coordinates
  const Eigen::Matrix3Xd deformed = testing::mapped(net.points, stretch);
  fs::remove_all(results / "frames");
  fs::create_directories(results / "frames");
  Frame f;
  f.step = 5;
  f.time = 0.5;
  f.points = (R * deformed).colwise() + t;
  write_frame(results / "frames" / frame_file_name(5), f);
  nlohmann::json run = {
      {"structures", {{{"network", net_file.string()}, {"first_point", 0}, {"points", net.num_points()},
                       {"rotation", {{R(0, 0), R(0, 1), R(0, 2)}, {R(1, 0), R(1, 1), R(1, 2)}, {R(2, 0), R(2, 1), R(2, 2)}}},
                       {"translate", {t[0], t[1], t[2]}}}}},
      {"points", net.num_points()}};
  std::ofstream(results / "run.json") << run.dump();
  const std::string args = net_file.string() + " " + results.string() +
                           " --no-vtk --no-csv --no-summary --no-plots --export-network " + (root / "e.json").string();
  ToolRun r = ibpost(args, root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  const Network exported = read_network(root / "e.json");
  const double err = (exported.points - deformed).cwiseAbs().maxCoeff();
  std::printf("    export of a rotated and translated run: max |X - X_deformed| = %.1e m\n", err);
  EXPECT_LT(err, 1e-15);
  EXPECT_EQ(r.errors.find("placement"), std::string::npos) << r.output;

  run["structures"][0].erase("rotation");
  run["structures"][0].erase("translate");
  std::ofstream(results / "run.json") << run.dump();
  r = ibpost(args, root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_LT((read_network(root / "e.json").points - f.points).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NE(r.errors.find("does not record the structures' placement"), std::string::npos) << r.output;

  // A placement of the wrong shape: refused, naming run.json.
  run["structures"][0]["rotation"] = nlohmann::json::array();
  run["structures"][0]["translate"] = {t[0], t[1], t[2]};
  std::ofstream(results / "run.json") << run.dump();
  r = ibpost(args, root / "log");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.errors.find("run.json: structures[0]: rotation (3 rows of 3 numbers)"), std::string::npos) << r.output;
}

TEST_F(IbpostCli, BadInputExitsOneAndWritesNothing) {
  // A frame whose point count does not match the network.
  Frame f;
  f.step = 3;
  f.time = 0.3;
  f.points = Eigen::Matrix3Xd::Zero(3, net.num_points() - 1);
  write_frame(results / "frames" / frame_file_name(3), f);
  fs::create_directories(root / "old");
  std::ofstream(root / "old" / "keep.txt") << "previous run";
  ToolRun r = ibpost(net_file.string() + " " + results.string() + " --frames all -o " + (root / "old").string(), root / "log");
  std::printf("mismatch: %s", r.output.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.errors.find("frame_000000003.bin"), std::string::npos) << "not on stderr: " << r.output;
  EXPECT_NE(r.errors.find("points"), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(root / "old"), fs::directory_iterator()), 1);
  fs::remove(results / "frames" / frame_file_name(3));

  // Missing files.
  r = ibpost((root / "nope.json").string() + " " + results.string(), root / "log");
  std::printf("missing network: %s", r.output.c_str());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("nope.json"), std::string::npos);
  r = ibpost(net_file.string() + " " + (root / "no_results").string(), root / "log");
  std::printf("missing results: %s", r.output.c_str());
  EXPECT_EQ(r.code, 1);
  r = ibpost(net_file.string() + " --positions " + (root / "nope.json").string(), root / "log");
  EXPECT_EQ(r.code, 1);
  // A truncated frame.
  {
    std::ofstream(results / "frames" / frame_file_name(9), std::ios::binary) << "IBFRAME1";
  }
  EXPECT_EQ(ibpost(net_file.string() + " " + results.string() + " --frames all", root / "log").code, 1);
  EXPECT_FALSE(fs::exists(results / "post"));
  // Leftover staging folders: none.
  for (const auto& e : fs::directory_iterator(root)) EXPECT_EQ(e.path().filename().string().find(".ibpost"), std::string::npos);
  for (const auto& e : fs::directory_iterator(results)) EXPECT_EQ(e.path().filename().string().find(".ibpost"), std::string::npos);
}

TEST_F(IbpostCli, Pictures) {
  if (!has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 lacks numpy/matplotlib";
  fs::create_directories(results / "fluid");
  write_snapshot(results / "fluid" / "fluid_000000002.vti");
  // A Python that counts its starts: the matplotlib check and one batch for all four
  // pictures, not one process per picture (each start imports matplotlib, ~1 s).
  const fs::path python = root / "python.sh", starts = root / "python_starts";
  std::ofstream(python) << "#!/bin/sh\necho start >> '" << starts.string() << "'\nexec /usr/bin/python3 \"$@\"\n";
  fs::permissions(python, fs::perms::owner_all);
  const ToolRun r = ibpost(net_file.string() + " " + results.string() + " --no-vtk --python " + python.string(),
                           root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(count_lines(starts), 2u);
  for (const char* png : {"probes.png", "valve_principal_green_strain.png", "valve_fibre_strain.png", "fluid_slice.png"}) {
    const fs::path p = results / "post" / "plots" / png;
    EXPECT_TRUE(fs::is_regular_file(p)) << png << "\n" << r.output;
    if (fs::is_regular_file(p)) {
      EXPECT_GT(fs::file_size(p), 5000u) << png;
    }
  }
  EXPECT_FALSE(fs::exists(results / "post" / ".plotdata"));
  EXPECT_EQ(r.output.find("warn"), std::string::npos) << r.output;

  // Without matplotlib: a clear warning, the numbers still written, exit 0.
  const ToolRun no = ibpost(net_file.string() + " " + results.string() + " --no-vtk --python /bin/false -o " +
                        (root / "noplot").string(), root / "log");
  EXPECT_EQ(no.code, 0);
  EXPECT_NE(no.output.find("matplotlib"), std::string::npos) << no.output;
  EXPECT_TRUE(fs::is_regular_file(root / "noplot" / "elements.csv"));
}

// The fluid picture's default plane is where the valve is in the fluid grid (the frames'
// positions, not the network's own, which a scene may translate), or through the tube axis
// when run.json's scene has a flow block.
TEST_F(IbpostCli, FluidPicturePlane) {
  // The frames hold the net moved by -5 mm in y (centroid y = -2.5 mm; the network's own
  // centroid is at +2.5 mm). The snapshot's y nodes are -3 ... 3 mm.
  for (int step = 0; step < 3; ++step) {
    Frame f = read_frame(results / "frames" / frame_file_name(step));
    f.points.row(1).array() -= 5e-3;
    write_frame(results / "frames" / frame_file_name(step), f);
  }
  fs::create_directories(results / "snapshots");
  write_snapshot(results / "snapshots" / "fluid_000000002.vti");
  // The plane is chosen and logged before Python is called: /bin/true stands in for it (the
  // pictures themselves are checked in Pictures), which keeps this test quick.
  const std::string args =
      net_file.string() + " " + results.string() + " --no-vtk --no-csv --no-summary --python /bin/true";
  ToolRun r = ibpost(args + " -o " + (root / "a").string(), root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  std::printf("%s", r.output.c_str());
  const bool centroid_plane = r.output.find("grid plane y = -0.002 m") != std::string::npos ||
                              r.output.find("grid plane y = -0.003 m") != std::string::npos;
  EXPECT_TRUE(centroid_plane) << r.output;

  // A run whose scene has a tube along z with its axis at (x, y) = (0, 1 mm).
  const nlohmann::json run = {
      {"structures", {{{"network", net_file.string()}, {"first_point", 0}, {"points", net.num_points()}}}},
      {"points", net.num_points()},
      {"scene", {{"flow", {{"axis", {0.0, 0.0, 1.0}}, {"centre", {0.0, 1e-3}}, {"radius", 2e-3}}}}}};
  std::ofstream(results / "run.json") << run.dump();
  r = ibpost(args + " -o " + (root / "b").string(), root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  std::printf("%s", r.output.c_str());
  EXPECT_NE(r.output.find("grid plane y = 0.001 m"), std::string::npos) << r.output;
  r = ibpost(args + " --slice-normal x -o " + (root / "c").string(), root / "log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("grid plane x = 0 m"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fg
