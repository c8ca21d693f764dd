#include "post/vtk_output.hpp"

#include "network/input_error.hpp"

#include <fmt/format.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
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
#include <cstdint>
#include <limits>
#include <type_traits>
#include <stdexcept>

namespace fg {
namespace {

// The .vtp files are for looking at: float32 values (7 digits; elements.csv and
// summary.json keep full double precision) halve the bytes, which at 1e6 elements are most
// of the cost of a frame.
vtkFloatArray* float_array(vtkDataSetAttributes* data, const char* name, vtkIdType tuples, int components) {
  auto* a = vtkFloatArray::SafeDownCast(data->GetArray(name));
  if (!a) {
    vtkNew<vtkFloatArray> created;
    created->SetName(name);
    created->SetNumberOfComponents(components);
    data->AddArray(created);
    a = created;
  }
  a->SetNumberOfTuples(tuples);  // no reallocation when the size is unchanged
  return a;
}

void fill(vtkFloatArray* a, const double* data) {
  float* out = a->GetPointer(0);
  const vtkIdType n = a->GetNumberOfValues();
  for (vtkIdType k = 0; k < n; ++k) out[k] = static_cast<float>(data[k]);
}

void set_float(vtkDataSetAttributes* data, const char* name, const double* values, vtkIdType tuples,
               int components) {
  fill(float_array(data, name, tuples, components), values);
}

vtkNew<vtkIntArray> int_array(const char* name, vtkIdType n) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

// Cells of `points_per_cell` points each, connectivity conn(k) for k < count * points_per_cell,
// stored with 32-bit indices when they fit (half the bytes of VTK's default 64-bit ids).
template <class Conn>
vtkNew<vtkCellArray> cells(vtkIdType count, vtkIdType points_per_cell, vtkIdType num_points, Conn conn) {
  vtkNew<vtkCellArray> c;
  const vtkIdType total = count * points_per_cell;
  auto fill_cells = [&](auto& offsets, auto& connectivity) {
    offsets->SetNumberOfValues(count + 1);
    connectivity->SetNumberOfValues(total);
    auto* o = offsets->GetPointer(0);
    auto* x = connectivity->GetPointer(0);
    using O = std::remove_pointer_t<decltype(o)>;
    using X = std::remove_pointer_t<decltype(x)>;
    for (vtkIdType k = 0; k <= count; ++k) o[k] = static_cast<O>(k * points_per_cell);
    for (vtkIdType k = 0; k < total; ++k) x[k] = static_cast<X>(conn(k));
    c->SetData(offsets, connectivity);
  };
  if (total < std::numeric_limits<std::int32_t>::max() && num_points < std::numeric_limits<std::int32_t>::max()) {
    vtkNew<vtkTypeInt32Array> offsets, connectivity;
    fill_cells(offsets, connectivity);
  } else {
    vtkNew<vtkTypeInt64Array> offsets, connectivity;
    fill_cells(offsets, connectivity);
  }
  return c;
}

vtkFloatArray* float_points(vtkPolyData* poly, vtkIdType n) {
  if (!poly->GetPoints()) {
    vtkNew<vtkFloatArray> xyz;
    xyz->SetNumberOfComponents(3);
    vtkNew<vtkPoints> p;
    p->SetData(xyz);
    poly->SetPoints(p);
  }
  auto* xyz = vtkFloatArray::SafeDownCast(poly->GetPoints()->GetData());
  xyz->SetNumberOfTuples(n);
  poly->GetPoints()->Modified();
  return xyz;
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

struct VtpSeriesWriter::Impl {
  const PostModel& model;
  const Network& net;
  VtkCompression compression;
  vtkSmartPointer<vtkPolyData> surface, fibres;  // built at their first write
};

VtpSeriesWriter::VtpSeriesWriter(const PostModel& model, VtkCompression compression)
    : impl_(new Impl{model, *model.network, compression, nullptr, nullptr}) {}

VtpSeriesWriter::~VtpSeriesWriter() = default;

void VtpSeriesWriter::write_surface(const std::filesystem::path& file, const ElementFields& f) {
  const Network& net = impl_->net;
  const auto n = static_cast<vtkIdType>(f.size());
  if (n != static_cast<vtkIdType>(net.elements.size()))
    throw std::logic_error("write_surface: fields of another network");
  auto& poly = impl_->surface;
  if (!poly) {  // topology and the constant arrays, once
    poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPolys(cells(n, 4, 4 * n, [](vtkIdType k) { return k; }));
    auto region = int_array("region", n), element = int_array("element", n);
    for (vtkIdType k = 0; k < n; ++k) {
      region->SetValue(k, static_cast<int>(net.elements[k].region));
      element->SetValue(k, static_cast<int>(k));
    }
    poly->GetCellData()->AddArray(region);
    poly->GetCellData()->AddArray(element);
    set_float(poly->GetCellData(), "reference_fold_angle_deg", impl_->model.reference_fold_angle_deg.data(), n, 1);
  }
  if (n == 0) {
    float_points(poly, 0);
  } else {
    fill(float_points(poly, 4 * n), f.nodes[0][0].data());
    vtkCellData* cd = poly->GetCellData();
    for (const NamedField& q : surface_fields(f)) set_float(cd, q.name, q.values->data(), n, 1);
    set_float(cd, "normal", f.normal[0].data(), n, 3);
    set_float(cd, "principal_direction", f.principal_direction[0].data(), n, 3);
    set_float(cd, "green_strain", f.green_strain[0].data(), n, 6);
    cd->SetActiveScalars("principal_green_strain");
    set_float(poly->GetPointData(), "displacement", f.displacement[0][0].data(), 4 * n, 3);
    poly->GetPointData()->SetActiveVectors("displacement");
  }
  write_polydata(file, poly, impl_->compression);
}

void VtpSeriesWriter::write_fibres(const std::filesystem::path& file, const Eigen::Matrix3Xd& X,
                                   const SegmentFields& f) {
  const Network& net = impl_->net;
  const auto ns = static_cast<vtkIdType>(net.segments.size());
  if (X.cols() != net.num_points() || static_cast<vtkIdType>(f.stretch.size()) != ns)
    throw std::logic_error("write_fibres: positions or fields of another network");
  auto& poly = impl_->fibres;
  if (!poly) {
    poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetLines(cells(ns, 2, X.cols(), [&net](vtkIdType k) {
      const Segment& s = net.segments[k / 2];
      return k % 2 ? s.j : s.i;
    }));
    auto chord = int_array("chord", ns);  // -1: a leaflet segment
    chord->FillValue(-1);
    for (std::size_t c = 0; c < net.chords.size(); ++c)
      for (Index s : net.chords[c].segments) chord->SetValue(s, static_cast<int>(c));
    poly->GetCellData()->AddArray(chord);
  }
  fill(float_points(poly, X.cols()), X.data());
  vtkCellData* cd = poly->GetCellData();
  set_float(cd, "stretch", f.stretch.data(), ns, 1);
  set_float(cd, "force", f.force.data(), ns, 1);
  set_float(cd, "stress", f.stress.data(), ns, 1);
  cd->SetActiveScalars("stretch");
  float* u = float_array(poly->GetPointData(), "displacement", X.cols(), 3)->GetPointer(0);
  for (Eigen::Index p = 0; p < X.cols(); ++p)
    for (int d = 0; d < 3; ++d) u[3 * p + d] = static_cast<float>(X(d, p) - impl_->model.origin(d, p));
  write_polydata(file, poly, impl_->compression);
}

void write_surface_vtp(const std::filesystem::path& file, const PostModel& model,
                       const ElementFields& f, VtkCompression compression) {
  VtpSeriesWriter(model, compression).write_surface(file, f);
}

void write_fibres_vtp(const std::filesystem::path& file, const PostModel& model,
                      const Eigen::Matrix3Xd& X, const SegmentFields& f,
                      VtkCompression compression) {
  VtpSeriesWriter(model, compression).write_fibres(file, X, f);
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
