// ibpost's files: elements.csv (exact columns, round-trip numbers), summary.json, probes.csv
// parsing and valve events, the .vtp files read back with VTK (no zlib), .npy, plane traces,
// and the staging folder that leaves nothing behind on failure.
#include "post/elements_csv.hpp"
#include "post/plot_data.hpp"
#include "post/probe_series.hpp"
#include "post/staged_output.hpp"
#include "post/summary_json.hpp"
#include "post/vtk_output.hpp"

#include "network/input_error.hpp"
#include "test_networks.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace fg {
namespace {

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("ibpost_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Stretched {
  Network net = testing::planar_network(4, 3);
  PostModel model = build_post_model(net, "test");
  Eigen::Matrix3Xd X;
  ElementFields fields;
  SegmentFields segments;
  Stretched() {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    A(0, 0) = 1.2;
    X = testing::mapped(net.points, A);
    fields = compute_element_fields(model, X);
    segments = compute_segment_fields(model, X);
  }
};

TEST(ElementsCsv, ExactColumnsAndRoundTripNumbers) {
  const Stretched s;
  const auto dir = scratch("csv");
  write_elements_csv(dir / "elements.csv", s.model, s.fields);
  std::ifstream in(dir / "elements.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "element,region,area,principal_green_strain,principal_stretch,principal_eng_strain,"
                  "fibre1_strain,fibre2_strain,fibre1_piola,fibre2_piola,fold_angle_deg,"
                  "reference_fold_angle_deg");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string id, region, area, e1;
    std::getline(row, id, ',');
    std::getline(row, region, ',');
    std::getline(row, area, ',');
    std::getline(row, e1, ',');
    EXPECT_EQ(std::stoul(id), rows);
    EXPECT_EQ(region, "leaflet");
    EXPECT_EQ(std::stod(area), s.fields.area[rows]);  // bit for bit
    EXPECT_EQ(std::stod(e1), s.fields.principal_green_strain[rows]);
    std::string rest, fold, reference;  // the two last columns
    for (int c = 0; c < 6; ++c) std::getline(row, rest, ',');
    std::getline(row, fold, ',');
    std::getline(row, reference, ',');
    EXPECT_EQ(std::stod(fold), s.fields.fold_angle_deg[rows]);
    EXPECT_EQ(std::stod(reference), s.model.reference_fold_angle_deg[rows]);
    EXPECT_FALSE(std::getline(row, rest, ','));
    ++rows;
  }
  EXPECT_EQ(rows, s.net.elements.size());
  EXPECT_FALSE(fs::exists(dir / "elements.csv.tmp"));
  fs::remove_all(dir);
}

TEST(SummaryJson, HoldsRegionMaximaAndProbes) {
  const Stretched s;
  SummaryInput in;
  in.generator = "test";
  in.chosen = summarise_frame(s.model, s.fields, s.segments, s.X, 0.25, 3);
  in.frames = {in.chosen};
  ProbeSeries p;
  p.names = {"dp_valve", "flow", "orifice_area"};
  p.time = {0, 1, 2, 3, 4};
  p.columns = {{10, -30, 5, 0, 1}, {0, 1e-5, 2e-5, 0, 0}, {0, 2, 4, 1, 0}};
  in.probe_file = "probes.csv";
  in.valve = valve_events(p, ProbeColumns{});
  in.probe_names = p.names;
  const auto j = nlohmann::json::parse(summary_json_text(in));
  EXPECT_EQ(j["format"], "ibpost-summary");
  const auto& e1 = j["frame"]["regions"]["leaflet"]["maxima"]["principal_green_strain"];
  EXPECT_NEAR(e1["max"].get<double>(), (1.2 * 1.2 - 1) / 2, 1e-13);
  EXPECT_EQ(e1["position"].size(), 3u);
  EXPECT_EQ(j["frame"]["step"], 3);
  // Fold angles (crimping): the planar net stays flat under an in-plane stretch.
  for (const auto* fold : {&j["frame"]["regions"]["leaflet"]["fold_angle_deg"],
                           &j["frame"]["regions"]["leaflet"]["reference_fold_angle_deg"],
                           &j["frame"]["fold_angle_deg"], &j["frame"]["reference_fold_angle_deg"],
                           &j["frames"][0]["fold_angle_deg"],
                           &j["frames"][0]["fold_angle_deg_by_region"]["leaflet"]}) {
    ASSERT_TRUE(fold->is_object()) << *fold;
    for (const char* key : {"max", "p95", "mean", "fraction_above_30"}) {
      ASSERT_TRUE(fold->contains(key)) << key;
      EXPECT_LT(std::abs((*fold)[key].get<double>()), 1e-12) << key;
    }
  }
  EXPECT_TRUE(j["frame"]["regions"]["leaflet"]["maxima"].contains("fold_angle_deg"));
  EXPECT_TRUE(j["frames"][0].contains("max_principal_green_strain"));  // older keys unchanged
  EXPECT_EQ(j["probes"]["peak_pressure_difference"]["value"], -30);
  EXPECT_EQ(j["probes"]["peak_pressure_difference"]["time"], 1);
  // Threshold 0.4 (10 % of 4): opens between t = 0 and 1 at 0.2, closes between 3 and 4 at 3.6.
  ASSERT_EQ(j["probes"]["opening_times"].size(), 1u);
  EXPECT_NEAR(j["probes"]["opening_times"][0].get<double>(), 0.2, 1e-15);
  EXPECT_NEAR(j["probes"]["closing_times"][0].get<double>(), 3.6, 1e-15);
}

