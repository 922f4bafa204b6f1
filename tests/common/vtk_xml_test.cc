// VTK XML writers checked with Debian's real VTK: each test writes random data, loads it back
// with vtkXMLPolyDataReader / vtkXMLImageDataReader in /usr/bin/python3 (env HV_PYTHON), and
// compares the numbers it prints: exact for Float64 and Int64, 1e-7 relative for Float32.
#include "common/vtk_xml.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using hv::vtk::DataArray;
using hv::vtk::Encoding;

// Prints every number VTK read, one "key v1 v2 ..." line per quantity; anything else that
// reaches stdout/stderr (VTK errors and warnings) shows up as a line the test rejects.
const char* kDumpScript = R"PY(
import sys, os
import xml.etree.ElementTree as ET
import vtk
from vtk.util.numpy_support import vtk_to_numpy

def vals(a):
    return [repr(float(v)) for v in vtk_to_numpy(a).ravel()] if a is not None else []

def dump(prefix, path):
    if path.endswith('.vtp'):
        r = vtk.vtkXMLPolyDataReader()
    else:
        r = vtk.vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    ds = r.GetOutput()
    print(prefix + 'class', ds.GetClassName())
    if ds.IsA('vtkPolyData'):
        pts = ds.GetPoints()
        print(prefix + 'points', *(vals(pts.GetData()) if pts is not None else []))
        for name, ca in (('lines', ds.GetLines()), ('polys', ds.GetPolys())):
            print(prefix + name + '.conn', *vals(ca.GetConnectivityArray()))
            print(prefix + name + '.offs', *vals(ca.GetOffsetsArray()))
    else:
        print(prefix + 'extent', *ds.GetExtent())
        print(prefix + 'origin', *[repr(v) for v in ds.GetOrigin()])
        print(prefix + 'spacing', *[repr(v) for v in ds.GetSpacing()])
    for tag, fd in (('pd', ds.GetPointData()), ('cd', ds.GetCellData())):
        for i in range(fd.GetNumberOfArrays()):
            a = fd.GetArray(i)
            print('%s%s.%s.type' % (prefix, tag, a.GetName()), a.GetDataTypeAsString(),
                  a.GetNumberOfComponents(), a.GetNumberOfTuples())
            print('%s%s.%s' % (prefix, tag, a.GetName()), *vals(a))

path = sys.argv[1]
if path.endswith('.pvd'):
    root = ET.parse(path).getroot()
    assert root.get('type') == 'Collection', root.get('type')
    for i, d in enumerate(root.find('Collection').findall('DataSet')):
        print('f%d.time' % i, repr(float(d.get('timestep'))))
        print('f%d.file' % i, d.get('file'))
        dump('f%d.' % i, os.path.join(os.path.dirname(path), d.get('file')))
else:
    dump('', path)
)PY";

