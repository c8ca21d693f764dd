// IBAMR structure files and the ParaView .vtp: read back and compared with the network.
#include "export/ibamr_export.hpp"
#include "export/vtk_export.hpp"

#include "construct/build_network.hpp"
#include "checks/mesh_checks.hpp"
#include "mesh/read_mesh.hpp"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fg {
namespace {

Network leaflet_with_chord() {
  std::vector<std::string> warnings;
  QuadMesh mesh = read_mesh(IB_SOURCE_DIR "/tests/data/meshes/leaflet_chord_22.msh", {1e-3, 0}, warnings);
  check_and_repair_mesh(mesh, "leaflet_chord_22.msh", warnings);
  return build_network(mesh, parse_fibregen_config(R"({"unit": "mm",
      "surfaces": {"leaflet": {"E": 5.4e6, "thickness": 1e-4}}, "chords": {"chord_*": {"E": 3e8, "area": 4e-7}},
      "tethers": {"annulus": {"stiffness": 1e4}, "papillary_*": {"stiffness": 1e5}}})", "c.json"), warnings);
}

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("fibregen_export_" + std::to_string(::getpid()) + "_" + name);
}

TEST(IbamrExport, FilesHoldTheNetwork0Based) {
  const Network n = leaflet_with_chord();
  const auto prefix = temp("leaflet");
  write_ibamr_structure(prefix, n);
  std::ifstream vertex(prefix.string() + ".vertex"), spring(prefix.string() + ".spring"), target(prefix.string() + ".target");
  Index count = 0;
  vertex >> count;
  ASSERT_EQ(count, n.num_points());
  for (Index k = 0; k < count; ++k) {
    double x, y, z;
    vertex >> x >> y >> z;
    EXPECT_EQ(Eigen::Vector3d(x, y, z), Eigen::Vector3d(n.points.col(k)));  // round-trips exactly
  }
  spring >> count;
  ASSERT_EQ(count, static_cast<Index>(n.segments.size()));
  for (const Segment& s : n.segments) {
    Index i, j;
    double k, r;
    spring >> i >> j >> k >> r;
    EXPECT_EQ(i, s.i);
    EXPECT_EQ(j, s.j);
    EXPECT_EQ(k, s.stiffness);
    EXPECT_EQ(r, s.rest_length);
  }
  target >> count;
  ASSERT_EQ(count, 3);
  for (const Tether& t : n.tethers) {
    Index i;
    double k;
    target >> i >> k;
    EXPECT_EQ(i, t.point);
    EXPECT_EQ(k, t.stiffness);
  }
  EXPECT_FALSE(std::filesystem::exists(prefix.string() + ".vertex.tmp-" + std::to_string(::getpid())));
  for (const char* suffix : {".vertex", ".spring", ".target"}) std::filesystem::remove(prefix.string() + suffix);
}

TEST(VtkExport, PolyDataHoldsPointsLinesAndData) {
  const Network n = leaflet_with_chord();
  const auto file = temp("leaflet.vtp");
  write_network_vtp(file, n);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), n.num_points());
  ASSERT_EQ(poly->GetNumberOfLines(), static_cast<vtkIdType>(n.segments.size()));
  vtkDataArray* region = poly->GetCellData()->GetArray("region");
  vtkDataArray* chord = poly->GetCellData()->GetArray("chord");
  vtkDataArray* stiffness = poly->GetCellData()->GetArray("stiffness");
  ASSERT_NE(region, nullptr);
  ASSERT_NE(chord, nullptr);
  ASSERT_NE(stiffness, nullptr);
  ASSERT_NE(poly->GetCellData()->GetArray("rest_length"), nullptr);
  ASSERT_NE(poly->GetCellData()->GetArray("material"), nullptr);
  for (vtkIdType k = 0; k < 16; ++k) EXPECT_EQ(region->GetTuple1(k), 0);  // leaflet fibres
  for (vtkIdType k = 16; k < 20; ++k) {                                    // the chord's segments
    EXPECT_EQ(region->GetTuple1(k), -1);
    EXPECT_EQ(chord->GetTuple1(k), 0);
  }
  for (vtkIdType k = 0; k < poly->GetNumberOfLines(); ++k)
    EXPECT_EQ(stiffness->GetTuple1(k), n.segments[static_cast<std::size_t>(k)].stiffness);
  EXPECT_EQ(poly->GetPointData()->GetArray("tether_stiffness")->GetTuple1(n.chords[0].points[0]), 1e5);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace fg
