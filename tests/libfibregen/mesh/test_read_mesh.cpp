// One mesh of each input kind (tests/data/meshes/, written by make_test_meshes.py):
// .msh 2.2 and 4.1, .geo, .step, .iges, .stl, .obj; and the importer's errors.
#include "mesh/read_mesh.hpp"

#include "element/quad_reconstruction.hpp"
#include "network/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <sys/resource.h>
#include <unistd.h>

namespace fg {
namespace {

const std::filesystem::path data = IB_SOURCE_DIR "/tests/data/meshes";

double total_area(const QuadMesh& m) {
  double a = 0;
  for (MeshIndex q = 0; q < m.num_quads(); ++q) a += quad_vector_area(quad_corners(m, q)).norm();
  return a;
}

const CurveGroup* curve(const QuadMesh& m, const std::string& name) {
  for (const auto& c : m.curves)
    if (c.name == name) return &c;
  return nullptr;
}

void expect_leaflet_chord(const QuadMesh& m) {
  EXPECT_EQ(m.num_nodes(), 11);
  EXPECT_EQ(m.num_quads(), 4);
  ASSERT_EQ(m.surface_names, std::vector<std::string>{"leaflet"});
  EXPECT_NEAR(total_area(m), 4e-6, 1e-20);  // 2 mm x 2 mm in metres
  ASSERT_NE(curve(m, "chord_1"), nullptr);
  EXPECT_EQ(curve(m, "chord_1")->lines.size(), 4u);
  ASSERT_NE(curve(m, "annulus"), nullptr);
  EXPECT_EQ(curve(m, "annulus")->lines.size(), 2u);
  ASSERT_EQ(m.points.size(), 1u);
  EXPECT_EQ(m.points[0].name, "papillary_1");
  ASSERT_EQ(m.points[0].nodes.size(), 1u);
  EXPECT_LT((m.nodes.col(m.points[0].nodes[0]) - Eigen::Vector3d(1e-3, 2e-3, -2e-3)).norm(), 1e-18);
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  // The pid keeps concurrent runs (two build folders) apart.
  const auto p = std::filesystem::temp_directory_path() / ("fibregen_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

void expect_read_error(const std::filesystem::path& file, const std::string& needle, MeshImportOptions o = {}) {
  std::vector<std::string> warnings;
  try {
    read_mesh(file, o, warnings);
    ADD_FAILURE() << file << " was read; expected an error naming " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos) << e.what();
  }
  if (file.filename().string().rfind("fibregen_test_", 0) == 0) std::filesystem::remove(file);
}

TEST(ReadMesh, Msh22And41GiveTheSameMesh) {
  std::vector<std::string> warnings;
  const QuadMesh a = read_mesh(data / "leaflet_chord_22.msh", {1e-3, 0}, warnings);
  const QuadMesh b = read_mesh(data / "leaflet_chord_41.msh", {1e-3, 0}, warnings);
  expect_leaflet_chord(a);
  expect_leaflet_chord(b);
  EXPECT_TRUE(warnings.empty());
}

TEST(ReadMesh, GeoIsMeshedIntoQuadsAtTheMeshSize) {
  std::vector<std::string> warnings;
  const QuadMesh coarse = read_mesh(data / "rectangle.geo", {1e-3, 0.5}, warnings);
  const QuadMesh fine = read_mesh(data / "rectangle.geo", {1e-3, 0.25}, warnings);
  std::printf(".geo: %lld quads at mesh_size 0.5, %lld at 0.25\n", static_cast<long long>(coarse.num_quads()),
              static_cast<long long>(fine.num_quads()));
  EXPECT_NEAR(total_area(coarse), 2e-6, 1e-15);
  EXPECT_NEAR(total_area(fine), 2e-6, 1e-15);
  EXPECT_GT(fine.num_quads(), 2 * coarse.num_quads());
  EXPECT_EQ(coarse.surface_names, std::vector<std::string>{"membrane"});
  ASSERT_NE(curve(coarse, "rim"), nullptr);
  double rim = 0;
  for (const auto& l : curve(coarse, "rim")->lines) rim += (coarse.nodes.col(l[0]) - coarse.nodes.col(l[1])).norm();
  EXPECT_NEAR(rim, 6e-3, 1e-15);
  EXPECT_TRUE(warnings.empty());  // all quads, no triangles
}

// A transfinite script computes its element counts from mesh_size while it is parsed, so the
// config's mesh_size must reach it before: as Mesh.MeshSizeMax (which geometry/*.geo take as
// their default) or as the ONELAB number Parameters/mesh_size.
TEST(ReadMesh, GeoTransfiniteCountsFollowTheMeshSize) {
  const auto onelab_only = write_temp("transfinite.geo",
                                      "DefineConstant[ mesh_size = {1.0, Name \"Parameters/mesh_size\"} ];\n"
                                      "n = Ceil(2 / mesh_size - 1e-9);\n"
                                      "Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 2, 0}; Point(4) = {0, 2, 0};\n"
                                      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                                      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                                      "Transfinite Curve{1, 2, 3, 4} = n + 1; Transfinite Surface{1}; Recombine Surface{1};\n"
                                      "Physical Surface(\"square\") = {1};\n");
  std::vector<std::string> warnings;
  const MeshIndex n05 = read_mesh(onelab_only, {1e-3, 0.5}, warnings).num_quads();
  const MeshIndex n025 = read_mesh(onelab_only, {1e-3, 0.25}, warnings).num_quads();
  const MeshIndex script_default = read_mesh(onelab_only, {1e-3, 0}, warnings).num_quads();
  std::filesystem::remove(onelab_only);
  // geometry/membrane_square.geo: side 10 mm, n = ceil(10 / mesh_size) per side.
  const auto membrane = std::filesystem::path(IB_SOURCE_DIR) / "geometry/membrane_square.geo";
  const MeshIndex m2 = read_mesh(membrane, {1e-3, 2.0}, warnings).num_quads();
  const MeshIndex m1 = read_mesh(membrane, {1e-3, 1.0}, warnings).num_quads();
  std::printf("transfinite 2 x 2: %lld quads at mesh_size 0.5, %lld at 0.25, %lld unset; membrane_square.geo: "
              "%lld at 2, %lld at 1\n", static_cast<long long>(n05), static_cast<long long>(n025),
              static_cast<long long>(script_default), static_cast<long long>(m2), static_cast<long long>(m1));
  EXPECT_EQ(n05, 4 * 4);
  EXPECT_EQ(n025, 8 * 8);
  EXPECT_EQ(script_default, 2 * 2);  // no mesh_size: the script's default 1.0
  EXPECT_EQ(m2, 5 * 5);
  EXPECT_EQ(m1, 10 * 10);
  EXPECT_TRUE(warnings.empty());
}

// geometry/ellipsoid.geo chooses its own quad recipe (simple recombination + subdivision:
// Blossom refuses periodic OCC faces). fibregen's defaults used to override it after parsing,
// and gmsh's error then ended the process (std::terminate).
TEST(ReadMesh, EllipsoidGeoMeshesWithItsOwnRecipe) {
  std::vector<std::string> warnings;
  const QuadMesh m = read_mesh(std::filesystem::path(IB_SOURCE_DIR) / "geometry/ellipsoid.geo", {1e-3, 1.0}, warnings);
  double worst = 0;  // |(x/a)^2 + (y/b)^2 + (z/c)^2 - 1| over the nodes
  for (MeshIndex k = 0; k < m.num_nodes(); ++k) {
    const Eigen::Vector3d p = m.nodes.col(k).cwiseQuotient(Eigen::Vector3d(7.5e-3, 5e-3, 5e-3));
    worst = std::max(worst, std::abs(p.squaredNorm() - 1));
  }
  // Prolate spheroid a = 7.5, b = c = 5 mm: A = 2 pi b^2 (1 + a / (b e) asin e), e^2 = 1 - b^2 / a^2.
  const double a = 7.5e-3, b = 5e-3, e = std::sqrt(1 - b * b / (a * a));
  const double exact = 2 * std::numbers::pi * b * b * (1 + a / (b * e) * std::asin(e));
  const double area_error = total_area(m) / exact - 1;
  std::printf("ellipsoid.geo at mesh_size 1: %lld quads, nodes off the surface by %.2g, area error %.3g\n",
              static_cast<long long>(m.num_quads()), worst, area_error);
  EXPECT_EQ(m.surface_names, std::vector<std::string>{"ellipsoid"});
  EXPECT_GT(m.num_quads(), 300);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(std::abs(area_error), 0.01);  // flat quads on a curved surface: a little less
  EXPECT_TRUE(warnings.empty());          // all quads
}

// gmsh failures of every kind become an InputError naming the file: a syntax error, a meshing
// error that gmsh 4.8 raised inside its parallel loop (std::terminate before), a bad CAD file.
TEST(ReadMesh, GmshFailuresAreInputErrors) {
  expect_read_error(write_temp("syntax.geo", "Point(1) = {0, 0, 0};\nthis is not geo;\n"), "syntax error", {1e-3, 0.5});
  expect_read_error(write_temp("blossom_sphere.geo", "SetFactory(\"OpenCASCADE\");\nSphere(1) = {0, 0, 0, 1};\n"
                                                     "Mesh.RecombinationAlgorithm = 3;\n"),
                    "Full-quad recombination not ready yet for periodic surfaces", {1e-3, 0.5});
  expect_read_error(write_temp("garbage.step", "ISO-10303-21;\nnot a step file\n"), "gmsh could not import it",
                    {1e-3, 0.5});
  expect_read_error(write_temp("garbage.igs", "not an iges file\n"), "gmsh", {1e-3, 0.5});
}

// gmsh 4.8.4 segfaults in Mesh.Algorithm = 8 (even on a unit square). .geo and CAD files are
// meshed in a child process, so the crash is an InputError naming the file and the signal, with
// gmsh's last error when it logged one; the child leaves no core file (core dumps allowed here,
// so one would appear in the working directory if the child did not switch them off).
TEST(ReadMesh, GmshCrashesAreInputErrors) {
  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_CORE, &saved), 0);
  const struct rlimit allowed = {saved.rlim_max, saved.rlim_max};
  ASSERT_EQ(::setrlimit(RLIMIT_CORE, &allowed), 0);
  const auto cores = [] {
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::current_path()))
      if (e.path().filename().string().rfind("core", 0) == 0) found.push_back(e.path().filename().string());
    return found;
  };
  const std::vector<std::string> cores_before = cores();
  expect_read_error(write_temp("algorithm8.geo", "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};\n"
                                                 "Point(4) = {0, 1, 0}; Line(1) = {1, 2}; Line(2) = {2, 3};\n"
                                                 "Line(3) = {3, 4}; Line(4) = {4, 1}; Curve Loop(1) = {1, 2, 3, 4};\n"
                                                 "Plane Surface(1) = {1}; Physical Surface(\"square\") = {1};\n"
                                                 "Mesh.Algorithm = 8; Mesh.RecombineAll = 1;\n"),
                    "gmsh crashed (signal 11, segmentation fault) while running or meshing the script", {1e-3, 0.2});
  // Here gmsh logs an error before it crashes: the message quotes it.
  expect_read_error(write_temp("algorithm8_sphere.geo", "SetFactory(\"OpenCASCADE\");\nSphere(1) = {0, 0, 0, 1};\n"
                                                        "Mesh.Algorithm = 8;\n"),
                    "gmsh's last message: Full-quad recombination not ready yet for periodic surfaces", {1e-3, 0.5});
  EXPECT_EQ(cores(), cores_before);
  ASSERT_EQ(::setrlimit(RLIMIT_CORE, &saved), 0);
  // The parent goes on meshing after a crash.
  std::vector<std::string> warnings;
  EXPECT_GT(read_mesh(data / "rectangle.geo", {1e-3, 0.5}, warnings).num_quads(), 0);
}