class TempDir {
 public:
  TempDir() {
    path_ = fs::path(::testing::TempDir()) / ("hv_vtk_test_" + std::to_string(::getpid()));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

using Dump = std::map<std::string, std::vector<std::string>>;

// Runs the VTK dump script on `path`; returns key -> tokens. Unrecognised lines go to "!junk".
Dump vtk_dump(const TempDir& tmp, const std::string& path) {
  const char* py = std::getenv("HV_PYTHON");
  const std::string python = py ? py : "/usr/bin/python3";
  const std::string script = tmp.file("dump_vtk.py");
  {
    std::ofstream s(script);
    s << kDumpScript;
  }
  const std::string cmd = python + " " + script + " " + path + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = ::pclose(p);
  Dump d;
  if (rc != 0) d["!junk"].push_back("exit status " + std::to_string(rc) + ": " + out);
  std::istringstream is(out);
  std::string line;
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    std::string key, tok;
    ls >> key;
    const bool known = key == "class" || key.find('.') != std::string::npos || key == "points" ||
                       key == "extent" || key == "origin" || key == "spacing";
    if (!known || d.count(key)) {
      d["!junk"].push_back(line);
      continue;
    }
    auto& v = d[key];
    while (ls >> tok) v.push_back(tok);
  }
  return d;
}

std::vector<double> numbers(const Dump& d, const std::string& key) {
  auto it = d.find(key);
  if (it == d.end()) {
    ADD_FAILURE() << "VTK printed no '" << key << "'";
    return {};
  }
  std::vector<double> v;
  for (const auto& t : it->second) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

std::string text(const Dump& d, const std::string& key) {
  auto it = d.find(key);
  if (it == d.end()) return "<missing " + key + ">";
  std::string s;
  for (const auto& t : it->second) s += (s.empty() ? "" : " ") + t;
  return s;
}

void expect_no_junk(const Dump& d) {
  auto it = d.find("!junk");
  if (it == d.end()) return;
  for (const auto& l : it->second) ADD_FAILURE() << "unexpected VTK output: " << l;
}

// Float64: bit-exact; Float32: the value rounded to float, within 1e-7 relative.
void expect_values(const std::vector<double>& got, const DataArray& a) {
  ASSERT_EQ(got.size(), a.values.size()) << a.name;
  for (size_t i = 0; i < got.size(); ++i) {
    if (a.float32)
      EXPECT_NEAR(got[i], a.values[i], 1e-7 * std::abs(a.values[i])) << a.name << "[" << i << "]";
    else
      EXPECT_EQ(got[i], a.values[i]) << a.name << "[" << i << "]";
  }
}

DataArray random_array(std::mt19937& rng, const std::string& name, int comps, size_t tuples,
                       bool f32) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-30, 30);
  DataArray a{name, comps, {}, f32};
  for (size_t i = 0; i < size_t(comps) * tuples; ++i)
    a.values.push_back(std::ldexp(u(rng), e(rng)));
  return a;
}

hv::vtk::PolyData random_polydata(std::mt19937& rng) {
  hv::vtk::PolyData pd;
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const int n = 23;
  for (int i = 0; i < n; ++i) pd.points.emplace_back(u(rng), u(rng), 1e-9 * u(rng));
  for (int i = 0; i + 1 < n; i += 3) pd.lines.push_back({i, i + 1});
  pd.polys = {{0, 1, 2}, {3, 4, 5, 6}, {7, 8, 9, 10, 11}, {22, 21, 20}};
  const size_t ncell = pd.lines.size() + pd.polys.size();
  pd.point_data = {random_array(rng, "stretch", 1, n, false),
                   random_array(rng, "velocity_cm_s", 3, n, true)};
  pd.cell_data = {random_array(rng, "tension_dyn", 1, ncell, false),
                  random_array(rng, "flag", 2, ncell, true)};
  return pd;
}

