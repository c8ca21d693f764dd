// The fibregen command: every input error exits 1, names the problem and writes nothing;
// bad arguments exit 2; repairs and soft problems warn and go on; all outputs appear.
#include "network/network_io.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <numbers>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path data = IB_SOURCE_DIR "/tests/data/meshes";

struct Result {
  int code;
  std::string output;  // stdout and stderr together
};

class FibregenCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fibregen_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path file(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path path(const std::string& name) const { return dir_ / name; }

  Result fibregen(const std::string& args, const std::string& env = "") const {
    const fs::path log = dir_ / "log.txt";
    const std::string command = env + std::string(FIBREGEN_EXE) + " " + args + " > " + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
  }

  // Runs on mesh + config expecting exit 1, a message containing every needle, no output.
  void expect_input_error(const fs::path& mesh, const fs::path& config, const std::vector<std::string>& needles,
                          const std::string& extra = "") const {
    const fs::path out = path("net.json");
    const Result r = fibregen(mesh.string() + " -c " + config.string() + " -o " + out.string() + " " + extra);
    EXPECT_EQ(r.code, 1) << r.output;
    for (const auto& n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << "wanted '" << n << "' in:\n" << r.output;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& entry : fs::directory_iterator(dir_))  // no temporaries left either
      EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }

  fs::path dir_;
};

const std::string any_material = R"({"unit": "mm", "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4}}})";
const std::string leaflet_config = R"({"unit": "mm", "surfaces": {"leaflet": {"E": 5.4e6, "thickness": 1e-4}},
  "chords": {"chord_*": {"E": 3e8, "area": 4e-7}},
  "tethers": {"annulus": {"stiffness": 1e4}, "papillary_*": {"stiffness": 1e5}}})";

// A gmsh 2.2 file: nodes (x y z per line, ids from 1), elements "type phys n1 n2 ...", names "dim tag name".
std::string msh22(const std::vector<std::array<double, 3>>& nodes, const std::vector<std::string>& elements,
                  const std::vector<std::string>& names = {"2 1 \"leaflet\""}) {
  std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n" + std::to_string(names.size()) + "\n";
  for (const auto& n : names) s += n + "\n";
  s += "$EndPhysicalNames\n$Nodes\n" + std::to_string(nodes.size()) + "\n";
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    std::ostringstream line;
    line.precision(17);
    line << k + 1 << " " << nodes[k][0] << " " << nodes[k][1] << " " << nodes[k][2] << "\n";
    s += line.str();
  }
  s += "$EndNodes\n$Elements\n" + std::to_string(elements.size()) + "\n";
  for (std::size_t k = 0; k < elements.size(); ++k) {
    std::istringstream in(elements[k]);
    std::string type, phys, rest, node;
    in >> type >> phys;
    while (in >> node) rest += " " + node;
    s += std::to_string(k + 1) + " " + type + " 2 " + phys + " " + phys + rest + "\n";
  }
  return s + "$EndElements\n";
}

std::string fmt_quad(int a, int b, int c, int d) {
  return "3 1 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d);
}

// 2 x 1 unit quads: nodes 1..6 at (i, j), quads "3 1 ...".
const std::vector<std::array<double, 3>> strip_nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};