TEST(ProbeSeries, ReadsAndExplainsMissingColumns) {
  const auto dir = scratch("probes");
  std::ofstream(dir / "probes.csv") << "time,p_up,p_down\n0,1,2\n0.1,3,4\n";
  const ProbeSeries p = read_probes(dir / "probes.csv");
  EXPECT_EQ(p.names, (std::vector<std::string>{"p_up", "p_down"}));
  EXPECT_EQ(p.columns[1][1], 4);
  const ValveEvents v = valve_events(p, ProbeColumns{});
  EXPECT_FALSE(v.peak_pressure_difference);
  EXPECT_FALSE(v.max_orifice_area);
  EXPECT_EQ(v.notes.size(), 3u);

  std::ofstream(dir / "bad.csv") << "time,a\n0,1\n0.1,x\n";
  try {
    read_probes(dir / "bad.csv");
    FAIL();
  } catch (const InputError& e) {
    std::printf("message: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos);
  }
  std::ofstream(dir / "short.csv") << "time,a,b\n0,1\n";
  EXPECT_THROW(read_probes(dir / "short.csv"), InputError);
  EXPECT_THROW(read_probes(dir / "missing.csv"), InputError);
  fs::remove_all(dir);
}

vtkSmartPointer<vtkPolyData> read_vtp(const fs::path& file) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  return r->GetOutput();
}

TEST(VtkOutput, SurfaceAndFibresReadBack) {
  const Stretched s;
  const auto dir = scratch("vtk");
  for (auto c : {VtkCompression::none, VtkCompression::lz4}) {
    write_surface_vtp(dir / "surface.vtp", s.model, s.fields, c);
    write_fibres_vtp(dir / "fibres.vtp", s.model, s.X, s.segments, c);
    const std::string head = slurp(dir / "surface.vtp").substr(0, 400);
    EXPECT_EQ(head.find("ZLib"), std::string::npos);
    EXPECT_EQ(head.find("LZ4") != std::string::npos, c == VtkCompression::lz4);

    auto surface = read_vtp(dir / "surface.vtp");
    const auto n = static_cast<vtkIdType>(s.net.elements.size());
    ASSERT_EQ(surface->GetNumberOfCells(), n);
    ASSERT_EQ(surface->GetNumberOfPoints(), 4 * n);  // 4 points per element, not shared
    for (const auto& q : surface_fields(s.fields)) {  // float32 in the file
      vtkDataArray* a = surface->GetCellData()->GetArray(q.name);
      ASSERT_NE(a, nullptr) << q.name;
      EXPECT_EQ(a->GetTuple1(n - 1), static_cast<float>((*q.values)[n - 1])) << q.name;
    }
    double x[3];
    surface->GetPoint(4 * 2 + 3, x);  // element 2, node N4
    EXPECT_LT((Eigen::Vector3d(x[0], x[1], x[2]) - s.fields.nodes[2][3]).norm(), 1e-9);
    ASSERT_NE(surface->GetPointData()->GetArray("displacement"), nullptr);
    ASSERT_NE(surface->GetCellData()->GetArray("green_strain"), nullptr);
    ASSERT_NE(surface->GetCellData()->GetArray("fold_angle_deg"), nullptr);
    ASSERT_NE(surface->GetCellData()->GetArray("reference_fold_angle_deg"), nullptr);
    EXPECT_EQ(surface->GetCellData()->GetArray("reference_fold_angle_deg")->GetTuple1(n - 1),
              static_cast<float>(s.model.reference_fold_angle_deg[n - 1]));
    EXPECT_EQ(surface->GetCellData()->GetArray("green_strain")->GetNumberOfComponents(), 6);

    auto fibres = read_vtp(dir / "fibres.vtp");
    EXPECT_EQ(fibres->GetNumberOfCells(), static_cast<vtkIdType>(s.net.segments.size()));
    EXPECT_EQ(fibres->GetNumberOfPoints(), s.net.num_points());
    EXPECT_EQ(fibres->GetCellData()->GetArray("stretch")->GetTuple1(5), static_cast<float>(s.segments.stretch[5]));
    EXPECT_EQ(fibres->GetCellData()->GetArray("chord")->GetTuple1(0), -1);
    ASSERT_NE(fibres->GetCellData()->GetArray("force"), nullptr);
  }
  fs::remove_all(dir);
}

