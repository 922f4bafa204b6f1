// VTK XML writers that ParaView opens: PolyData (.vtp), ImageData (.vti) and time
// collections (.pvd). Binary appended, zlib-compressed (vtkZLibDataCompressor, little endian,
// UInt64 headers) by default; raw appended or ASCII on request. All writes are atomic.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace hv::vtk {

enum class Encoding { kAppendedZlib, kAppendedRaw, kAscii };

// One named array; values are tuple-major (x0 y0 z0 x1 y1 z1 ...).
struct DataArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
  bool float32 = false;  // store as Float32 (half the size; fields on large grids)
};

struct PolyData {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<long, 2>> lines;  // segments
  std::vector<std::vector<long>> polys;    // polygons (triangles, quads, ...)
  std::vector<DataArray> point_data;
  std::vector<DataArray> cell_data;  // one tuple per line, then per polygon
};

// Image data on a uniform grid with `cells` cells per direction. Cell data has
// cells[0]*cells[1]*cells[2] tuples (x fastest); point data has (cells+1) per direction.
struct ImageData {
  std::array<double, 3> origin{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<int, 3> cells{1, 1, 1};
  std::vector<DataArray> point_data;
  std::vector<DataArray> cell_data;
};

void write_vtp(const std::string& path, const PolyData& pd, Encoding enc = Encoding::kAppendedZlib);
void write_vti(const std::string& path, const ImageData& im,
               Encoding enc = Encoding::kAppendedZlib);

// A .pvd collection: (time, file relative to the .pvd's folder). write() rewrites the whole
// collection atomically, so it can be called after every new frame.
class Collection {
 public:
  void add(double time, const std::string& relative_file);
  void write(const std::string& pvd_path) const;
  size_t size() const { return entries_.size(); }

 private:
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace hv::vtk
