// VTK XML writers (PolyData .vtp, ImageData .vti, Collection .pvd) per the VTK XML file format:
// <VTKFile type=... version="1.0" byte_order="LittleEndian" header_type="UInt64">, and either
// inline ASCII DataArrays or one <AppendedData encoding="raw"> block that starts with '_' and
// holds, for each array in document order, a UInt64 byte count followed by the raw bytes; each
// DataArray's `offset` is the position of its byte count relative to the byte after '_'.
// zlib (VTKFile compressor="vtkZLibDataCompressor"): each array's bytes are cut into blocks of
// kZlibBlockBytes, each compressed on its own; its header is UInt64 [number of blocks, block size,
// size of the last block if partial (0 if full), compressed size of each block], then the
// compressed blocks.
#include "common/vtk_xml.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>

#include "common/atomic_file.h"

namespace hv::vtk {

static_assert(std::endian::native == std::endian::little,
              "the raw appended encoding writes host bytes and declares LittleEndian");

namespace {

// Escape the characters XML forbids inside an attribute value.
std::string xml_attr(const std::string& s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

// Shortest text that reads back to the same double (17 significant digits).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// VTK's own block size; blocks are compressed independently, so a reader may inflate one alone.
constexpr size_t kZlibBlockBytes = 32768;
// zlib level 1: higher levels shrink a flow frame hardly further and take longer.
constexpr int kZlibLevel = 1;

// The array's bytes as the zlib appended encoding stores them: header, then compressed blocks.
std::string zlib_block(const char* data, size_t nbytes) {
  const uint64_t nblocks = (nbytes + kZlibBlockBytes - 1) / kZlibBlockBytes;
  std::vector<uint64_t> head{nblocks, kZlibBlockBytes, nbytes % kZlibBlockBytes};
  std::string body;
  std::vector<Bytef> buf(compressBound(kZlibBlockBytes));
  for (uint64_t b = 0; b < nblocks; ++b) {
    const size_t n = std::min(kZlibBlockBytes, nbytes - b * kZlibBlockBytes);
    uLongf out = uLongf(buf.size());
    if (compress2(buf.data(), &out, reinterpret_cast<const Bytef*>(data + b * kZlibBlockBytes),
                  uLong(n), kZlibLevel) != Z_OK)
      throw std::runtime_error("zlib compression failed");
    head.push_back(out);
    body.append(reinterpret_cast<const char*>(buf.data()), out);
  }
  std::string block(reinterpret_cast<const char*>(head.data()), head.size() * sizeof(uint64_t));
  return block + body;
}

// One array to be written: its XML attributes and a view of its values.
struct Array {
  std::string type;  // "Float64", "Float32", "Int64"
  std::string name;  // empty: no Name attribute
  int components = 1;
  const double* dvals = nullptr;   // Float64 / Float32 source
  const int64_t* ivals = nullptr;  // Int64 source
  size_t count = 0;                // number of scalar values
  size_t bytes() const { return count * (type == "Float32" ? 4 : 8); }
  // The values as stored: little-endian, Float32 narrowed from the double source.
  const char* raw(std::vector<float>& f32) const {
    if (ivals) return reinterpret_cast<const char*>(ivals);
    if (type != "Float32") return reinterpret_cast<const char*>(dvals);
    f32.assign(dvals, dvals + count);  // narrowing to float is the point
    return reinterpret_cast<const char*>(f32.data());
  }
};

// Writes DataArray elements and, for the appended encoding, collects them for the data block.
class Writer {
 public:
  Writer(std::ostream& os, Encoding enc) : os_(os), enc_(enc) {}

  void data_array(const Array& a, const std::string& indent) {
    os_ << indent << "<DataArray type=\"" << a.type << "\"";
    if (!a.name.empty()) os_ << " Name=\"" << xml_attr(a.name) << "\"";
    if (a.components != 1) os_ << " NumberOfComponents=\"" << a.components << "\"";
    if (enc_ == Encoding::kAppendedRaw) {
      os_ << " format=\"appended\" offset=\"" << offset_ << "\"/>\n";
      offset_ += sizeof(uint64_t) + a.bytes();
      appended_.push_back(a);
      return;
    }
    if (enc_ == Encoding::kAppendedZlib) {  // compressed now: the offsets need its size
      os_ << " format=\"appended\" offset=\"" << offset_ << "\"/>\n";
      std::vector<float> f32;
      compressed_.push_back(zlib_block(a.raw(f32), a.bytes()));
      offset_ += compressed_.back().size();
      return;
    }
    os_ << " format=\"ascii\">\n";
    char buf[40];
    for (size_t i = 0; i < a.count; ++i) {
      if (i % 6 == 0) os_ << indent << "  ";
      if (a.ivals) {
        std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(a.ivals[i]));
      } else if (a.type == "Float32") {
        std::snprintf(buf, sizeof buf, "%.9g", double(static_cast<float>(a.dvals[i])));
      } else {
        std::snprintf(buf, sizeof buf, "%.17g", a.dvals[i]);
      }
      os_ << buf << ((i % 6 == 5 || i + 1 == a.count) ? "\n" : " ");
    }
    os_ << indent << "</DataArray>\n";
  }

  // The appended block: '_' then, per array, a UInt64 byte count and the little-endian values
  // (raw), or the array's zlib header and blocks.
  void finish() {
    if (enc_ == Encoding::kAppendedRaw) {
      os_ << "  <AppendedData encoding=\"raw\">\n   _";
      std::vector<float> f32;
      for (const Array& a : appended_) {
        const uint64_t nbytes = a.bytes();
        os_.write(reinterpret_cast<const char*>(&nbytes), sizeof nbytes);
        os_.write(a.raw(f32), std::streamsize(nbytes));
      }
      os_ << "\n  </AppendedData>\n";
    } else if (enc_ == Encoding::kAppendedZlib) {
      os_ << "  <AppendedData encoding=\"raw\">\n   _";
      for (const std::string& b : compressed_) os_.write(b.data(), std::streamsize(b.size()));
      os_ << "\n  </AppendedData>\n";
    }
    os_ << "</VTKFile>\n";
  }

 private:
  std::ostream& os_;
  Encoding enc_;
  uint64_t offset_ = 0;
  std::vector<Array> appended_;
  std::vector<std::string> compressed_;
};

void header(std::ostream& os, const char* type, Encoding enc) {
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
     << "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";
  if (enc == Encoding::kAppendedZlib) os << " compressor=\"vtkZLibDataCompressor\"";
  os << ">\n";
}

void check_array(const DataArray& d, size_t tuples, const std::string& where) {
  if (d.components < 1)
    throw std::invalid_argument(where + " array '" + d.name + "': components must be >= 1");
  if (d.values.size() != tuples * size_t(d.components))
    throw std::invalid_argument(where + " array '" + d.name +
                                "': " + std::to_string(d.values.size()) + " values, expected " +
                                std::to_string(tuples) + " tuples x " +
                                std::to_string(d.components) + " components");
}

Array view(const DataArray& d) {
  Array a;
  a.type = d.float32 ? "Float32" : "Float64";
  a.name = d.name;
  a.components = d.components;
  a.dvals = d.values.data();
  a.count = d.values.size();
  return a;
}

void data_section(Writer& w, std::ostream& os, const char* tag,
                  const std::vector<DataArray>& arrays, const std::string& indent) {
  if (arrays.empty()) return;
  os << indent << "<" << tag << ">\n";
  for (const DataArray& d : arrays) w.data_array(view(d), indent + "  ");
  os << indent << "</" << tag << ">\n";
}

// Cells as VTK's connectivity/offsets pair (offsets = end of each cell).
struct CellArrays {
  std::vector<int64_t> connectivity, offsets;
};

void cell_section(Writer& w, std::ostream& os, const char* tag, const CellArrays& c) {
  if (c.offsets.empty()) return;
  os << "      <" << tag << ">\n";
  Array conn{"Int64", "connectivity", 1, nullptr, c.connectivity.data(), c.connectivity.size()};
  Array offs{"Int64", "offsets", 1, nullptr, c.offsets.data(), c.offsets.size()};
  w.data_array(conn, "        ");
  w.data_array(offs, "        ");
  os << "      </" << tag << ">\n";
}

}  // namespace

void write_vtp(const std::string& path, const PolyData& pd, Encoding enc) {
  // Validate everything before the file is created.
  const long np = long(pd.points.size());
  CellArrays lines, polys;
  for (const auto& l : pd.lines) {
    for (long v : l) {
      if (v < 0 || v >= np)
        throw std::invalid_argument(path + ": line vertex " + std::to_string(v) + " out of range");
      lines.connectivity.push_back(v);
    }
    lines.offsets.push_back(int64_t(lines.connectivity.size()));
  }
  for (const auto& p : pd.polys) {
    if (p.size() < 3) throw std::invalid_argument(path + ": polygon with fewer than 3 vertices");
    for (long v : p) {
      if (v < 0 || v >= np)
        throw std::invalid_argument(path + ": polygon vertex " + std::to_string(v) +
                                    " out of range");
      polys.connectivity.push_back(v);
    }
    polys.offsets.push_back(int64_t(polys.connectivity.size()));
  }
  for (const auto& d : pd.point_data) check_array(d, pd.points.size(), path + ": point data");
  for (const auto& d : pd.cell_data)
    check_array(d, pd.lines.size() + pd.polys.size(), path + ": cell data");

  std::vector<double> xyz;
  xyz.reserve(3 * pd.points.size());
  for (const auto& p : pd.points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});