TEST_F(FibregenCli, WritesJsonCborIbamrAndVtk) {
  const fs::path cfg = file("c.json", leaflet_config);
  const Result r = fibregen((data / "leaflet_chord_41.msh").string() + " -c " + cfg.string() + " -o " +
                         path("net.cbor").string() + " --ibamr " + path("net").string() + " --vtk " +
                         path("net.vtp").string() + " --grid-spacing 1e-4");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"net.cbor", "net.vertex", "net.spring", "net.target", "net.vtp"}) EXPECT_TRUE(fs::exists(path(f))) << f;
  EXPECT_NE(r.output.find("19 points, 20 segments, 4 elements, 1 chords, 3 tethers"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stiffest spring"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("chord 'chord_1'"), std::string::npos) << r.output;
  const fg::Network n = fg::read_network(path("net.cbor"));
  EXPECT_EQ(n.chords.size(), 1u);
  EXPECT_EQ(n.source.mesh, "leaflet_chord_41.msh");
  EXPECT_EQ(n.source.sha256.size(), 64u);
  EXPECT_EQ(n.source.generator.rfind("fibregen ", 0), 0u);
  EXPECT_NE(n.source.config.find("chord_*"), std::string::npos);

  const Result quiet = fibregen((data / "leaflet_chord_22.msh").string() + " --config " + cfg.string() + " --output " +
                             path("net.json").string() + " --quiet");
  EXPECT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_TRUE(quiet.output.empty()) << quiet.output;
  EXPECT_EQ(fg::read_network(path("net.json")).segments.size(), 20u);
}

TEST_F(FibregenCli, BadArgumentsExit2) {
  const fs::path cfg = file("c.json", any_material);
  const std::string mesh = (data / "square.stl").string();
  EXPECT_EQ(fibregen(mesh + " -o " + path("n.json").string()).code, 2);  // no --config
  EXPECT_EQ(fibregen(mesh + " -c " + cfg.string()).code, 2);             // no --output
  EXPECT_EQ(fibregen(mesh + " -c " + cfg.string() + " -o " + path("n.txt").string()).code, 2);
  EXPECT_EQ(fibregen(mesh + " -c " + cfg.string() + " -o " + path("n.json").string() + " --grid-spacing -1").code, 2);
  EXPECT_EQ(fibregen(mesh + " -c " + cfg.string() + " -o " + path("n.json").string() + " --vtk x.vtu").code, 2);
  EXPECT_EQ(fibregen(mesh + " -c " + cfg.string() + " -o " + path("n.json").string() + " --bogus").code, 2);
  EXPECT_FALSE(fs::exists(path("n.json")));
  const Result help = fibregen("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--grid-spacing"), std::string::npos);
  const Result version = fibregen("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.output.rfind("fibregen ", 0), 0u) << version.output;
}

TEST_F(FibregenCli, ConfigErrors) {
  const fs::path mesh = data / "leaflet_chord_22.msh";
  expect_input_error(mesh, file("unknown.json", R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "tether": {}})"),
                     {"unknown.json", "tether: unknown key"});
  expect_input_error(mesh, file("nested.json", R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1, "poisson": 0.3}}})"),
                     {"nested.json", "surfaces.\"*\".poisson: unknown key"});
  expect_input_error(mesh, file("exact.json", R"({"unit": "m", "surfaces": {"anterior": {"E": 1, "thickness": 1}}})"),
                     {"exact.json", "surfaces.\"anterior\"", "no surface named 'anterior'", "'leaflet'"});
  expect_input_error(mesh, file("nomat.json", R"({"unit": "m", "surfaces": {"post*": {"E": 1, "thickness": 1}}})"),
                     {"no material for surface 'leaflet'"});
  expect_input_error(mesh, file("tether.json", R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "tethers": {"rim": {"stiffness": 1}}})"),
                     {"tethers.\"rim\"", "no group named 'rim'"});
  expect_input_error(mesh, file("chord.json", R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "chords": {"annulus_x": {"E": 1, "area": 1}}})"),
                     {"chords.\"annulus_x\"", "no curve named 'annulus_x'"});
  expect_input_error(mesh, file("neg.json", R"({"unit": "m", "surfaces": {"*": {"E": 0, "thickness": 1}}})"),
                     {"surfaces.\"*\".E: expected a number > 0, got 0"});
  expect_input_error(mesh, file("unit.json", R"({"unit": "inch", "surfaces": {"*": {"E": 1, "thickness": 1}}})"),
                     {"unit: expected one of"});
  expect_input_error(mesh, file("broken.json", R"({"unit": "m", "surfaces": )"), {"broken.json", "not valid JSON"});
  expect_input_error(mesh, path("absent.json"), {"absent.json", "cannot open"});
}

TEST_F(FibregenCli, GlobMatchingNothingWarnsAndGoesOn) {
  const fs::path cfg = file("c.json", R"({"unit": "mm", "surfaces": {"*": {"E": 1e6, "thickness": 1e-4}},
    "chords": {"chordae_*": {"E": 1, "area": 1}}})");
  const Result r = fibregen((data / "leaflet_chord_22.msh").string() + " -c " + cfg.string() + " -o " + path("n.json").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("chords.\"chordae_*\" matches no curve"), std::string::npos) << r.output;
}

