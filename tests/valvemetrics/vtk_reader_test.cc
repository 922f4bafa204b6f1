// The VTK XML reader on small hand-written fixtures in both encodings our writer uses
// (appended raw with UInt64 headers, and ASCII), plus .pvd collections.
#include "tools/valvemetrics/vtk_reader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"

namespace hv::metrics {
namespace {

std::string tmpdir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("valvemetrics_vtk_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

template <class T>
void block(std::string& app, const std::vector<T>& v) {
  uint64_t n = v.size() * sizeof(T);
  app.append(reinterpret_cast<const char*>(&n), 8);
  app.append(reinterpret_cast<const char*>(v.data()), n);
}

TEST(VtkReader, ImageDataAppendedRaw) {
  std::string d = tmpdir("vti");
  std::vector<float> p{1.5f, -2.0f, 3.25f, 4.0f, 5.0f, 6.0f};  // 3 x 2 x 1 cells
  std::vector<double> u(18);
  for (size_t i = 0; i < u.size(); ++i) u[i] = 0.1 * double(i);
  std::vector<uint8_t> lumen{1, 0, 1, 1, 0, 0};
  std::string app;
  size_t o_p = app.size();
  block(app, p);
  size_t o_u = app.size();
  block(app, u);
  size_t o_l = app.size();
  block(app, lumen);
  std::ofstream f(d + "/f.vti", std::ios::binary);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
       "byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <ImageData WholeExtent=\"0 3 0 2 0 1\" Origin=\"-1 0.5 2\" "
       "Spacing=\"0.1 0.2 0.3\">\n    <Piece Extent=\"0 3 0 2 0 1\">\n      <CellData>\n"
    << "        <DataArray type=\"Float32\" Name=\"p\" format=\"appended\" offset=\"" << o_p
    << "\"/>\n"
    << "        <DataArray type=\"Float64\" Name=\"u\" NumberOfComponents=\"3\" "
       "format=\"appended\" offset=\""
    << o_u << "\"/>\n"
    << "        <DataArray type=\"UInt8\" Name=\"lumen\" format=\"appended\" offset=\"" << o_l
    << "\"/>\n"
    << "      </CellData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _"
    << app << "\n  </AppendedData>\n</VTKFile>\n";
  f.close();
  VtkXmlFile v(d + "/f.vti");
  EXPECT_EQ(v.type(), "ImageData");
  EXPECT_EQ(v.cells(), (std::array<int, 3>{3, 2, 1}));
  EXPECT_DOUBLE_EQ(v.origin()[0], -1.0);
  EXPECT_DOUBLE_EQ(v.spacing()[2], 0.3);
  auto pv = v.array("CellData", "p");
  ASSERT_EQ(pv.size(), 6u);
  EXPECT_DOUBLE_EQ(pv[2], 3.25);
  int nc = 0;
  auto uv = v.array("CellData", "u", &nc);
  EXPECT_EQ(nc, 3);
  EXPECT_DOUBLE_EQ(uv[17], 1.7);
  auto lv = v.array("CellData", "lumen");
  EXPECT_DOUBLE_EQ(lv[3], 1.0);
  EXPECT_DOUBLE_EQ(lv[4], 0.0);
  EXPECT_THROW(v.array("CellData", "missing"), InputError);
}

TEST(VtkReader, PolyDataAsciiAndPvd) {
  std::string d = tmpdir("vtp");
  std::filesystem::create_directories(d + "/lagrangian");
  std::ofstream f(d + "/lagrangian/valve_000003.vtp");
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       "<PolyData><Piece NumberOfPoints=\"2\" NumberOfVerts=\"0\" NumberOfLines=\"1\" "
       "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
       "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n 0 1 2\n "
       "3.5 -4 5e-1\n</DataArray></Points>\n"
       "<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1</DataArray>"
       "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">2</DataArray></Lines>\n"
       "</Piece></PolyData></VTKFile>\n";
  f.close();
  std::ofstream c(d + "/lagrangian.pvd");
  c << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n"
       "  <DataSet timestep=\"0.005\" group=\"valve\" part=\"0\" "
       "file=\"lagrangian/valve_000003.vtp\"/>\n"
       "  <DataSet timestep=\"0.005\" group=\"scaffold\" part=\"1\" "
       "file=\"lagrangian/scaffold_000003.vtp\"/>\n"
       "</Collection>\n</VTKFile>\n";
  c.close();
  auto e = read_pvd(d + "/lagrangian.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0].time_s, 0.005);
  EXPECT_EQ(e[0].group, "valve");
  EXPECT_EQ(e[1].part, 1);
  VtkXmlFile v(e[0].file);
  EXPECT_EQ(v.number_of_points(), 2);
  auto x = v.points();
  ASSERT_EQ(x.size(), 6u);
  EXPECT_DOUBLE_EQ(x[3], 3.5);
  EXPECT_DOUBLE_EQ(x[5], 0.5);
  EXPECT_THROW(VtkXmlFile(e[1].file), InputError);  // listed but missing
}

TEST(VtkReader, TruncatedAppendedDataIsAnInputError) {
  std::string d = tmpdir("trunc");
  std::ofstream f(d + "/t.vti", std::ios::binary);
  f << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">"
       "<ImageData WholeExtent=\"0 2 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece "
       "Extent=\"0 2 0 1 0 1\">"
       "<CellData><DataArray type=\"Float32\" Name=\"p\" format=\"appended\" "
       "offset=\"0\"/></CellData>"
       "</Piece></ImageData><AppendedData encoding=\"raw\">_";
  uint64_t n = 8;
  f.write(reinterpret_cast<const char*>(&n), 8);
  f << "abc";  // 3 of 8 bytes
  f.close();
  VtkXmlFile v(d + "/t.vti");
  EXPECT_THROW(v.array("CellData", "p"), InputError);
}

}  // namespace
}  // namespace hv::metrics
