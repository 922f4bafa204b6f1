// IBAMR structure files (fsi-spec.md §7, valvegen-spec.md §6.6).
//
// Every file but .inst is: a count line, then exactly that many data lines. Text after '#' is a
// comment (kept for springs, dropped otherwise); lines that are blank after dropping the
// comment are skipped. Readers are strict: every token must parse completely, numbers must be
// finite, indices in range, and each failure is an InputError "file:line: what".
#include "common/structure_io.h"

#include <fmt/printf.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace hv {

namespace {

// One non-blank line of a structure file, split into whitespace-separated tokens.
struct Line {
  int number = 0;                // 1-based line number in the file
  std::vector<std::string> tok;  // tokens before any '#'
  std::string comment;           // text after the first '#', trimmed
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// The file as a list of its non-blank lines; a missing or unreadable file is bad input.
class LineReader {
 public:
  explicit LineReader(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw InputError(path_ + ": cannot open file");
    std::string text;
    int number = 0;
    while (std::getline(in, text)) {
      ++number;
      Line l;
      l.number = number;
      const auto hash = text.find('#');
      if (hash != std::string::npos) {
        l.comment = trim(text.substr(hash + 1));
        text.resize(hash);
      }
      // Split on blanks (space, tab, CR).
      for (size_t b = 0;;) {
        b = text.find_first_not_of(" \t\r\f\v", b);
        if (b == std::string::npos) break;
        size_t e = text.find_first_of(" \t\r\f\v", b);
        if (e == std::string::npos) e = text.size();
        l.tok.emplace_back(text, b, e - b);
        b = e;
      }
      if (!l.tok.empty()) lines_.push_back(std::move(l));
    }
    if (in.bad()) throw InputError(path_ + ": read error");
    last_line_ = number;
  }

  const std::string& path() const { return path_; }
  bool at_end() const { return next_ >= lines_.size(); }

  // The next non-blank line; `what` names the expected content if the file ends early.
  const Line& next(const std::string& what) {
    if (at_end())
      throw InputError(
          located(path_, std::max(1, last_line_), "file ends early: expected " + what));
    return lines_[next_++];
  }

  [[noreturn]] void fail(const Line& l, const std::string& what) const {
    throw InputError(located(path_, l.number, what));
  }

  // The count line: one non-negative integer and nothing else.
  long count(const std::string& what) {
    const Line& l = next("the count line (number of " + what + ")");
    if (l.tok.size() != 1)
      fail(l, "count line must hold one integer (the number of " + what + "), found " +
                  std::to_string(l.tok.size()) + " fields");
    const long n = integer(l, 0, "number of " + what);
    if (n < 0) fail(l, "number of " + what + " must be >= 0, got " + std::to_string(n));
    return n;
  }

  // Exactly `n` data lines follow. Too few: located at the count line (whose claim the file
  // contradicts); too many: located at the first extra line.
  std::vector<const Line*> data_lines(long n, const std::string& what, bool must_end = true) {
    const int count_line = next_ > 0 ? lines_[next_ - 1].number : 1;
    std::vector<const Line*> out;
    out.reserve(std::min(size_t(n), lines_.size() - next_));  // a huge bogus count fails below
    for (long k = 0; k < n; ++k) {
      if (at_end())
        throw InputError(located(
            path_, count_line,
            "count line says " + std::to_string(n) + " " + what + " but only " + std::to_string(k) +
                " follow (file ends at line " + std::to_string(last_line_) + ")"));
      out.push_back(&lines_[next_++]);
    }
    if (must_end && !at_end())
      fail(lines_[next_], "more " + what + " than the " + std::to_string(n) +
                              " the count line (line " + std::to_string(count_line) + ") says");
    return out;
  }

  // Token i of line l as an integer, parsed completely.
  long integer(const Line& l, size_t i, const std::string& name) const {
    const std::string& t = l.tok[i];
    long v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size())
      fail(l, name + ": '" + t + "' is not an integer");
    return v;
  }

  // Token i of line l as a finite number, parsed completely.
  double number(const Line& l, size_t i, const std::string& name) const {
    const std::string& t = l.tok[i];
    double v = 0.0;
    const char* b = t.data();
    if (*b == '+') ++b;  // from_chars rejects a leading '+', which C's strtod accepts
    const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range && p == t.data() + t.size())
      fail(l, name + ": '" + t + "' is not finite (outside the double range)");
    if (ec != std::errc() || p != t.data() + t.size())
      fail(l, name + ": '" + t + "' is not a number");
    if (!std::isfinite(v)) fail(l, name + ": '" + t + "' is not finite");
    return v;
  }

  double non_negative(const Line& l, size_t i, const std::string& name) const {
    const double v = number(l, i, name);
    if (v < 0.0) fail(l, name + " must be >= 0, got " + l.tok[i]);
    return v;
  }