TEST_F(FibregenCli, MeshReadingErrors) {
  const fs::path cfg = file("c.json", any_material);
  expect_input_error(path("missing.msh"), cfg, {"missing.msh", "no such mesh file"});
  expect_input_error(file("garbage.msh", "no mesh here\n"), cfg, {"garbage.msh"});
  expect_input_error(file("quad9.msh", msh22({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0}, {1, 1, 0}},
                                             {"10 1 1 2 3 4 5 6 7 8 9"})),
                     cfg, {"quad9.msh", "Quadrilateral 9", "physical group 'leaflet'"});
  expect_input_error(file("pentagon.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n"), cfg,
                     {"pentagon.obj", "5-vertex polygon"});
  expect_input_error(data / "rectangle.step", cfg, {"rectangle.step", "needs \"mesh_size\""});
}

TEST_F(FibregenCli, TrianglesAreSplitWithAWarning) {
  const Result r = fibregen((data / "square.stl").string() + " -c " + file("c.json", any_material).string() + " -o " +
                         path("n.json").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 triangles split into three quads each (6 quads)"), std::string::npos) << r.output;
}

TEST_F(FibregenCli, MeshCheckErrors) {
  const fs::path cfg = file("c.json", any_material);
  expect_input_error(file("repeated.msh", msh22(strip_nodes, {"3 1 1 2 5 4", "3 1 2 3 3 5"})), cfg,
                     {"degenerate element: quad 1", "repeats node"});
  expect_input_error(file("sliver.msh", msh22({{0, 0, 0}, {1, 0, 0}, {1, 5e-9, 0}, {0, 5e-9, 0}}, {"3 1 1 2 3 4"})), cfg,
                     {"degenerate element: quad 0", "below the tolerance", "(0.001, 5e-12, 0) m"});
  expect_input_error(file("fins.msh", msh22({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}, {-1, 0, 0}, {-1, 1, 0}},
                                            {"3 1 1 2 3 4", "3 1 1 4 6 5", "3 1 1 7 8 4"})),
                     cfg, {"non-manifold edge", "quads 0, 1 and 2"});
  // A Moebius band of 8 quads: the strip's cross-section turns by half a turn once around.
  std::vector<std::array<double, 3>> band;
  std::vector<std::string> band_quads;
  for (int i = 0; i < 8; ++i) {
    const double t = 2 * std::numbers::pi * i / 8, w = 0.3;
    for (double side : {-w, w})
      band.push_back({(1 + side * std::cos(t / 2)) * std::cos(t), (1 + side * std::cos(t / 2)) * std::sin(t), side * std::sin(t / 2)});
    const int a = 2 * i + 1, b = 2 * ((i + 1) % 8) + 1;  // 1-based ids of this and the next station
    band_quads.push_back(i < 7 ? fmt_quad(a, b, b + 1, a + 1) : fmt_quad(a, b + 1, b, a + 1));
  }
  expect_input_error(file("moebius.msh", msh22(band, band_quads)), cfg, {"surface 'leaflet' cannot be oriented consistently"});
}

