// The only translation unit of libfibregen that includes VTK.
#include "export/vtk_export.hpp"

#include "construct/segment_owner.hpp"
#include "network/atomic_file.hpp"
#include "network/input_error.hpp"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

namespace fg {
namespace {

template <class Array>
vtkNew<Array> named_array(const char* name, vtkIdType n) {
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

}  // namespace

void write_network_vtp(const std::filesystem::path& file, const Network& network) {
  const vtkIdType np = network.num_points();
  const auto ns = static_cast<vtkIdType>(network.segments.size());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  for (vtkIdType k = 0; k < np; ++k) points->SetPoint(k, network.points(0, k), network.points(1, k), network.points(2, k));

  // Lines in VTK 9's offsets/connectivity layout: line k joins connectivity[2k], [2k+1].
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(ns + 1);
  connectivity->SetNumberOfValues(2 * ns);
  for (vtkIdType k = 0; k < ns; ++k) {
    offsets->SetValue(k, 2 * k);
    connectivity->SetValue(2 * k, network.segments[static_cast<std::size_t>(k)].i);
    connectivity->SetValue(2 * k + 1, network.segments[static_cast<std::size_t>(k)].j);
  }
  offsets->SetValue(ns, 2 * ns);
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);

  const std::vector<SegmentOwner> owner = segment_owners(network);
  auto region = named_array<vtkIntArray>("region", ns);
  auto material = named_array<vtkIntArray>("material", ns);
  auto chord = named_array<vtkIntArray>("chord", ns);
  auto stiffness = named_array<vtkDoubleArray>("stiffness", ns);
  auto rest = named_array<vtkDoubleArray>("rest_length", ns);
  for (vtkIdType k = 0; k < ns; ++k) {
    const SegmentOwner& o = owner[static_cast<std::size_t>(k)];
    region->SetValue(k, static_cast<int>(o.region));
    material->SetValue(k, o.region >= 0 ? static_cast<int>(network.regions[static_cast<std::size_t>(o.region)].material) : -1);
    chord->SetValue(k, static_cast<int>(o.chord));
    stiffness->SetValue(k, network.segments[static_cast<std::size_t>(k)].stiffness);
    rest->SetValue(k, network.segments[static_cast<std::size_t>(k)].rest_length);
  }
  for (vtkDataArray* a : {static_cast<vtkDataArray*>(region), static_cast<vtkDataArray*>(material),
                          static_cast<vtkDataArray*>(chord), static_cast<vtkDataArray*>(stiffness),
                          static_cast<vtkDataArray*>(rest)})
    poly->GetCellData()->AddArray(a);
  auto tether = named_array<vtkDoubleArray>("tether_stiffness", np);
  tether->FillValue(0.0);
  for (const Tether& t : network.tethers) tether->SetValue(t.point, t.stiffness);
  poly->GetPointData()->AddArray(tether);

  commit_file_atomically(file, [&](const std::filesystem::path& temporary) {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();  // raw binary
    writer->SetCompressorTypeToNone();
    if (writer->Write() != 1) throw InputError(fmt::format("{}: VTK could not write it", file.string()));
  });
}

}  // namespace fg
