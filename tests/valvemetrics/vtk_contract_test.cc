// The reader against the project's own writer (common/vtk_xml.h) in each encoding (zlib, raw,
// ASCII): what fsirun writes is what valvemetrics reads (Float32 and Float64, cell and point data,
// .pvd).
#include <gtest/gtest.h>

#include <filesystem>

#include "common/vtk_xml.h"
#include "tools/valvemetrics/vtk_reader.h"

namespace hv::metrics {
namespace {
namespace fs = std::filesystem;

class VtkContract : public ::testing::TestWithParam<vtk::Encoding> {};

TEST_P(VtkContract, ImageDataAndPolyDataRoundTrip) {
  fs::path d =
      fs::temp_directory_path() / ("valvemetrics_vtk_contract_" + std::to_string(int(GetParam())));
  fs::remove_all(d);
  fs::create_directories(d);
  vtk::ImageData im;
  im.cells = {3, 4, 5};
  im.origin = {-1.5, 0.25, 2.0};
  im.spacing = {0.1, 0.2, 0.3};
  vtk::DataArray p{"p", 1, {}, true}, u{"u", 3, {}, true}, q{"q", 1, {}, false};
  for (int i = 0; i < 60; ++i) {
    p.values.push_back(1000.0 + 0.5 * i);
    q.values.push_back(1.0 / (i + 3.0));
    for (int c = 0; c < 3; ++c) u.values.push_back(i + 0.25 * c);
  }
  im.cell_data = {p, u, q};
  vtk::write_vti((d / "f.vti").string(), im, GetParam());
  VtkXmlFile v((d / "f.vti").string());
  EXPECT_EQ(v.cells(), (std::array<int, 3>{3, 4, 5}));
  EXPECT_DOUBLE_EQ(v.origin()[1], 0.25);
  EXPECT_DOUBLE_EQ(v.spacing()[2], 0.3);
  auto pr = v.array("CellData", "p");
  auto qr = v.array("CellData", "q");
  int nc = 0;
  auto ur = v.array("CellData", "u", &nc);
  EXPECT_EQ(nc, 3);
  for (int i = 0; i < 60; ++i) {
    EXPECT_DOUBLE_EQ(pr[i], double(float(p.values[i])));
    EXPECT_NEAR(qr[i], q.values[i],
                1e-15 * q.values[i] + (GetParam() == vtk::Encoding::kAscii ? 1e-12 : 0.0));
    EXPECT_DOUBLE_EQ(ur[3 * i + 2], double(float(u.values[3 * i + 2])));
  }

  vtk::PolyData pd;
  for (int i = 0; i < 7; ++i) pd.points.emplace_back(0.1 * i, -0.3 * i, 1.0 / (i + 1));
  pd.lines.push_back({0, 1});
  vtk::write_vtp((d / "s_000001.vtp").string(), pd, GetParam());
  VtkXmlFile s((d / "s_000001.vtp").string());
  EXPECT_EQ(s.number_of_points(), 7);
  auto x = s.points();
  ASSERT_EQ(x.size(), 21u);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(x[3 * i + 2], 1.0 / (i + 1), 1e-14);

  vtk::Collection col;
  col.add(0.0, "s_000000.vtp");
  col.add(1.234567891234e-3, "s_000001.vtp");
  col.write((d / "s.pvd").string());
  auto e = read_pvd((d / "s.pvd").string());
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e[1].time_s, 1.234567891234e-3, 1e-16);
  EXPECT_EQ(fs::path(e[1].file), d / "s_000001.vtp");
}

INSTANTIATE_TEST_SUITE_P(Encodings, VtkContract,
                         ::testing::Values(vtk::Encoding::kAppendedZlib,
                                           vtk::Encoding::kAppendedRaw, vtk::Encoding::kAscii));

}  // namespace
}  // namespace hv::metrics