TEST_F(FibregenCli, RepairsWarnWithCounts) {
  // Quad 1 reversed and given its own copies of the shared nodes 2 and 5.
  std::vector<std::array<double, 3>> nodes = strip_nodes;
  nodes.push_back({1, 0, 0});
  nodes.push_back({1, 1, 0});
  const Result r = fibregen(file("repair.msh", msh22(nodes, {"3 1 1 2 5 4", "3 1 7 8 6 3"})).string() + " -c " +
                         file("c.json", any_material).string() + " -o " + path("n.json").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("merged 2 duplicate nodes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("flipped 1 quads"), std::string::npos) << r.output;
  EXPECT_EQ(fg::read_network(path("n.json")).num_points(), 7 + 2);  // shared midpoint: 7 edges, 2 centres
}

TEST_F(FibregenCli, ChordErrors) {
  const fs::path cfg = file("c.json", R"({"unit": "m", "surfaces": {"*": {"E": 1, "thickness": 1}}, "chords": {"chord_*": {"E": 1, "area": 1}}})");
  const std::vector<std::string> quads = {"3 1 1 2 5 4", "3 1 2 3 6 5"};
  auto with_chord = [&](std::vector<std::array<double, 3>> nodes, const std::vector<std::string>& lines) {
    std::vector<std::string> elements = quads;
    for (const auto& l : lines) elements.push_back("1 2 " + l);
    return msh22(nodes, elements, {"2 1 \"leaflet\"", "1 2 \"chord_7\""});
  };
  expect_input_error(file("broken.msh", with_chord(strip_nodes, {"1 2", "5 6"})), cfg,
                     {"chord 'chord_7'", "is not one connected path"});
  std::vector<std::array<double, 3>> nodes = strip_nodes;
  nodes.push_back({1, 2, -1});
  nodes.push_back({1, 3, -2});
  expect_input_error(file("free.msh", with_chord(nodes, {"7 8"})), cfg, {"chord 'chord_7'", "touches no leaflet"});
}

TEST_F(FibregenCli, GapBelowTwiceTheGridSpacingWarns) {
  const fs::path mesh = file("plates.msh", msh22({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0.1}, {1, 0, 0.1}, {1, 1, 0.1}, {0, 1, 0.1}},
                                                 {"3 1 1 2 3 4", "3 2 5 6 7 8"}, {"2 1 \"anterior\"", "2 2 \"posterior\""}));
  const fs::path cfg = file("c.json", any_material);
  Result r = fibregen(mesh.string() + " -c " + cfg.string() + " -o " + path("n.json").string() + " --grid-spacing 1e-4");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("gap between regions 'anterior' and 'posterior': 0.0001 m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("below 2 h"), std::string::npos) << r.output;
  r = fibregen(mesh.string() + " -c " + cfg.string() + " -o " + path("n.json").string() + " --grid-spacing 1e-5");
  EXPECT_EQ(r.output.find("below 2 h"), std::string::npos) << r.output;
}


// Every output appears only when all of them were written: an --ibamr prefix in a directory
// that does not exist used to leave the network written (it was written first).
TEST_F(FibregenCli, OutputsAreAllOrNothing) {
  const fs::path cfg = file("c.json", leaflet_config);
  const std::string mesh = (data / "leaflet_chord_41.msh").string();
  expect_input_error(data / "leaflet_chord_41.msh", cfg, {"missing/net.vertex", "no directory"},
                     "--ibamr " + path("missing/net").string() + " --vtk " + path("net.vtp").string());
  EXPECT_FALSE(fs::exists(path("net.vtp")));
  // The last rename fails (the --vtk target is a directory): the files renamed before it go too.
  fs::create_directory(path("net.vtp"));
  expect_input_error(data / "leaflet_chord_41.msh", cfg, {"net.vtp", "cannot write it"},
                     "--ibamr " + path("net").string() + " --vtk " + path("net.vtp").string());
  for (const char* f : {"net.vertex", "net.spring", "net.target"}) EXPECT_FALSE(fs::exists(path(f))) << f;
  EXPECT_TRUE(fs::is_empty(path("net.vtp")));
  // And a missing output directory is named before any work is done.
  const Result r = fibregen(mesh + " -c " + cfg.string() + " -o " + path("nowhere/net.json").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("nowhere/net.json: cannot write it: there is no directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(" quads, "), std::string::npos) << "the mesh was read first:\n" << r.output;
}

// .geo input: the config's mesh_size reaches a transfinite script (counts fixed when parsed),
// geometry/ellipsoid.geo meshes with its own quad recipe, and a gmsh failure is an input error.
TEST_F(FibregenCli, GeoScripts) {
  const fs::path membrane = fs::path(IB_SOURCE_DIR) / "geometry/membrane_square.geo";
  for (const auto& [size, quads] : {std::pair{"2.0", 25}, std::pair{"1.0", 100}}) {
    const fs::path cfg = file("c.json", std::string(R"({"unit": "mm", "mesh_size": )") + size +
                                            R"(, "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4}}})");
    const Result r = fibregen(membrane.string() + " -c " + cfg.string() + " -o " + path("m.json").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(fg::read_network(path("m.json")).elements.size(), static_cast<std::size_t>(quads)) << "mesh_size " << size;
  }
  const fs::path cfg = file("e.json", R"({"unit": "mm", "mesh_size": 1.0, "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4}}})");
  const Result r = fibregen((fs::path(IB_SOURCE_DIR) / "geometry/ellipsoid.geo").string() + " -c " + cfg.string() + " -o " +
                            path("ellipsoid.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(fg::read_network(path("ellipsoid.json")).regions.at(0).name, "ellipsoid");
  expect_input_error(file("blossom_sphere.geo", "SetFactory(\"OpenCASCADE\");\nSphere(1) = {0, 0, 0, 1};\n"
                                                "Mesh.RecombinationAlgorithm = 3;\n"),
                     cfg, {"blossom_sphere.geo", "gmsh could not mesh it", "periodic surfaces"});
  expect_input_error(file("syntax.geo", "Point(1) = {0, 0, 0};\nthis is not geo;\n"), cfg, {"syntax.geo", "line 2: syntax error"});
}

// gmsh 4.8.4 segfaults in Mesh.Algorithm = 8; fibregen meshes in a child process and reports
// the crash as an input error (exit 1, nothing written), and no core file appears in the
// working directory even where core dumps are on (ulimit -c unlimited, core_pattern "core").
TEST_F(FibregenCli, GmshCrashIsAnInputError) {
  const fs::path geo = file("algorithm8.geo", "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};\n"
                                              "Point(4) = {0, 1, 0}; Line(1) = {1, 2}; Line(2) = {2, 3};\n"
                                              "Line(3) = {3, 4}; Line(4) = {4, 1}; Curve Loop(1) = {1, 2, 3, 4};\n"
                                              "Plane Surface(1) = {1}; Physical Surface(\"square\") = {1};\n"
                                              "Mesh.Algorithm = 8; Mesh.RecombineAll = 1;\n");
  const fs::path cfg = file("c.json", R"({"unit": "mm", "mesh_size": 0.2, "surfaces": {"*": {"E": 5.4e6, "thickness": 1e-4}}})");
  const fs::path out = path("net.json");
  const Result r = fibregen(geo.string() + " -c " + cfg.string() + " -o " + out.string(),
                            "cd " + dir_.string() + " && ulimit -c unlimited && ");
  EXPECT_EQ(r.code, 1) << r.output;
  for (const std::string needle : {"algorithm8.geo: gmsh crashed (signal 11, segmentation fault)", "docs/fibregen.md"})
    EXPECT_NE(r.output.find(needle), std::string::npos) << "wanted '" << needle << "' in:\n" << r.output;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_NE(name.rfind("core", 0), 0u) << "core dump left: " << entry.path();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << entry.path();
  }
}

