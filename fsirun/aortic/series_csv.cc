#include "fsirun/aortic/series_csv.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace hv::fsi::aortic {

const std::vector<std::string>& series_contract_columns() {
  static const std::vector<std::string> c = {"t_s",
                                             "P_LV_mmHg",
                                             "P_Ao_mmHg",
                                             "P_Wk_mmHg",
                                             "Q_inlet_ml_per_s",
                                             "Q_outlet_ml_per_s",
                                             "Q_valve_ml_per_s"};
  return c;
}

namespace {

std::vector<std::string> all_columns(const std::vector<std::string>& extra) {
  auto c = series_contract_columns();
  for (const auto& e : extra) {
    if (e.empty() || e.find_first_of(",\n\r") != std::string::npos)
      throw std::invalid_argument("series.csv: bad column name '" + e + "'");
    c.push_back(e);
  }
  return c;
}

std::string header_line(const std::vector<std::string>& cols) {
  std::string h;
  for (size_t i = 0; i < cols.size(); ++i) h += (i ? "," : "") + cols[i];
  return h + "\n";
}

void write_all(int fd, const std::string& s, const std::string& path) {
  size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write " + path + " (" + std::strerror(errno) + ")");
    }
    off += size_t(n);
  }
}

}  // namespace

SeriesCsv::SeriesCsv(const std::string& path, const std::vector<std::string>& extra,
                     long interval_steps)
    : path_(path), columns_(all_columns(extra)), interval_(interval_steps) {
  write_file_atomic(path, header_line(columns_));
  open_append(path);
}

SeriesCsv SeriesCsv::resume(const std::string& path, const std::vector<std::string>& extra,
                            long interval_steps, double resume_t_s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return SeriesCsv(path, extra, interval_steps);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  SeriesCsv s;
  s.path_ = path;
  s.columns_ = all_columns(extra);
  s.interval_ = interval_steps;
  const std::string header = header_line(s.columns_);
  if (text.compare(0, header.size(), header) != 0)
    throw InputError(located(path, 1,
                             "header differs from this run's columns (expected " +
                                 header.substr(0, header.size() - 1) + ")"));
  // Keep complete rows (ending in '\n') whose time is not after the checkpoint's.
  std::string kept = header;
  size_t pos = header.size();
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // a partial last row: the crash cut it
    const std::string row = text.substr(pos, nl - pos + 1);
    char* end = nullptr;
    const double t = std::strtod(row.c_str(), &end);
    if (end == row.c_str() || !std::isfinite(t) || t > resume_t_s + 1e-9) break;
    kept += row;
    ++s.rows_;
    pos = nl + 1;
  }
  write_file_atomic(path, kept);
  s.open_append(path);
  return s;
}

void SeriesCsv::open_append(const std::string& path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + " (" + std::strerror(errno) + ")");
}

SeriesCsv::SeriesCsv(SeriesCsv&& o) noexcept
    : path_(std::move(o.path_)),
      columns_(std::move(o.columns_)),
      interval_(o.interval_),
      fd_(o.fd_),
      rows_(o.rows_) {
  o.fd_ = -1;
}

SeriesCsv::~SeriesCsv() {
  if (fd_ >= 0) ::close(fd_);
}

void SeriesCsv::append(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("series.csv: row has " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  // t with 15 significant digits (resume compares it with the checkpoint time), the rest 10.
  std::string row;
  char buf[40];
  for (size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buf, sizeof buf, i == 0 ? "%.15g" : ",%.10g", values[i]);
    row += buf;
  }
  row += '\n';
  write_all(fd_, row, path_);
  ++rows_;
}

void SeriesCsv::sync() {
  if (fd_ >= 0 && ::fsync(fd_) != 0)
    throw std::runtime_error("cannot fsync " + path_ + " (" + std::strerror(errno) + ")");
}

}  // namespace hv::fsi::aortic