  // A vertex index in [0, n_vertices) (upper bound unchecked when n_vertices < 0).
  int index(const Line& l, size_t i, const std::string& name, long n_vertices) const {
    const long v = integer(l, i, name);
    if (v < 0 || (n_vertices >= 0 && v >= n_vertices))
      fail(l, name + " " + std::to_string(v) + " out of range [0, " +
                  (n_vertices >= 0 ? std::to_string(n_vertices) : std::string("inf")) + ")");
    if (v > std::numeric_limits<int>::max()) fail(l, name + " " + std::to_string(v) + " too large");
    return int(v);
  }

  void field_count(const Line& l, size_t lo, size_t hi, const std::string& layout) const {
    if (l.tok.size() < lo || l.tok.size() > hi)
      fail(l, "expected " + layout + ", found " + std::to_string(l.tok.size()) + " fields");
  }

 private:
  std::string path_;
  std::vector<Line> lines_;
  size_t next_ = 0;
  int last_line_ = 0;
};

// printf layout into a std::string (the reference generator's %.14f / tab layout).
template <class... A>
std::string format(const char* fmt, A... a) {
  return fmt::sprintf(fmt, a...);
}

void require_finite(double v, const std::string& path, const std::string& what) {
  if (!std::isfinite(v)) throw std::invalid_argument(path + ": " + what + " is not finite");
}

void require_index(long v, const std::string& path, const std::string& what) {
  if (v < 0) throw std::invalid_argument(path + ": " + what + " is negative");
}

// A comment must stay on its line and must not start a second comment.
std::string one_line(const std::string& s) {
  std::string r = s;
  for (char& c : r)
    if (c == '\n' || c == '\r') c = ' ';
  return trim(r);
}

}  // namespace

// ---------------------------------------------------------------------------------- readers

std::vector<Vec3> read_vertex_file(const std::string& path) {
  LineReader r(path);
  const long n = r.count("vertices");
  std::vector<Vec3> x;
  const auto lines = r.data_lines(n, "vertices");
  x.reserve(lines.size());
  for (const Line* l : lines) {
    r.field_count(*l, 3, 3, "3 numbers 'x y z'");
    x.emplace_back(r.number(*l, 0, "x"), r.number(*l, 1, "y"), r.number(*l, 2, "z"));
  }
  return x;
}