// Meshes over 32 MB re-run fibregen once with glibc's huge-page tunable: the re-run gets the
// arguments exactly (paths with spaces here), happens once (the test ends), and not at all
// when the user set GLIBC_TUNABLES or for small meshes.
TEST_F(FibregenCli, LargeMeshRerunsOnceWithHugePages) {
  std::string msh = msh22(strip_nodes, {fmt_quad(1, 2, 5, 4), fmt_quad(2, 3, 6, 5)});
  msh += "$Comments\n";  // an unknown section, skipped by the reader: 33 MB without a big mesh
  const std::string line(1023, 'x');
  for (int k = 0; k < 33 * 1024; ++k) msh += line + "\n";
  msh += "$EndComments\n";
  const fs::path mesh = file("big mesh.msh", msh);
  ASSERT_GT(fs::file_size(mesh), std::uintmax_t{32} << 20);
  const fs::path cfg = file("c 1.json", any_material);
  auto quoted = [](const fs::path& p) { return std::string(1, '\'').append(p.string()).append(1, '\''); };
  const std::string args = quoted(mesh) + " -c " + quoted(cfg) + " -o " + quoted(path("net 1.json"));
  const std::string rerun = "large mesh: running with GLIBC_TUNABLES=glibc.malloc.hugetlb=1";
  Result r = fibregen(args);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(rerun), std::string::npos) << r.output;
  EXPECT_EQ(fg::read_network(path("net 1.json")).elements.size(), 2u);
  r = fibregen(args + " --quiet");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << r.output;  // --quiet reached the re-run
  const std::string own_tunables = "GLIBC_TUNABLES=glibc.malloc.hugetlb=0 ";
  r = fibregen(args, own_tunables);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find(rerun), std::string::npos) << r.output;
  r = fibregen((data / "leaflet_chord_41.msh").string() + " -c " + file("l.json", leaflet_config).string() + " -o " +
               path("small.json").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find(rerun), std::string::npos) << r.output;
}

}  // namespace