void check_polydata(const Dump& d, const hv::vtk::PolyData& pd, const std::string& pre = "") {
  EXPECT_EQ(text(d, pre + "class"), "vtkPolyData");
  std::vector<double> xyz;
  for (const auto& p : pd.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  EXPECT_EQ(numbers(d, pre + "points"), xyz);
  std::vector<double> lc, lo{0}, pc, po{0};
  for (const auto& l : pd.lines) {
    lc.insert(lc.end(), {double(l[0]), double(l[1])});
    lo.push_back(double(lc.size()));
  }
  for (const auto& p : pd.polys) {
    for (long v : p) pc.push_back(double(v));
    po.push_back(double(pc.size()));
  }
  EXPECT_EQ(numbers(d, pre + "lines.conn"), lc);
  EXPECT_EQ(numbers(d, pre + "lines.offs"), lo);
  EXPECT_EQ(numbers(d, pre + "polys.conn"), pc);
  EXPECT_EQ(numbers(d, pre + "polys.offs"), po);
  const size_t ncell = pd.lines.size() + pd.polys.size();
  for (const auto& a : pd.point_data) {
    EXPECT_EQ(text(d, pre + "pd." + a.name + ".type"),
              std::string(a.float32 ? "float " : "double ") + std::to_string(a.components) + " " +
                  std::to_string(pd.points.size()));
    expect_values(numbers(d, pre + "pd." + a.name), a);
  }
  for (const auto& a : pd.cell_data) {
    EXPECT_EQ(text(d, pre + "cd." + a.name + ".type"),
              std::string(a.float32 ? "float " : "double ") + std::to_string(a.components) + " " +
                  std::to_string(ncell));
    expect_values(numbers(d, pre + "cd." + a.name), a);
  }
}

hv::vtk::ImageData random_image(std::mt19937& rng) {
  hv::vtk::ImageData im;
  im.origin = {-1.25, 0.1, 3.0e-3};
  im.spacing = {0.05, 0.0625, 1.0 / 3.0};
  im.cells = {5, 3, 4};
  const size_t nc = 5 * 3 * 4, np = 6 * 4 * 5;
  im.cell_data = {random_array(rng, "pressure_dyn_cm2", 1, nc, false),
                  random_array(rng, "u_cell", 3, nc, true)};
  im.point_data = {random_array(rng, "velocity", 3, np, false),
                   random_array(rng, "mask", 1, np, true)};
  return im;
}

void check_image(const Dump& d, const hv::vtk::ImageData& im, const std::string& pre = "") {
  EXPECT_EQ(text(d, pre + "class"), "vtkImageData");
  EXPECT_EQ(numbers(d, pre + "extent"),
            (std::vector<double>{0, double(im.cells[0]), 0, double(im.cells[1]), 0,
                                 double(im.cells[2])}));
  EXPECT_EQ(numbers(d, pre + "origin"), std::vector<double>(im.origin.begin(), im.origin.end()));
  EXPECT_EQ(numbers(d, pre + "spacing"), std::vector<double>(im.spacing.begin(), im.spacing.end()));
  const size_t nc = size_t(im.cells[0]) * im.cells[1] * im.cells[2];
  const size_t np = size_t(im.cells[0] + 1) * (im.cells[1] + 1) * (im.cells[2] + 1);
  for (const auto& a : im.point_data) {
    EXPECT_EQ(text(d, pre + "pd." + a.name + ".type"),
              std::string(a.float32 ? "float " : "double ") + std::to_string(a.components) + " " +
                  std::to_string(np));
    expect_values(numbers(d, pre + "pd." + a.name), a);
  }
  for (const auto& a : im.cell_data) {
    EXPECT_EQ(text(d, pre + "cd." + a.name + ".type"),
              std::string(a.float32 ? "float " : "double ") + std::to_string(a.components) + " " +
                  std::to_string(nc));
    expect_values(numbers(d, pre + "cd." + a.name), a);
  }
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(VtkXml, PolyDataAppendedZlibByDefaultReadByVtk) {
  TempDir tmp;
  std::mt19937 rng(16);
  const auto pd = random_polydata(rng);
  const std::string f = tmp.file("leaflets_zlib.vtp");
  hv::vtk::write_vtp(f, pd);
  EXPECT_NE(slurp(f).find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  const Dump d = vtk_dump(tmp, f);
  expect_no_junk(d);
  check_polydata(d, pd);
}

TEST(VtkXml, PolyDataAppendedRawReadByVtk) {
  TempDir tmp;
  std::mt19937 rng(11);
  const auto pd = random_polydata(rng);
  const std::string f = tmp.file("leaflets.vtp");
  hv::vtk::write_vtp(f, pd, Encoding::kAppendedRaw);
  EXPECT_EQ(slurp(f).find("compressor"), std::string::npos);
  const Dump d = vtk_dump(tmp, f);
  expect_no_junk(d);
  check_polydata(d, pd);
}

TEST(VtkXml, PolyDataAsciiReadByVtk) {
  TempDir tmp;
  std::mt19937 rng(12);
  const auto pd = random_polydata(rng);
  const std::string f = tmp.file("leaflets_ascii.vtp");
  hv::vtk::write_vtp(f, pd, Encoding::kAscii);
  EXPECT_EQ(slurp(f).find("AppendedData"), std::string::npos);
  const Dump d = vtk_dump(tmp, f);
  expect_no_junk(d);
  check_polydata(d, pd);
}

TEST(VtkXml, ImageDataAppendedZlibByDefaultReadByVtk) {
  TempDir tmp;
  std::mt19937 rng(17);
  const auto im = random_image(rng);
  const std::string f = tmp.file("fields_zlib.vti");
  hv::vtk::write_vti(f, im);
  EXPECT_NE(slurp(f).find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  const Dump d = vtk_dump(tmp, f);
  expect_no_junk(d);
  check_image(d, im);
}

TEST(VtkXml, ImageDataAppendedRawReadByVtk) {
  TempDir tmp;
  std::mt19937 rng(13);
  const auto im = random_image(rng);
  const std::string f = tmp.file("fields_0000.vti");
  hv::vtk::write_vti(f, im, Encoding::kAppendedRaw);
  const Dump d = vtk_dump(tmp, f);
  expect_no_junk(d);
  check_image(d, im);
}

TEST(VtkXml, ImageDataAsciiReadByVtk) {
  TempDir tmp;
  std::mt19937 rng(14);
  const auto im = random_image(rng);
  const std::string f = tmp.file("fields_ascii.vti");
  hv::vtk::write_vti(f, im, Encoding::kAscii);
  const Dump d = vtk_dump(tmp, f);
  expect_no_junk(d);
  check_image(d, im);
}

// The appended block by hand: '_' then UInt64 byte count + raw little-endian values per array,
// and each DataArray's offset attribute points at its byte count.
TEST(VtkXml, AppendedRawLayout) {
  TempDir tmp;
  hv::vtk::ImageData im;
  im.cells = {2, 1, 1};
  im.cell_data = {DataArray{"a", 1, {1.5, -2.25}, false}, DataArray{"b", 1, {3.0, 4.0}, true}};
  const std::string f = tmp.file("layout.vti");
  hv::vtk::write_vti(f, im, Encoding::kAppendedRaw);
  const std::string s = slurp(f);
  EXPECT_NE(s.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(s.find("byte_order=\"LittleEndian\""), std::string::npos);
  EXPECT_NE(s.find("<DataArray type=\"Float64\" Name=\"a\" format=\"appended\" offset=\"0\"/>"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("<DataArray type=\"Float32\" Name=\"b\" format=\"appended\" offset=\"24\"/>"),
            std::string::npos)
      << s;
  const size_t start = s.find("<AppendedData encoding=\"raw\">");
  ASSERT_NE(start, std::string::npos);
  const size_t us = s.find('_', start);
  ASSERT_NE(us, std::string::npos);
  const char* p = s.data() + us + 1;
  uint64_t n1, n2;
  double a[2];
  float b[2];
  std::memcpy(&n1, p, 8);
  std::memcpy(a, p + 8, 16);
  std::memcpy(&n2, p + 24, 8);
  std::memcpy(b, p + 32, 8);
  EXPECT_EQ(n1, 16u);
  EXPECT_EQ(a[0], 1.5);
  EXPECT_EQ(a[1], -2.25);
  EXPECT_EQ(n2, 8u);
  EXPECT_EQ(b[0], 3.0f);
  EXPECT_EQ(b[1], 4.0f);
  EXPECT_EQ(s.substr(us + 1 + 40), "\n  </AppendedData>\n</VTKFile>\n");
}

// The zlib block by hand: per array the UInt64 header [blocks, block size, partial last block
// size, compressed sizes] and the zlib streams, which inflate to the raw little-endian values;
// an array of more than one block (40000 doubles = 320000 bytes = 9 full blocks + 25408 bytes).
TEST(VtkXml, AppendedZlibLayout) {
  TempDir tmp;
  hv::vtk::ImageData im;
  im.cells = {40000, 1, 1};
  std::vector<double> a(40000);
  for (size_t i = 0; i < a.size(); ++i) a[i] = std::sin(0.001 * double(i));
  im.cell_data = {DataArray{"a", 1, a, false}};
  const std::string f = tmp.file("zlib_layout.vti");
  hv::vtk::write_vti(f, im);
  const std::string s = slurp(f);
  const size_t us = s.find('_', s.find("<AppendedData encoding=\"raw\">"));
  ASSERT_NE(us, std::string::npos);
  const char* p = s.data() + us + 1;
  uint64_t h[3];
  std::memcpy(h, p, 24);
  EXPECT_EQ(h[0], 10u);
  EXPECT_EQ(h[1], 32768u);
  EXPECT_EQ(h[2], 320000u - 9u * 32768u);
  std::vector<uint64_t> csize(h[0]);
  std::memcpy(csize.data(), p + 24, 8 * h[0]);
  std::vector<char> out(320000);
  const char* c = p + 24 + 8 * h[0];
  for (uint64_t b = 0; b < h[0]; ++b) {
    uLongf n = uLongf(b + 1 < h[0] ? h[1] : h[2]);
    ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data() + b * h[1]), &n,
                         reinterpret_cast<const Bytef*>(c), uLong(csize[b])),
              Z_OK);
    c += csize[b];
  }
  EXPECT_EQ(std::memcmp(out.data(), a.data(), out.size()), 0);
  EXPECT_EQ(std::string(c), "\n  </AppendedData>\n</VTKFile>\n");
}

TEST(VtkXml, CollectionListsFramesVtkCanLoad) {
  TempDir tmp;
  std::mt19937 rng(15);
  fs::create_directories(tmp.file("lagrangian"));
  hv::vtk::Collection c;
  std::vector<hv::vtk::PolyData> frames;
  const std::vector<double> times = {0.0, 1.0 / 3.0, 0.8, 1.6};
  for (size_t i = 0; i < times.size(); ++i) {
    frames.push_back(random_polydata(rng));
    const std::string rel = "lagrangian/frame_" + std::to_string(i) + ".vtp";
    hv::vtk::write_vtp(tmp.file(rel), frames.back(),
                       i % 3 == 0   ? Encoding::kAppendedZlib
                       : i % 3 == 1 ? Encoding::kAscii
                                    : Encoding::kAppendedRaw);
    c.add(times[i], rel);
    c.write(tmp.file("lagrangian.pvd"));  // rewritten after every frame
  }
  EXPECT_EQ(c.size(), times.size());
  const Dump d = vtk_dump(tmp, tmp.file("lagrangian.pvd"));
  expect_no_junk(d);
  for (size_t i = 0; i < times.size(); ++i) {
    const std::string pre = "f" + std::to_string(i) + ".";
    EXPECT_EQ(numbers(d, pre + "time"), std::vector<double>{times[i]});
    EXPECT_EQ(text(d, pre + "file"), "lagrangian/frame_" + std::to_string(i) + ".vtp");
    check_polydata(d, frames[i], pre);
  }
  EXPECT_EQ(d.count("f4.time"), 0u);
}

TEST(VtkXml, BadInputThrowsAndWritesNothing) {
  TempDir tmp;
  hv::vtk::PolyData pd;
  pd.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  pd.polys = {{0, 1, 3}};
  EXPECT_THROW(hv::vtk::write_vtp(tmp.file("bad1.vtp"), pd), std::invalid_argument);
  pd.polys = {{0, 1, 2}};
  pd.point_data = {DataArray{"short", 1, {1.0, 2.0}, false}};
  EXPECT_THROW(hv::vtk::write_vtp(tmp.file("bad2.vtp"), pd), std::invalid_argument);
  pd.point_data.clear();
  pd.cell_data = {DataArray{"c", 3, {1.0, 2.0}, false}};
  EXPECT_THROW(hv::vtk::write_vtp(tmp.file("bad3.vtp"), pd), std::invalid_argument);
  hv::vtk::ImageData im;
  im.cells = {2, 2, 0};
  EXPECT_THROW(hv::vtk::write_vti(tmp.file("bad4.vti"), im), std::invalid_argument);
  for (const char* f : {"bad1.vtp", "bad2.vtp", "bad3.vtp", "bad4.vti"})
    EXPECT_FALSE(fs::exists(tmp.file(f))) << f;
}

}  // namespace