TEST(ReadMesh, StepIsImportedAndMeshed) {
  std::vector<std::string> warnings;
  const QuadMesh m = read_mesh(data / "rectangle.step", {1e-3, 0.5}, warnings);
  EXPECT_GT(m.num_quads(), 0);
  EXPECT_NEAR(total_area(m), 2e-6, 1e-15);
  EXPECT_EQ(m.surface_names, std::vector<std::string>{""});  // no physical groups: one unnamed surface
}

Eigen::Vector3d extent(const QuadMesh& m) { return m.nodes.rowwise().maxCoeff() - m.nodes.rowwise().minCoeff(); }

TEST(ReadMesh, IgesIsImportedAndMeshed) {
  // patch.igs: one bilinear B-spline patch, 2 x 1 in its unit, millimetres (unit flag 2).
  std::vector<std::string> warnings;
  const QuadMesh m = read_mesh(data / "patch.igs", {1e-3, 0.5}, warnings);
  std::printf(".igs: %lld quads, extent %.6g x %.6g x %.3g m (file: 2 x 1 mm)\n", static_cast<long long>(m.num_quads()),
              extent(m).x(), extent(m).y(), extent(m).z());
  EXPECT_GT(m.num_quads(), 0);
  EXPECT_NEAR(extent(m).x(), 2e-3, 1e-15);
  EXPECT_NEAR(extent(m).y(), 1e-3, 1e-15);
  EXPECT_NEAR(extent(m).z(), 0.0, 1e-15);
  EXPECT_NEAR(total_area(m), 2e-6, 1e-15);
}

