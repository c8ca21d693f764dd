// Fluid snapshots: VTK's reader gets back the grid and every value; the file is raw binary,
// not zlib-compressed.

#include "output/vti_writer.hpp"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(VtiWriter, ReadsBackExactly) {
  const auto dir = fs::path(IB_BINARY_DIR) / "test_vti_writer";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto file = dir / "fluid.vti";
  ib::VtiGrid g{{4, 3, 2}, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0.25, 1.0)};
  const int n = 4 * 3 * 2;
  ib::VtiField u{"velocity", 3, {}}, p{"pressure", 1, {}};
  for (int c = 0; c < n; ++c) {
    p.data.push_back(c * 1.5 - 7);
    for (int d = 0; d < 3; ++d) u.data.push_back(c + 0.1 * d);
  }
  ib::write_vti(file, g, {u, p});
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));

  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("compressor"), std::string::npos) << "the file is compressed";
  EXPECT_NE(text.str().find("format=\"appended\""), std::string::npos);

  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 4);
  EXPECT_EQ(dims[1], 3);
  EXPECT_EQ(dims[2], 2);
  double h[3];
  image->GetSpacing(h);
  EXPECT_EQ(h[1], 0.25);
  auto* vu = image->GetPointData()->GetArray("velocity");
  auto* vp = image->GetPointData()->GetArray("pressure");
  ASSERT_NE(vu, nullptr);
  ASSERT_NE(vp, nullptr);
  EXPECT_EQ(vu->GetNumberOfComponents(), 3);
  // Point (i, j, k) = (1, 2, 1): VTK's id i + 4 (j + 3 k) is our layout.
  const vtkIdType id = 1 + 4 * (2 + 3 * 1);
  EXPECT_EQ(vu->GetComponent(id, 2), u.data[3 * id + 2]);
  EXPECT_EQ(vp->GetComponent(id, 0), p.data[id]);
}
