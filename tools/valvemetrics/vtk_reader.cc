#include "tools/valvemetrics/vtk_reader.h"

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/errors.h"

namespace hv::metrics {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path + ": cannot open (missing file?)");
  const std::streamoff size = in.tellg();
  std::string buf(size_t(size > 0 ? size : 0), '\0');
  in.seekg(0);
  if (size > 0 && !in.read(buf.data(), size)) throw InputError(path + ": read failed");
  return buf;
}

// One XML tag: name (with leading '/' for an end tag) and attributes.
struct Tag {
  std::string name;
  std::map<std::string, std::string> attr;
  bool self_closing = false;
  size_t end = 0;  // index one past '>'
};

// Parses the tag starting at buf[pos] == '<'. Returns false at a malformed tag.
bool parse_tag(const std::string& buf, size_t pos, Tag& t) {
  size_t close = buf.find('>', pos);
  if (close == std::string::npos) return false;
  std::string s = buf.substr(pos + 1, close - pos - 1);
  t = Tag{};
  t.end = close + 1;
  if (!s.empty() && (s[0] == '?' || s[0] == '!')) {
    t.name = s.substr(0, 1);
    return true;
  }
  if (!s.empty() && s.back() == '/') {
    t.self_closing = true;
    s.pop_back();
  }
  size_t i = 0;
  while (i < s.size() && !isspace((unsigned char)s[i])) ++i;
  t.name = s.substr(0, i);
  while (i < s.size()) {
    while (i < s.size() && isspace((unsigned char)s[i])) ++i;
    size_t eq = s.find('=', i);
    if (eq == std::string::npos) break;
    std::string key = s.substr(i, eq - i);
    while (!key.empty() && isspace((unsigned char)key.back())) key.pop_back();
    size_t q0 = s.find_first_of("\"'", eq);
    if (q0 == std::string::npos) return false;
    size_t q1 = s.find(s[q0], q0 + 1);
    if (q1 == std::string::npos) return false;
    t.attr[key] = s.substr(q0 + 1, q1 - q0 - 1);
    i = q1 + 1;
  }
  return true;
}

std::vector<double> parse_numbers(const std::string& text) {
  std::vector<double> v;
  const char* p = text.c_str();
  char* e = nullptr;
  for (;;) {
    double x = std::strtod(p, &e);
    if (e == p) break;
    v.push_back(x);
    p = e;
  }
  return v;
}

size_t type_size(const std::string& t) {
  if (t == "Float32" || t == "Int32" || t == "UInt32") return 4;
  if (t == "Float64" || t == "Int64" || t == "UInt64") return 8;
  if (t == "Int8" || t == "UInt8") return 1;
  if (t == "Int16" || t == "UInt16") return 2;
  return 0;
}

template <class T>
void convert(const char* src, size_t n, std::vector<double>& out) {
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
    out[i] = double(v);
  }
}

}  // namespace

std::vector<PvdEntry> read_pvd(const std::string& path) {
  std::string buf = slurp(path);
  std::string dir = std::filesystem::path(path).parent_path().string();
  std::vector<PvdEntry> out;
  for (size_t pos = buf.find('<'); pos != std::string::npos; pos = buf.find('<', pos + 1)) {
    Tag t;
    if (!parse_tag(buf, pos, t)) throw InputError(path + ": malformed XML tag");
    if (t.name != "DataSet") continue;
    PvdEntry e;
    auto ts = t.attr.find("timestep");
    auto f = t.attr.find("file");
    if (ts == t.attr.end() || f == t.attr.end())
      throw InputError(path + ": DataSet without timestep or file attribute");
    char* end = nullptr;
    e.time_s = std::strtod(ts->second.c_str(), &end);
    if (end == ts->second.c_str()) throw InputError(path + ": bad timestep '" + ts->second + "'");
    if (t.attr.count("group")) e.group = t.attr["group"];
    if (t.attr.count("part")) e.part = std::atoi(t.attr["part"].c_str());
    std::filesystem::path fp(f->second);
    e.file =
        fp.is_absolute() || dir.empty() ? fp.string() : (std::filesystem::path(dir) / fp).string();
    out.push_back(e);
  }
  if (out.empty()) throw InputError(path + ": no DataSet entries");
  return out;
}

void VtkXmlFile::fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