// CAD files carry their unit, and OpenCASCADE converts from it: the size in metres is the
// file's, whatever the config's unit, which sets the unit of mesh_size (the same mesh here).
TEST(ReadMesh, CadSizeFollowsTheFileUnitAndMeshSizeTheConfigUnit) {
  std::vector<std::string> warnings;
  const QuadMesh mm = read_mesh(data / "patch.igs", {1e-3, 0.25}, warnings);      // config: mm, 0.25 mm
  const QuadMesh m = read_mesh(data / "patch.igs", {1.0, 0.25e-3}, warnings);     // config: m, 0.25 mm
  const QuadMesh metres = read_mesh(data / "patch_m.igs", {1.0, 0.25}, warnings);  // unit flag M: 2 x 1 m
  const QuadMesh step = read_mesh(data / "rectangle.step", {1.0, 0.5e-3}, warnings);  // STEP in mm, config m
  std::printf("patch.igs: %lld quads (unit mm) and %lld (unit m); patch_m.igs: extent %.6g x %.6g m, %lld quads; "
              "rectangle.step (unit m): extent %.6g x %.6g m\n",
              static_cast<long long>(mm.num_quads()), static_cast<long long>(m.num_quads()), extent(metres).x(),
              extent(metres).y(), static_cast<long long>(metres.num_quads()), extent(step).x(), extent(step).y());
  EXPECT_NEAR(extent(m).x(), 2e-3, 1e-15);
  EXPECT_NEAR(extent(m).y(), 1e-3, 1e-15);
  EXPECT_EQ(m.num_quads(), mm.num_quads());
  EXPECT_GT(mm.num_quads(), 8);  // 2 x 1 mm at 0.25 mm: more than the 0.5 mm mesh's 8
  EXPECT_NEAR(extent(metres).x(), 2.0, 1e-12);
  EXPECT_NEAR(extent(metres).y(), 1.0, 1e-12);
  EXPECT_EQ(metres.num_quads(), mm.num_quads());  // 2 x 1 m at 0.25 m: the same mesh, scaled
  EXPECT_NEAR(extent(step).x(), 2e-3, 1e-15);
  EXPECT_NEAR(extent(step).y(), 1e-3, 1e-15);
}

