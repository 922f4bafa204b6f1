#include "tools/valvemetrics/series_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/errors.h"

namespace hv::metrics {
namespace {

std::string at_line(const std::string& file, int line, const std::string& what) {
  return file + ":" + std::to_string(line) + ": " + what;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream ss(line);
  while (std::getline(ss, field, ',')) {
    size_t a = field.find_first_not_of(" \t\r");
    size_t b = field.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : field.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

bool Series::has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& Series::column(const std::string& name) const {
  for (size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return columns[c];
  throw InputError(file + ": no column '" + name + "' in the header");
}

Series read_series_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (missing file?)");
  Series s;
  s.file = path;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line[0] == '#') continue;
    auto f = split_fields(line);
    if (s.names.empty()) {
      for (const auto& n : f)
        if (n.empty()) throw InputError(at_line(path, lineno, "empty column name in the header"));
      s.names = f;
      s.columns.assign(f.size(), {});
      continue;
    }
    if (f.size() != s.names.size())
      throw InputError(at_line(
          path, lineno,
          std::to_string(f.size()) + " fields, the header has " + std::to_string(s.names.size())));
    for (size_t c = 0; c < f.size(); ++c) {
      const char* b = f[c].c_str();
      char* e = nullptr;
      errno = 0;
      double v = std::strtod(b, &e);
      if (f[c].empty() || *e != '\0' || errno == ERANGE || !std::isfinite(v))
        throw InputError(at_line(
            path, lineno, "column '" + s.names[c] + "': '" + f[c] + "' is not a finite number"));
      s.columns[c].push_back(v);
    }
    size_t r = s.columns[0].size();
    if (r >= 2 && !(s.columns[0][r - 1] > s.columns[0][r - 2]))
      throw InputError(at_line(path, lineno, "time '" + s.names[0] + "' does not increase"));
  }
  if (s.names.empty()) throw InputError(path + ": empty file (no header row)");
  if (s.rows() < 2) throw InputError(path + ": fewer than two data rows");
  return s;
}

}  // namespace hv::metrics