TEST(PlotData, NpyHeaderAndPlaneTrace) {
  const auto dir = scratch("npy");
  const std::vector<double> v = {1, 2, 3, 4, 5, 6};
  write_npy(dir / "a.npy", v.data(), {2, 3});
  const std::string bytes = slurp(dir / "a.npy");
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  const std::size_t header = static_cast<unsigned char>(bytes[8]) + 256 * static_cast<unsigned char>(bytes[9]);
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_NE(bytes.find("'shape': (2,3)"), std::string::npos);
  EXPECT_EQ(bytes.size(), 10 + header + 6 * sizeof(double));
  fs::remove_all(dir);

  // A unit square in z = 0 cut by the plane y = 0.25: one segment from x = 0 to 1 (two
  // triangles, so two pieces).
  const QuadNodes q = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
                       Eigen::Vector3d(0, 1, 0)};
  const auto trace = plane_trace({q}, 1, 0.25);
  ASSERT_EQ(trace.size(), 2u);
  double length = 0;
  for (const auto& t : trace) {
    EXPECT_EQ(t[1], 0.0);  // v = z = 0
    length += std::abs(t[2] - t[0]);
  }
  EXPECT_NEAR(length, 1.0, 1e-15);
}

TEST(StagedOutput, LeavesNothingOnFailureAndReplacesOnCommit) {
  const auto root = scratch("stage");
  {
    StagedOutput out(root / "post");
    std::ofstream(out.dir() / "a.txt") << "half";
  }  // not committed: as if an error was thrown
  EXPECT_FALSE(fs::exists(root / "post"));
  EXPECT_TRUE(fs::is_empty(root));
  {
    StagedOutput out(root / "post");
    std::ofstream(out.dir() / "a.txt") << "one";
    out.commit();
  }
  {
    StagedOutput out(root / "post");
    std::ofstream(out.dir() / "a.txt") << "two";
    out.commit();
  }
  EXPECT_EQ(slurp(root / "post" / "a.txt"), "two");
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
  fs::remove_all(root);
}

// The orifice probe's area includes the tube section outside the closed leaflets: the same
// opening on top of a constant area gives the same times (threshold from the minimum).
TEST(ValveEvents, OpeningTimesDoNotDependOnTheClosedArea) {
  ProbeSeries p;
  p.names = {"orifice_area"};
  p.time = {0, 1, 2, 3, 4};
  for (double closed : {0.0, 2.0e-3}) {
    p.columns = {{closed, closed + 2e-4, closed + 4e-4, closed + 1e-4, closed}};
    const ValveEvents v = valve_events(p, ProbeColumns{});
    ASSERT_EQ(v.opening_times.size(), 1u) << closed;
    ASSERT_EQ(v.closing_times.size(), 1u) << closed;
    EXPECT_NEAR(v.open_threshold, closed + 0.4e-4, 1e-15);
    EXPECT_NEAR(v.opening_times[0], 0.2, 1e-9);
    EXPECT_NEAR(v.closing_times[0], 3.6, 1e-9);
  }
  p.columns = {{2e-3, 2e-3, 2e-3, 2e-3, 2e-3}};  // never changes: no events, a note
  const ValveEvents still = valve_events(p, ProbeColumns{});
  EXPECT_TRUE(still.opening_times.empty());
  EXPECT_FALSE(still.notes.empty());
}

}  // namespace
}  // namespace fg