TEST(ReadMesh, StlTrianglesAreSplitWithAWarning) {
  std::vector<std::string> warnings;
  const QuadMesh m = read_mesh(data / "square.stl", {1e-3, 0}, warnings);
  EXPECT_EQ(m.num_quads(), 6);
  EXPECT_NEAR(total_area(m), 1e-6, 1e-20);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("2 triangles split into three quads each"), std::string::npos) << warnings[0];
  EXPECT_EQ(m.surface_names, std::vector<std::string>{"square"});  // the STL solid's name
}

TEST(ReadMesh, ObjObjectNamesAreSurfaces) {
  std::vector<std::string> warnings;
  const QuadMesh m = read_mesh(data / "two_leaflets.obj", {1.0, 0}, warnings);
  EXPECT_EQ(m.num_quads(), 3);
  ASSERT_EQ(m.surface_names.size(), 2u);
  EXPECT_EQ(m.surface_names[0], "anterior");
  EXPECT_EQ(m.surface_names[1], "posterior");
  EXPECT_EQ(m.quad_surface, (std::vector<int>{0, 0, 1}));
  EXPECT_NEAR(total_area(m), 3.0, 1e-14);
  EXPECT_TRUE(warnings.empty());
}

// fibregen's .msh reader (msh_reader.cpp) against gmsh's: the same quads with the same corners
// in the same order, the same groups and curves (node numbering may differ).
void expect_same_as_gmsh(const std::filesystem::path& file) {
  std::vector<std::string> w1, w2;
  MeshImportOptions own{1e-3, 0}, gmsh{1e-3, 0};
  gmsh.gmsh_msh_reader = true;
  const QuadMesh a = read_mesh(file, own, w1), b = read_mesh(file, gmsh, w2);
  SCOPED_TRACE(file.filename().string());
  ASSERT_EQ(a.num_quads(), b.num_quads());
  double worst = 0;
  for (MeshIndex q = 0; q < a.num_quads(); ++q) {
    const auto ca = quad_corners(a, q), cb = quad_corners(b, q);
    for (int k = 0; k < 4; ++k) worst = std::max(worst, (ca[static_cast<std::size_t>(k)] - cb[static_cast<std::size_t>(k)]).norm());
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_EQ(a.quad_surface, b.quad_surface);
  EXPECT_EQ(a.surface_names, b.surface_names);
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (std::size_t c = 0; c < a.curves.size(); ++c) {
    EXPECT_EQ(a.curves[c].name, b.curves[c].name);
    ASSERT_EQ(a.curves[c].lines.size(), b.curves[c].lines.size());
    for (std::size_t l = 0; l < a.curves[c].lines.size(); ++l)
      for (int e = 0; e < 2; ++e)
        EXPECT_EQ(a.nodes.col(a.curves[c].lines[l][static_cast<std::size_t>(e)]),
                  b.nodes.col(b.curves[c].lines[l][static_cast<std::size_t>(e)]));
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t p = 0; p < a.points.size(); ++p) EXPECT_EQ(a.points[p].name, b.points[p].name);
  EXPECT_EQ(w1, w2);
  std::printf("%s: %lld quads, own reader = gmsh reader\n", file.filename().c_str(), static_cast<long long>(a.num_quads()));
}

TEST(ReadMesh, OwnMshReaderMatchesGmsh) {
  for (const char* f : {"leaflet_chord_22.msh", "leaflet_chord_41.msh", "rectangle_quads_41.msh",
                        "rectangle_quads_22.msh", "rectangle_triangles_22.msh", "rectangle_parametric_41.msh"})
    expect_same_as_gmsh(data / f);
}

TEST(ReadMesh, ErrorsNameTheFileAndTheProblem) {
  expect_read_error(data / "missing.msh", "no such mesh file");
  // A 9-node quadrangle (gmsh type 10).
  expect_read_error(write_temp("quad9.msh",
                               "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n9\n1 0 0 0\n2 2 0 0\n3 2 2 0\n4 0 2 0\n"
                               "5 1 0 0\n6 2 1 0\n7 1 2 0\n8 0 1 0\n9 1 1 0\n$EndNodes\n$Elements\n1\n"
                               "1 10 2 1 1 1 2 3 4 5 6 7 8 9\n$EndElements\n"),
                    "Quadrilateral 9");
  expect_read_error(write_temp("garbage.msh", "this is not a mesh\n"), "garbage.msh");
  expect_read_error(write_temp("truncated.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n"),
                    "unexpected end of file");
  expect_read_error(write_temp("badnode.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n"
                                              "$Elements\n1\n1 3 2 1 1 1 2 3 4\n$EndElements\n"),
                    "refers to node 2, which the mesh does not define");
  expect_read_error(write_temp("notanumber.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 x 0\n$EndNodes\n"),
                    "line 6: expected a number, got 'x'");
  expect_read_error(write_temp("pentagon.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n"),
                    "5-vertex polygon");
  expect_read_error(data / "rectangle.step", "needs \"mesh_size\"");
  expect_read_error(write_temp("lines_only.msh",
                               "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 0 0\n$EndNodes\n"
                               "$Elements\n1\n1 1 2 1 1 1 2\n$EndElements\n"),
                    "no surface elements");
}

}  // namespace
}  // namespace fg