  write_file_atomic(path, [&](std::ostream& os) {
    header(os, "PolyData", enc);
    Writer w(os, enc);
    os << "  <PolyData>\n    <Piece NumberOfPoints=\"" << np
       << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << pd.lines.size()
       << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << pd.polys.size() << "\">\n";
    data_section(w, os, "PointData", pd.point_data, "      ");
    data_section(w, os, "CellData", pd.cell_data, "      ");
    os << "      <Points>\n";
    w.data_array(Array{"Float64", "Points", 3, xyz.data(), nullptr, xyz.size()}, "        ");
    os << "      </Points>\n";
    cell_section(w, os, "Lines", lines);
    cell_section(w, os, "Polys", polys);
    os << "    </Piece>\n  </PolyData>\n";
    w.finish();
  });
}

void write_vti(const std::string& path, const ImageData& im, Encoding enc) {
  size_t ncell = 1, npoint = 1;
  for (int d = 0; d < 3; ++d) {
    if (im.cells[d] < 1) throw std::invalid_argument(path + ": cells must be >= 1 per direction");
    if (!(im.spacing[d] > 0.0)) throw std::invalid_argument(path + ": spacing must be > 0");
    ncell *= size_t(im.cells[d]);
    npoint *= size_t(im.cells[d]) + 1;
  }
  for (const auto& d : im.point_data) check_array(d, npoint, path + ": point data");
  for (const auto& d : im.cell_data) check_array(d, ncell, path + ": cell data");

  const std::string extent = "0 " + std::to_string(im.cells[0]) + " 0 " +
                             std::to_string(im.cells[1]) + " 0 " + std::to_string(im.cells[2]);
  write_file_atomic(path, [&](std::ostream& os) {
    header(os, "ImageData", enc);
    Writer w(os, enc);
    os << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << num(im.origin[0]) << " "
       << num(im.origin[1]) << " " << num(im.origin[2]) << "\" Spacing=\"" << num(im.spacing[0])
       << " " << num(im.spacing[1]) << " " << num(im.spacing[2]) << "\">\n";
    os << "    <Piece Extent=\"" << extent << "\">\n";
    data_section(w, os, "PointData", im.point_data, "      ");
    data_section(w, os, "CellData", im.cell_data, "      ");
    os << "    </Piece>\n  </ImageData>\n";
    w.finish();
  });
}

void Collection::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
}

void Collection::write(const std::string& pvd_path) const {
  write_file_atomic(pvd_path, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "  <Collection>\n";
    for (const auto& [t, file] : entries_)
      os << "    <DataSet timestep=\"" << num(t) << "\" group=\"\" part=\"0\" file=\""
         << xml_attr(file) << "\"/>\n";
    os << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace hv::vtk
