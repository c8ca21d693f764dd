#include "post/vtk_output.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fg {
namespace {

// A VTK view of our memory: no copy (save = 1: VTK does not free it). The writer only reads.
vtkNew<vtkDoubleArray> wrap(const char* name, const double* data, vtkIdType tuples, int components) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetArray(const_cast<double*>(data), tuples * components, 1);
  return a;
}

vtkNew<vtkCellArray> cells(vtkIdType count, vtkIdType points_per_cell,
                           const std::vector<vtkIdType>* connectivity) {
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfValues(count + 1);
  for (vtkIdType k = 0; k <= count; ++k) offsets->SetValue(k, k * points_per_cell);
  if (connectivity) {
    conn->SetNumberOfValues(static_cast<vtkIdType>(connectivity->size()));
    std::copy(connectivity->begin(), connectivity->end(), conn->GetPointer(0));
  } else {
    conn->SetNumberOfValues(count * points_per_cell);
    for (vtkIdType k = 0; k < count * points_per_cell; ++k) conn->SetValue(k, k);
  }
  vtkNew<vtkCellArray> c;
  c->SetData(offsets, conn);
  return c;
}

void write_polydata(const std::filesystem::path& file, vtkPolyData* data, VtkCompression compression) {
  auto tmp = file;
  tmp += ".tmp";
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(tmp.c_str());
  w->SetInputData(data);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary, not base64
  w->SetHeaderTypeToUInt64();
  if (compression == VtkCompression::lz4)
    w->SetCompressorTypeToLZ4();
  else
    w->SetCompressorTypeToNone();
  if (w->Write() != 1 || w->GetErrorCode() != 0) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(fmt::format("{}: VTK writer failed", file.string()));
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace

void write_surface_vtp(const std::filesystem::path& file, const Network& net,
                       const ElementFields& f, VtkCompression compression) {
  const auto n = static_cast<vtkIdType>(f.size());
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetData(wrap("points", f.nodes.empty() ? nullptr : f.nodes[0][0].data(), 4 * n, 3));
  poly->SetPoints(points);
  poly->SetPolys(cells(n, 4, nullptr));

  vtkCellData* cd = poly->GetCellData();
  for (const NamedField& q : scalar_fields(f)) cd->AddArray(wrap(q.name, q.values->data(), n, 1));
  if (n > 0) {
    cd->AddArray(wrap("normal", f.normal[0].data(), n, 3));
    cd->AddArray(wrap("principal_direction", f.principal_direction[0].data(), n, 3));
    cd->AddArray(wrap("green_strain", f.green_strain[0].data(), n, 6));
  }
  vtkNew<vtkIntArray> region, element;
  region->SetName("region");
  element->SetName("element");
  region->SetNumberOfValues(n);
  element->SetNumberOfValues(n);
  for (vtkIdType k = 0; k < n; ++k) {
    region->SetValue(k, static_cast<int>(net.elements[k].region));
    element->SetValue(k, static_cast<int>(k));
  }
  cd->AddArray(region);
  cd->AddArray(element);
  cd->SetActiveScalars("principal_green_strain");
  if (n > 0) {
    poly->GetPointData()->AddArray(wrap("displacement", f.displacement[0][0].data(), 4 * n, 3));
    poly->GetPointData()->SetActiveVectors("displacement");
  }
  write_polydata(file, poly, compression);
}

void write_fibres_vtp(const std::filesystem::path& file, const Network& net,
                      const Eigen::Matrix3Xd& X, const SegmentFields& f,
                      VtkCompression compression) {
  const auto ns = static_cast<vtkIdType>(net.segments.size());
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetData(wrap("points", X.data(), X.cols(), 3));
  poly->SetPoints(points);

  std::vector<vtkIdType> conn(2 * ns);
  for (vtkIdType k = 0; k < ns; ++k) {
    conn[2 * k] = net.segments[k].i;
    conn[2 * k + 1] = net.segments[k].j;
  }
  poly->SetLines(cells(ns, 2, &conn));

  vtkCellData* cd = poly->GetCellData();
  cd->AddArray(wrap("stretch", f.stretch.data(), ns, 1));
  cd->AddArray(wrap("force", f.force.data(), ns, 1));
  cd->AddArray(wrap("stress", f.stress.data(), ns, 1));
  vtkNew<vtkIntArray> kind, chord;
  kind->SetName("kind");
  chord->SetName("chord");
  kind->SetNumberOfValues(ns);
  chord->SetNumberOfValues(ns);
  for (vtkIdType k = 0; k < ns; ++k) {
    kind->SetValue(k, 0);
    chord->SetValue(k, -1);
  }
  for (std::size_t c = 0; c < net.chords.size(); ++c)
    for (Index s : net.chords[c].segments) {
      kind->SetValue(s, 1);
      chord->SetValue(s, static_cast<int>(c));
    }
  cd->AddArray(kind);
  cd->AddArray(chord);
  cd->SetActiveScalars("stretch");

  const Eigen::Matrix3Xd u = X - net.points;
  poly->GetPointData()->AddArray(wrap("displacement", u.data(), u.cols(), 3));
  write_polydata(file, poly, compression);
}

FluidSlice read_fluid_slice(const std::filesystem::path& vti, int normal_axis, double at) {
  if (!std::filesystem::is_regular_file(vti))
    throw InputError(fmt::format("{}: no such fluid snapshot", vti.string()));
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(vti.c_str()))
    throw InputError(fmt::format("{}: not a VTK image data (.vti) file", vti.string()));
  reader->SetFileName(vti.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || image == nullptr)
    throw InputError(fmt::format("{}: VTK could not read the snapshot", vti.string()));

  FluidSlice s;
  vtkDataArray* velocity = image->GetPointData()->GetArray("velocity");
  if (!velocity) {
    velocity = image->GetCellData()->GetArray("velocity");
    s.cell_data = velocity != nullptr;
  }
  if (!velocity || velocity->GetNumberOfComponents() != 3)
    throw InputError(fmt::format(
        "{}: no 3-component \"velocity\" array in the point or cell data", vti.string()));

  int dims[3];
  double origin[3], spacing[3];
  image->GetDimensions(dims);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  // Sample positions along each axis: points, or cell centres for cell data.
  int n[3];
  double first[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = s.cell_data ? std::max(1, dims[a] - 1) : dims[a];
    first[a] = origin[a] + (s.cell_data ? spacing[a] / 2 : 0.0);
  }
  if (static_cast<vtkIdType>(n[0]) * n[1] * n[2] != velocity->GetNumberOfTuples())
    throw InputError(fmt::format("{}: \"velocity\" has {} tuples, the grid {}x{}x{}",
                                 vti.string(), velocity->GetNumberOfTuples(), n[0], n[1], n[2]));

  s.normal_axis = normal_axis;
  s.u_axis = normal_axis == 0 ? 1 : 0;
  s.v_axis = normal_axis == 2 ? 1 : 2;
  const int a = normal_axis;
  if (!std::isfinite(at)) at = first[a] + spacing[a] * (n[a] - 1) / 2;
  const int k = std::clamp(static_cast<int>(std::lround((at - first[a]) / spacing[a])), 0, n[a] - 1);
  s.at = first[a] + k * spacing[a];
  s.nu = n[s.u_axis];
  s.nv = n[s.v_axis];
  s.u0 = first[s.u_axis];
  s.u1 = first[s.u_axis] + (s.nu - 1) * spacing[s.u_axis];
  s.v0 = first[s.v_axis];
  s.v1 = first[s.v_axis] + (s.nv - 1) * spacing[s.v_axis];
  s.speed.resize(static_cast<std::size_t>(s.nu) * s.nv);
  for (int iv = 0; iv < s.nv; ++iv)
    for (int iu = 0; iu < s.nu; ++iu) {
      int ijk[3];
      ijk[a] = k;
      ijk[s.u_axis] = iu;
      ijk[s.v_axis] = iv;
      const vtkIdType id = ijk[0] + static_cast<vtkIdType>(n[0]) * (ijk[1] + static_cast<vtkIdType>(n[1]) * ijk[2]);
      double u[3];
      velocity->GetTuple(id, u);
      s.speed[static_cast<std::size_t>(iv) * s.nu + iu] = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    }
  return s;
}

}  // namespace fg