// Reads the XML part only: up to the '_' that opens the appended block (or the whole file when
// there is none). Appended arrays are read on demand by seeking, so a frame's other arrays
// (the velocity of a field frame) are never read.
VtkXmlFile::VtkXmlFile(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail("cannot open (missing file?)");
  file_size_ = size_t(in.tellg());
  in.seekg(0);
  const size_t chunk = size_t(1) << 20;
  for (;;) {
    size_t old = buf_.size();
    buf_.resize(old + chunk);
    in.read(buf_.data() + old, std::streamsize(chunk));
    buf_.resize(old + size_t(in.gcount()));
    size_t a = buf_.find("<AppendedData", old > 16 ? old - 16 : 0);
    if (a != std::string::npos && buf_.find('_', buf_.find('>', a)) != std::string::npos) break;
    if (!in || in.gcount() == 0) break;
  }
  std::string section;  // current enclosing data section
  for (size_t pos = buf_.find('<'); pos != std::string::npos; pos = buf_.find('<', pos)) {
    Tag t;
    if (!parse_tag(buf_, pos, t)) fail("malformed XML tag");
    pos = t.end;
    if (t.name == "VTKFile") {
      type_ = t.attr["type"];
      if (t.attr.count("compressor")) {
        if (t.attr["compressor"] != "vtkZLibDataCompressor")
          fail("compressor '" + t.attr["compressor"] + "' not supported (zlib only)");
        zlib_ = true;
      }
      if (t.attr.count("byte_order") && t.attr["byte_order"] != "LittleEndian")
        fail("only LittleEndian VTK XML is supported");
      if (t.attr.count("header_type")) header_type_ = t.attr["header_type"];
      if (header_type_ != "UInt32" && header_type_ != "UInt64") fail("bad header_type");
    } else if (t.name == "ImageData") {
      std::istringstream e(t.attr["WholeExtent"]), o(t.attr["Origin"]), s(t.attr["Spacing"]);
      for (int& v : extent_) e >> v;
      for (double& v : origin_) o >> v;
      for (double& v : spacing_) s >> v;
      if (!e || !o || !s) fail("ImageData without WholeExtent/Origin/Spacing");
    } else if (t.name == "Piece") {
      if (t.attr.count("NumberOfPoints")) n_points_ = std::atol(t.attr["NumberOfPoints"].c_str());
    } else if (t.name == "PointData" || t.name == "CellData" || t.name == "Points" ||
               t.name == "Verts" || t.name == "Lines" || t.name == "Polys" || t.name == "Strips") {
      section = t.self_closing ? "" : t.name;
    } else if (!t.name.empty() && t.name[0] == '/' && t.name != "/DataArray") {
      section.clear();
    } else if (t.name == "DataArray") {
      ArrayRef a;
      a.type = t.attr["type"];
      a.components =
          t.attr.count("NumberOfComponents") ? std::atoi(t.attr["NumberOfComponents"].c_str()) : 1;
      a.format = t.attr["format"];
      if (type_size(a.type) == 0) fail("DataArray type '" + a.type + "' not supported");
      if (a.format == "appended") {
        a.offset = std::strtoull(t.attr["offset"].c_str(), nullptr, 10);
      } else if (a.format == "ascii") {
        size_t close = buf_.find("</DataArray>", pos);
        if (close == std::string::npos || t.self_closing) fail("ASCII DataArray without values");
        a.text_begin = pos;
        a.text_end = close;
        pos = close;
      } else {
        fail("DataArray format '" + a.format + "' not supported (ascii or appended raw only)");
      }
      std::string name = t.attr.count("Name") ? t.attr["Name"] : "";
      arrays_[section + "/" + name] = a;
    } else if (t.name == "AppendedData") {
      if (t.attr["encoding"] != "raw")
        fail("AppendedData encoding must be raw (base64 not supported)");
      size_t us = buf_.find('_', pos);
      if (us == std::string::npos) fail("AppendedData without '_' marker");
      appended_begin_ = us + 1;
      break;  // binary from here on
    }
  }
  if (type_ != "ImageData" && type_ != "PolyData") fail("not a VTK ImageData or PolyData file");
  if (type_ == "ImageData") {
    auto c = cells();
    n_cells_ = long(c[0]) * c[1] * c[2];
  }
}

std::array<int, 3> VtkXmlFile::cells() const {
  return {extent_[1] - extent_[0], extent_[3] - extent_[2], extent_[5] - extent_[4]};
}

bool VtkXmlFile::has_array(const std::string& section, const std::string& name) const {
  return arrays_.count(section + "/" + name) > 0;
}