std::vector<Spring> read_spring_file(const std::string& path, long n_vertices) {
  LineReader r(path);
  const long n = r.count("springs");
  std::vector<Spring> out;
  std::set<std::pair<int, int>> seen;
  const auto lines = r.data_lines(n, "springs");
  out.reserve(lines.size());
  for (const Line* l : lines) {
    r.field_count(*l, 4, size_t(-1), "'i j kappa rest [fn [params...]]'");
    Spring s;
    s.i = r.index(*l, 0, "spring vertex i", n_vertices);
    s.j = r.index(*l, 1, "spring vertex j", n_vertices);
    if (s.i == s.j) r.fail(*l, "spring connects vertex " + std::to_string(s.i) + " to itself");
    s.kappa = r.non_negative(*l, 2, "spring stiffness kappa");
    s.rest = r.non_negative(*l, 3, "spring rest length");
    if (l->tok.size() > 4) {
      const long fn = r.integer(*l, 4, "spring force function index");
      if (fn < 0) r.fail(*l, "spring force function index must be >= 0, got " + l->tok[4]);
      s.fn = int(fn);
    }
    for (size_t t = 5; t < l->tok.size(); ++t)
      s.extra.push_back(r.number(*l, t, "spring parameter " + std::to_string(t - 3)));
    s.comment = l->comment;
    s.line = l->number;
    // IBAMR keys a spring on its smaller index and keeps the first of a repeated pair.
    if (!seen.insert({std::min(s.i, s.j), std::max(s.i, s.j)}).second) {
      spdlog::warn("{}spring ({}, {}) repeated; keeping the first (as IBAMR does)",
                   located(path, l->number, ""), s.i, s.j);
      continue;
    }
    if (s.kappa == 0.0)
      spdlog::warn("{}spring ({}, {}) has zero stiffness", located(path, l->number, ""), s.i, s.j);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Target> read_target_file(const std::string& path, long n_vertices) {
  LineReader r(path);
  const long n = r.count("target points");
  std::vector<Target> out;
  std::set<int> seen;
  const auto lines = r.data_lines(n, "target points");
  out.reserve(lines.size());
  for (const Line* l : lines) {
    r.field_count(*l, 2, 3, "'idx kappa [eta]'");
    Target t;
    t.idx = r.index(*l, 0, "target vertex", n_vertices);
    t.kappa = r.non_negative(*l, 1, "target stiffness kappa");
    if (l->tok.size() > 2) t.eta = r.non_negative(*l, 2, "target damping eta");
    if (!seen.insert(t.idx).second) {
      spdlog::warn("{}target {} repeated; keeping the first (as IBAMR does)",
                   located(path, l->number, ""), t.idx);
      continue;
    }
    out.push_back(t);
  }
  return out;
}

std::vector<Beam> read_beam_file(const std::string& path, long n_vertices) {
  LineReader r(path);
  const long n = r.count("beams");
  std::vector<Beam> out;
  const auto lines = r.data_lines(n, "beams");
  out.reserve(lines.size());
  for (const Line* l : lines) {
    if (l->tok.size() == 5 || l->tok.size() == 6)
      r.fail(*l, "beam curvature needs all three components 'cx cy cz' or none");
    r.field_count(*l, 4, 7, "'prev master next bend [cx cy cz]'");
    Beam b;
    b.prev = r.index(*l, 0, "beam vertex prev", n_vertices);
    b.master = r.index(*l, 1, "beam vertex master", n_vertices);
    b.next = r.index(*l, 2, "beam vertex next", n_vertices);
    b.bend = r.non_negative(*l, 3, "beam bending rigidity");
    if (l->tok.size() == 7) {
      b.has_curvature = true;
      b.curvature = Vec3(r.number(*l, 4, "beam curvature cx"), r.number(*l, 5, "beam curvature cy"),
                         r.number(*l, 6, "beam curvature cz"));
    }
    out.push_back(b);
  }
  return out;
}

// .inst: meter count, the names (one per line), the point count, then "vertex meter node".
Instruments read_inst_file(const std::string& path, long n_vertices) {
  LineReader r(path);
  const long n_meters = r.count("meters");
  Instruments inst;
  for (const Line* l : r.data_lines(n_meters, "meter names", false)) {
    if (l->tok.size() != 1)
      r.fail(*l, "a meter name is one word, found " + std::to_string(l->tok.size()) + " fields");
    inst.meter_names.push_back(l->tok[0]);
  }
  const long n_points = r.count("meter points");
  std::vector<std::set<int>> nodes(static_cast<size_t>(n_meters));
  for (const Line* l : r.data_lines(n_points, "meter points")) {
    r.field_count(*l, 3, 3, "'vertex meter node'");
    InstPoint p;
    p.vertex = r.index(*l, 0, "meter point vertex", n_vertices);
    p.meter = r.index(*l, 1, "meter index", n_meters);
    p.node = r.index(*l, 2, "meter node index", -1);
    if (!nodes[size_t(p.meter)].insert(p.node).second)
      r.fail(*l, "meter " + std::to_string(p.meter) + " node " + std::to_string(p.node) +
                     " given twice");
    inst.points.push_back(p);
  }
  return inst;
}

// ---------------------------------------------------------------------------------- writers

void write_vertex_file(const std::string& path, const std::vector<Vec3>& x) {
  for (size_t v = 0; v < x.size(); ++v)
    for (int d = 0; d < 3; ++d) require_finite(x[v][d], path, "vertex " + std::to_string(v));
  write_file_atomic(path, [&](std::ostream& os) {
    os << x.size() << "\n";
    for (const Vec3& p : x) os << format("%.14f\t %.14f\t %.14f\n", p.x(), p.y(), p.z());
  });
}

void write_spring_file(const std::string& path, const std::vector<Spring>& springs) {
  for (size_t k = 0; k < springs.size(); ++k) {
    const Spring& s = springs[k];
    const std::string what = "spring " + std::to_string(k);
    require_index(s.i, path, what + " i");
    require_index(s.j, path, what + " j");
    require_index(s.fn, path, what + " fn");
    require_finite(s.kappa, path, what + " kappa");
    require_finite(s.rest, path, what + " rest");
    for (double e : s.extra) require_finite(e, path, what + " parameter");
    if (s.kappa < 0 || s.rest < 0)
      throw std::invalid_argument(path + ": " + what + " has negative kappa or rest length");
  }
  write_file_atomic(path, [&](std::ostream& os) {
    os << springs.size() << "\n";
    for (const Spring& s : springs) {
      // "i\t j\t kappa\t rest\t fn[\t params...][\t # comment]", smaller index first.
      os << format("%d\t %d\t %.14f\t %.14f\t %d", std::min(s.i, s.j), std::max(s.i, s.j), s.kappa,
                   s.rest, s.fn);
      for (double e : s.extra) os << format("\t %.14f", e);
      const std::string c = one_line(s.comment);
      if (!c.empty()) os << "\t # " << c;
      os << "\n";
    }
  });
}

void write_target_file(const std::string& path, const std::vector<Target>& targets) {
  for (size_t k = 0; k < targets.size(); ++k) {
    const Target& t = targets[k];
    require_index(t.idx, path, "target " + std::to_string(k));
    require_finite(t.kappa, path, "target " + std::to_string(k) + " kappa");
    require_finite(t.eta, path, "target " + std::to_string(k) + " eta");
    if (t.kappa < 0 || t.eta < 0)
      throw std::invalid_argument(path + ": target " + std::to_string(k) + " negative kappa/eta");
  }
  write_file_atomic(path, [&](std::ostream& os) {
    os << targets.size() << "\n";
    for (const Target& t : targets) {
      os << format("%d\t %.14f", t.idx, t.kappa);
      if (t.eta > 0.0) os << format("\t %.14f", t.eta);  // eta column only when damped
      os << "\n";
    }
  });
}

void write_beam_file(const std::string& path, const std::vector<Beam>& beams) {
  for (size_t k = 0; k < beams.size(); ++k) {
    const Beam& b = beams[k];
    const std::string what = "beam " + std::to_string(k);
    require_index(b.prev, path, what);
    require_index(b.master, path, what);
    require_index(b.next, path, what);
    require_finite(b.bend, path, what + " bend");
    for (int d = 0; d < 3; ++d) require_finite(b.curvature[d], path, what + " curvature");
    if (b.bend < 0) throw std::invalid_argument(path + ": " + what + " negative bend");
  }
  write_file_atomic(path, [&](std::ostream& os) {
    os << beams.size() << "\n";
    for (const Beam& b : beams) {
      os << format("%d\t %d\t %d\t %.14f", b.prev, b.master, b.next, b.bend);
      if (b.has_curvature)
        os << format("\t %.14f\t %.14f\t %.14f", b.curvature.x(), b.curvature.y(), b.curvature.z());
      os << "\n";
    }
  });
}

// The generator's exact layout (valvegen-spec.md §6.6): "1   # num meters in file",
// "meter_0   # name", "<n>  # number of meter points", then "vertex \tmeter \t node" lines.
void write_inst_file(const std::string& path, const Instruments& inst) {
  for (const std::string& name : inst.meter_names)
    if (name.empty() || name.find_first_of(" \t\r\n#") != std::string::npos)
      throw std::invalid_argument(path + ": meter name '" + name +
                                  "' must be one word without '#'");
  for (const InstPoint& p : inst.points) {
    require_index(p.vertex, path, "meter point vertex");
    require_index(p.node, path, "meter point node");
    if (p.meter < 0 || size_t(p.meter) >= inst.meter_names.size())
      throw std::invalid_argument(path + ": meter index " + std::to_string(p.meter) +
                                  " has no name");
  }
  write_file_atomic(path, [&](std::ostream& os) {
    os << inst.meter_names.size() << "   # num meters in file\n";
    for (const std::string& name : inst.meter_names) os << name << "   # name\n";
    os << inst.points.size() << "  # number of meter points\n";
    for (const InstPoint& p : inst.points)
      os << format("%d \t%d \t %d\n", p.vertex, p.meter, p.node);
  });
}

// ------------------------------------------------------------------------------- structures

Structure read_structure(const std::string& dir, const std::string& name) {
  namespace fs = std::filesystem;
  const std::string base = (fs::path(dir) / name).string();
  Structure s;
  s.name = name;
  s.vertices = read_vertex_file(base + ".vertex");
  const long n = long(s.vertices.size());
  if (fs::exists(base + ".spring")) s.springs = read_spring_file(base + ".spring", n);
  if (fs::exists(base + ".target")) s.targets = read_target_file(base + ".target", n);
  if (fs::exists(base + ".beam")) s.beams = read_beam_file(base + ".beam", n);
  if (fs::exists(base + ".inst")) s.instruments = read_inst_file(base + ".inst", n);
  return s;
}

// Writes the files of the non-empty parts; an optional file left over from an earlier
// structure of the same name is removed, so reading the folder back gives `s`.
void write_structure(const std::string& dir, const Structure& s) {
  namespace fs = std::filesystem;
  if (s.name.empty()) throw std::invalid_argument("write_structure: empty structure name");
  make_directories(dir);
  const std::string base = (fs::path(dir) / s.name).string();
  auto optional = [&](const std::string& ext, bool present, auto write) {
    if (present) {
      write(base + ext);
    } else {
      std::error_code ec;
      fs::remove(base + ext, ec);
    }
  };
  write_vertex_file(base + ".vertex", s.vertices);
  optional(".spring", !s.springs.empty(),
           [&](const std::string& p) { write_spring_file(p, s.springs); });
  optional(".target", !s.targets.empty(),
           [&](const std::string& p) { write_target_file(p, s.targets); });
  optional(".beam", !s.beams.empty(), [&](const std::string& p) { write_beam_file(p, s.beams); });
  optional(".inst", !s.instruments.meter_names.empty(),
           [&](const std::string& p) { write_inst_file(p, s.instruments); });
}

}  // namespace hv
