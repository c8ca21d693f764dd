#include "output/vti_writer.hpp"

#include <fmt/format.h>

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <stdexcept>

namespace ib {

void write_vti(const std::filesystem::path& file, const VtiGrid& grid,
               const std::vector<VtiField>& fields) {
  const auto n = static_cast<std::size_t>(grid.dims[0]) * grid.dims[1] * grid.dims[2];
  vtkNew<vtkImageData> image;
  image->SetDimensions(grid.dims[0], grid.dims[1], grid.dims[2]);
  image->SetOrigin(grid.origin[0], grid.origin[1], grid.origin[2]);
  image->SetSpacing(grid.spacing[0], grid.spacing[1], grid.spacing[2]);
  for (const auto& f : fields) {
    if (f.data.size() != n * static_cast<std::size_t>(f.components))
      throw std::logic_error(fmt::format("write_vti: field {} has {} values, expected {}", f.name,
                                         f.data.size(), n * f.components));
    vtkNew<vtkDoubleArray> a;
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(f.components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(n));
    std::copy(f.data.begin(), f.data.end(), a->GetPointer(0));
    image->GetPointData()->AddArray(a);
  }
  auto tmp = file;
  tmp += ".tmp";
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(tmp.string().c_str());
  writer->SetInputData(image);
  writer->SetCompressorTypeToNone();
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  if (writer->Write() != 1) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(fmt::format("{}: cannot write VTK image data", tmp.string()));
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace ib