std::vector<double> VtkXmlFile::array(const std::string& section, const std::string& name,
                                      int* components) const {
  auto it = arrays_.find(section + "/" + name);
  if (it == arrays_.end()) fail("no " + section + " array '" + name + "'");
  const ArrayRef& a = it->second;
  std::vector<double> v;
  if (a.format == "ascii") {
    v = parse_numbers(buf_.substr(a.text_begin, a.text_end - a.text_begin));
  } else {
    if (appended_begin_ == std::string::npos) fail("appended array but no AppendedData");
    size_t at = appended_begin_ + a.offset;
    size_t hs = header_type_ == "UInt64" ? 8 : 4;
    if (at + hs > file_size_)
      fail("array '" + name + "' lies past the end of the file (truncated?)");
    std::ifstream in(path_, std::ios::binary);
    in.seekg(std::streamoff(at));
    // One header word (UInt32 or UInt64) at the current position.
    auto word = [&]() {
      char head[8] = {0};
      if (!in.read(head, std::streamsize(hs))) fail("cannot read array '" + name + "'");
      uint64_t w = 0;
      if (hs == 8) {
        std::memcpy(&w, head, 8);
      } else {
        uint32_t w32;
        std::memcpy(&w32, head, 4);
        w = w32;
      }
      return w;
    };
    size_t ts = type_size(a.type);
    std::string bytes;
    if (!zlib_) {
      const uint64_t nbytes = word();
      if (at + hs + nbytes > file_size_) fail("array '" + name + "' is truncated");
      if (nbytes % ts) fail("array '" + name + "': byte count not a multiple of the type size");
      bytes.assign(size_t(nbytes), '\0');
      if (nbytes > 0 && !in.read(bytes.data(), std::streamsize(nbytes)))
        fail("cannot read array '" + name + "'");
    } else {
      // [blocks, block size, last block size if partial (0: full), compressed sizes], blocks.
      const uint64_t nblocks = word(), block = word(), last = word();
      if (nblocks > file_size_ || block == 0 || last > block)
        fail("array '" + name + "': bad zlib header");
      std::vector<uint64_t> csize(nblocks);
      uint64_t ctotal = 0;
      for (uint64_t& c : csize) ctotal += c = word();
      if (at + hs * (3 + nblocks) + ctotal > file_size_) fail("array '" + name + "' is truncated");
      const uint64_t nbytes = nblocks == 0 ? 0 : (nblocks - 1) * block + (last ? last : block);
      if (nbytes % ts) fail("array '" + name + "': byte count not a multiple of the type size");
      bytes.assign(size_t(nbytes), '\0');
      std::string cbuf;
      for (uint64_t b = 0; b < nblocks; ++b) {
        cbuf.resize(size_t(csize[b]));
        if (!in.read(cbuf.data(), std::streamsize(csize[b])))
          fail("cannot read array '" + name + "'");
        const uint64_t want = b + 1 == nblocks && last ? last : block;
        uLongf got = uLongf(want);
        if (uncompress(reinterpret_cast<Bytef*>(bytes.data() + b * block), &got,
                       reinterpret_cast<const Bytef*>(cbuf.data()), uLong(cbuf.size())) != Z_OK ||
            got != want)
          fail("array '" + name + "': zlib block " + std::to_string(b) + " is corrupt");
      }
    }
    const size_t nbytes = bytes.size();
    const char* src = bytes.data();
    size_t n = nbytes / ts;
    if (a.type == "Float32")
      convert<float>(src, n, v);
    else if (a.type == "Float64")
      convert<double>(src, n, v);
    else if (a.type == "Int32")
      convert<int32_t>(src, n, v);
    else if (a.type == "UInt32")
      convert<uint32_t>(src, n, v);
    else if (a.type == "Int64")
      convert<int64_t>(src, n, v);
    else if (a.type == "UInt64")
      convert<uint64_t>(src, n, v);
    else if (a.type == "Int8")
      convert<int8_t>(src, n, v);
    else if (a.type == "UInt8")
      convert<uint8_t>(src, n, v);
    else if (a.type == "Int16")
      convert<int16_t>(src, n, v);
    else
      convert<uint16_t>(src, n, v);
  }
  long expect = -1;
  if (section == "CellData" && type_ == "ImageData") expect = n_cells_;
  if (section == "PointData" || section == "Points") {
    if (type_ == "ImageData") {
      auto c = cells();
      expect = long(c[0] + 1) * (c[1] + 1) * (c[2] + 1);
    } else {
      expect = n_points_;
    }
  }
  if (expect >= 0 && long(v.size()) != expect * a.components)
    fail("array '" + name + "' has " + std::to_string(v.size()) + " values, expected " +
         std::to_string(expect * a.components));
  if (components) *components = a.components;
  return v;
}

std::vector<double> VtkXmlFile::points() const {
  for (const auto& [key, a] : arrays_)
    if (key.rfind("Points/", 0) == 0) {
      int nc = 0;
      auto v = array("Points", key.substr(7), &nc);
      if (nc != 3) fail("Points array must have 3 components");
      return v;
    }
  fail("no Points array");
}

}  // namespace hv::metrics
