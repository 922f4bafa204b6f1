// A small reader for exactly the VTK XML that common/vtk_xml.h writes (and ParaView's
// uncompressed writers): ImageData (.vti) and PolyData (.vtp) with DataArrays either ASCII
// or appended raw binary (little endian, UInt64 or UInt32 block headers), and .pvd
// collections. Base64 "binary" and compressed files are rejected with a clear message.
// Every failure throws hv::InputError naming the file.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace hv::metrics {

struct PvdEntry {
  double time_s = 0;
  std::string group;  // structure name (lagrangian.pvd) or empty
  int part = 0;
  std::string file;  // resolved against the .pvd's folder
};

// Entries in file order. Throws if the file is missing or has no DataSet.
std::vector<PvdEntry> read_pvd(const std::string& path);

class VtkXmlFile {
 public:
  explicit VtkXmlFile(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& type() const { return type_; }  // "ImageData" or "PolyData"

  // ImageData geometry (cells per direction from the extent).
  std::array<int, 3> cells() const;
  std::array<double, 3> origin() const { return origin_; }
  std::array<double, 3> spacing() const { return spacing_; }
  // PolyData / ImageData piece sizes as written.
  long number_of_points() const { return n_points_; }

  bool has_array(const std::string& section, const std::string& name) const;
  // section: "CellData", "PointData", "Points". Values tuple-major, converted to double.
  // Throws when the array is absent or its size does not match the piece.
  std::vector<double> array(const std::string& section, const std::string& name,
                            int* components = nullptr) const;
  // The point coordinates of a PolyData piece (3 per point).
  std::vector<double> points() const;

 private:
  struct ArrayRef {
    std::string type;
    int components = 1;
    std::string format;                   // ascii | appended
    size_t offset = 0;                    // appended: byte offset after '_'
    size_t text_begin = 0, text_end = 0;  // ascii: value text in buf_
  };
  std::string path_, type_, buf_;  // buf_: the XML part of the file
  size_t file_size_ = 0;
  std::string header_type_ = "UInt32";
  bool zlib_ = false;  // compressor="vtkZLibDataCompressor": appended arrays are zlib blocks
  std::array<int, 6> extent_{0, 0, 0, 0, 0, 0};
  std::array<double, 3> origin_{0, 0, 0}, spacing_{1, 1, 1};
  long n_points_ = 0, n_cells_ = 0;
  size_t appended_begin_ = std::string::npos;  // first byte after '_'
  std::map<std::string, ArrayRef> arrays_;     // key "section/name"
  [[noreturn]] void fail(const std::string& what) const;
};

}  // namespace hv::metrics
