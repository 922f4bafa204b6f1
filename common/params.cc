#include "common/params.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/errors.h"

namespace hv {

namespace {

std::string fmt_num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// yaml-cpp marks are 0-based; -1 when the node came from no text.
std::string location(const std::string& file, const YAML::Mark& m) {
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "undefined";
  }
}

// A mapping with the same key twice is an error naming both lines (yaml-cpp keeps the first
// silently); checked through the whole document.
void check_duplicate_keys(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (n.IsMap()) {
    std::vector<std::pair<std::string, YAML::Mark>> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string();
      const std::string kp = path.empty() ? k : path + "." + k;
      for (const auto& [prev, mark] : seen)
        if (!k.empty() && prev == k)
          throw InputError(location(file, it->first.Mark()) + ": " + kp +
                           ": duplicate key (first at line " + std::to_string(mark.line + 1) +
                           "; a key may appear once)");
      seen.emplace_back(k, it->first.Mark());
      check_duplicate_keys(it->second, file, kp);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      check_duplicate_keys(n[i], file, path + "[" + std::to_string(i) + "]");
  }
}

// Edits (insert, delete, substitute, swap two neighbours) between a and b: the optimal string
// alignment distance.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "a finite number";
  if (has_lo && !has_hi) return std::string("a number ") + (lo_open ? "> " : ">= ") + fmt_num(lo);
  if (!has_lo && has_hi) return std::string("a number ") + (hi_open ? "< " : "<= ") + fmt_num(hi);
  return std::string("a number in ") + (lo_open ? "(" : "[") + fmt_num(lo) + ", " + fmt_num(hi) +
         (hi_open ? ")" : "]");
}

ParamMap::ParamMap(std::shared_ptr<Context> ctx, YAML::Node node, std::string path, YAML::Node out)
    : ctx_(std::move(ctx)),
      node_(node),
      path_(std::move(path)),
      out_(out),
      used_(std::make_shared<std::set<std::string>>()) {}

ParamMap ParamMap::load_string(const std::string& text, const std::string& file_label) {
  auto ctx = std::make_shared<Context>();
  ctx->file = file_label;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(location(file_label, e.mark) + ": malformed YAML: " + e.msg);
  }
  check_duplicate_keys(root, file_label, "");
  if (!root.IsMap()) {
    if (root.IsNull())
      throw InputError(file_label + ":1:1: (top level): empty file (expected a mapping)");
    throw InputError(location(file_label, root.Mark()) + ": (top level): is " + type_name(root) +
                     " (expected a mapping of keys)");
  }
  return ParamMap(ctx, root, "", YAML::Node(YAML::NodeType::Map));
}

ParamMap ParamMap::load_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory (expected a readable YAML file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file (expected a readable YAML file)");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), path);
}

std::string ParamMap::file_dir() const {
  auto p = ctx_->file.find_last_of('/');
  if (p == std::string::npos) return ".";
  if (p == 0) return "/";
  return ctx_->file.substr(0, p);
}

std::string ParamMap::key_path(const std::string& key) const {
  if (key.empty()) return path_.empty() ? "(top level)" : path_;
  return path_.empty() ? key : path_ + "." + key;
}

void ParamMap::fail_at(const YAML::Node& where, const std::string& key, const std::string& what,
                       const std::string& expected) const {
  std::string msg = location(ctx_->file, where.IsDefined() ? where.Mark() : node_.Mark()) + ": " +
                    key_path(key) + ": " + what;
  if (!expected.empty()) msg += " (expected " + expected + ")";
  throw InputError(msg);
}

void ParamMap::fail(const std::string& key, const std::string& what,
                    const std::string& expected) const {
  YAML::Node where = key.empty() ? node_ : node_[key];
  fail_at(where.IsDefined() ? where : node_, key, what, expected);
}

YAML::Node ParamMap::lookup(const std::string& key) const {
  used_->insert(key);
  const YAML::Node& cn = node_;
  YAML::Node n = cn[key];
  // An explicit null (`key: ~`, `key: null`, `key:` with nothing after it) is not "use the
  // default": the default is had by leaving the key out.
  if (n && n.IsNull()) {
    // An empty value has no position of its own: point at the key.
    YAML::Node where = n;
    for (auto it = cn.begin(); it != cn.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key) where = it->first;
    fail_at(where, key, "is null", "a value; leave the key out to take its default");
  }
  return n;
}

bool ParamMap::has(const std::string& key) const {
  const YAML::Node& cn = node_;
  return bool(cn[key]);
}

double ParamMap::to_number(const YAML::Node& n, const std::string& key, Range r) const {
  if (!n.IsScalar()) fail_at(n, key, std::string("is ") + type_name(n), r.describe());
  const std::string& s = n.Scalar();
  double v = 0.0;
  size_t used = 0;
  try {
    v = std::stod(s, &used);
  } catch (...) {
    used = 0;
  }
  // Accept YAML's .inf/.nan spellings only to reject them with a clear message.
  if (s == ".inf" || s == "-.inf" || s == ".nan" || s == ".NaN" || s == ".Inf") {
    fail_at(n, key, "'" + s + "' is not finite", r.describe());
  }
  if (used == 0 || used != s.size()) fail_at(n, key, "'" + s + "' is not a number", r.describe());
  if (!std::isfinite(v)) fail_at(n, key, "'" + s + "' is not finite", r.describe());
  if (!r.contains(v)) fail_at(n, key, "value " + s + " is out of range", r.describe());
  return v;
}

double ParamMap::number(const std::string& key, Range r) {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail_missing(key, "required key is missing", r.describe());
  double v = to_number(n, key, r);
  out_[key] = v;
  return v;
}

double ParamMap::number(const std::string& key, double def, Range r) {
  YAML::Node n = lookup(key);
  double v = (!n || n.IsNull()) ? def : to_number(n, key, r);
  out_[key] = v;
  return v;
}

namespace {
bool is_integral(double v) { return std::floor(v) == v && std::fabs(v) < 9.0e15; }
}  // namespace

long ParamMap::integer(const std::string& key, Range r) {
  YAML::Node n = lookup(key);
  std::string what = "an integer" + (r.describe() == "a finite number" ? "" : ", " + r.describe());
  if (!n || n.IsNull()) fail_missing(key, "required key is missing", what);
  double v = to_number(n, key, Range::any());
  if (!is_integral(v)) fail_at(n, key, "'" + n.Scalar() + "' is not an integer", what);
  if (!r.contains(v)) fail_at(n, key, "value " + n.Scalar() + " is out of range", what);
  out_[key] = long(v);
  return long(v);
}

long ParamMap::integer(const std::string& key, long def, Range r) {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) {
    out_[key] = def;
    return def;
  }
  std::string what = "an integer" + (r.describe() == "a finite number" ? "" : ", " + r.describe());
  double v = to_number(n, key, Range::any());
  if (!is_integral(v)) fail_at(n, key, "'" + n.Scalar() + "' is not an integer", what);
  if (!r.contains(v)) fail_at(n, key, "value " + n.Scalar() + " is out of range", what);
  out_[key] = long(v);
  return long(v);
}

namespace {
bool parse_bool(const std::string& s, bool& v) {
  if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on") return v = true, true;
  if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off")
    return v = false, true;
  return false;
}
}  // namespace

bool ParamMap::boolean(const std::string& key) {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail_missing(key, "required key is missing", "true or false");
  bool v = false;
  if (!n.IsScalar() || !parse_bool(n.Scalar(), v))
    fail_at(
        n, key,
        n.IsScalar() ? "'" + n.Scalar() + "' is not a boolean" : std::string("is ") + type_name(n),
        "true or false");
  out_[key] = v;
  return v;
}

bool ParamMap::boolean(const std::string& key, bool def) {
  if (!has(key)) {
    lookup(key);
    out_[key] = def;
    return def;
  }
  return boolean(key);
}

std::string ParamMap::string(const std::string& key) {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail_missing(key, "required key is missing", "a string");
  if (!n.IsScalar()) fail_at(n, key, std::string("is ") + type_name(n), "a string");
  out_[key] = n.Scalar();
  return n.Scalar();
}

std::string ParamMap::where(const std::string& key) const {
  const YAML::Node n = key.empty() ? node_ : node_[key];
  return location(ctx_->file, n.IsDefined() ? n.Mark() : node_.Mark()) + ": " + key_path(key);
}

void require_file(const std::string& where, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(where + ": " + echo(path, 300) + " is a folder (expected a file)");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(where + ": no file " + echo(path, 300) + " (expected an existing file)");
}

void require_dir(const std::string& where, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec))
    throw InputError(where + ": " + echo(path, 300) +
                     " is not a folder (expected an existing folder)");
  if (!std::filesystem::is_directory(path, ec))
    throw InputError(where + ": no folder " + echo(path, 300) + " (expected an existing folder)");
}

void ParamMap::check_file(const std::string& key, const std::string& path) const {
  require_file(where(key), path);
}

void ParamMap::check_dir(const std::string& key, const std::string& path) const {
  require_dir(where(key), path);
}

std::string ParamMap::string(const std::string& key, const std::string& def) {
  if (!has(key)) {
    lookup(key);
    out_[key] = def;
    return def;
  }
  return string(key);
}

namespace {
std::string join_choices(const std::vector<std::string>& c) {
  std::string s = "one of ";
  for (size_t i = 0; i < c.size(); ++i) s += (i ? ", " : "") + c[i];
  return s;
}
}  // namespace

std::string ParamMap::choice(const std::string& key, const std::vector<std::string>& choices) {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail_missing(key, "required key is missing", join_choices(choices));
  if (!n.IsScalar()) fail_at(n, key, std::string("is ") + type_name(n), join_choices(choices));
  for (const auto& c : choices)
    if (n.Scalar() == c) {
      out_[key] = c;
      return c;
    }
  fail_at(n, key, "'" + n.Scalar() + "' is not a valid choice", join_choices(choices));
}

std::string ParamMap::choice(const std::string& key, const std::string& def,
                             const std::vector<std::string>& choices) {
  if (!has(key)) {
    lookup(key);
    out_[key] = def;
    return def;
  }
  return choice(key, choices);
}

std::vector<double> ParamMap::numbers(const std::string& key, size_t count, Range r) {
  YAML::Node n = lookup(key);
  std::string what =
      (count ? "a sequence of " + std::to_string(count) : std::string("a sequence of")) +
      " numbers, each " + r.describe();
  if (!n || n.IsNull()) fail_missing(key, "required key is missing", what);
  if (!n.IsSequence()) fail_at(n, key, std::string("is ") + type_name(n), what);
  if (count && n.size() != count)
    fail_at(n, key, "has " + std::to_string(n.size()) + " entries", what);
  std::vector<double> v;
  for (size_t i = 0; i < n.size(); ++i)
    v.push_back(to_number(n[i], key + "[" + std::to_string(i) + "]", r));
  YAML::Node o(YAML::NodeType::Sequence);
  o.SetStyle(YAML::EmitterStyle::Flow);
  for (double x : v) o.push_back(x);
  out_[key] = o;
  return v;
}

std::vector<double> ParamMap::numbers(const std::string& key, const std::vector<double>& def,
                                      Range r) {
  if (!has(key)) {
    lookup(key);
    YAML::Node o(YAML::NodeType::Sequence);
    o.SetStyle(YAML::EmitterStyle::Flow);
    for (double x : def) o.push_back(x);
    out_[key] = o;
    return def;
  }
  return numbers(key, def.size(), r);
}

ParamMap ParamMap::map(const std::string& key) {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail_missing(key, "required section is missing", "a mapping");
  if (!n.IsMap()) fail_at(n, key, std::string("is ") + type_name(n), "a mapping");
  YAML::Node o(YAML::NodeType::Map);
  out_[key] = o;
  return ParamMap(ctx_, n, key_path(key), out_[key]);
}

std::optional<ParamMap> ParamMap::optional_map(const std::string& key) {
  if (!has(key)) {
    lookup(key);
    return std::nullopt;
  }
  return map(key);
}

ParamList ParamMap::list(const std::string& key) {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail_missing(key, "required list is missing", "a sequence of mappings");
  if (!n.IsSequence()) fail_at(n, key, std::string("is ") + type_name(n), "a sequence of mappings");
  YAML::Node o(YAML::NodeType::Sequence);
  ParamList l;
  for (size_t i = 0; i < n.size(); ++i) {
    std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      ParamMap tmp(ctx_, n[i], p, YAML::Node());
      tmp.fail_at(n[i], "", std::string("is ") + type_name(n[i]), "a mapping");
    }
    o.push_back(YAML::Node(YAML::NodeType::Map));
  }
  out_[key] = o;
  YAML::Node stored = out_[key];
  for (size_t i = 0; i < n.size(); ++i) {
    std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    l.items_.push_back(ParamMap(ctx_, n[i], p, stored[i]));
  }
  return l;
}

std::optional<ParamList> ParamMap::optional_list(const std::string& key) {
  if (!has(key)) {
    lookup(key);
    return std::nullopt;
  }
  return list(key);
}

void ParamMap::fail_missing(const std::string& key, const std::string& what,
                            const std::string& expected) const {
  if (node_.IsMap())
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string k = it->first.Scalar();
      if (used_->count(k) || k == key) continue;
      if (edit_distance(k, key) <= std::min<size_t>(2, key.size() / 3))
        fail_at(it->first, key,
                what + ": '" + k + "' here is not a known key, a misspelling of '" + key + "'?",
                expected);
    }
  fail_at(node_, key, what, expected);
}

void ParamMap::done() {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (!used_->count(k)) {
      std::string known;
      for (const auto& u : *used_) known += (known.empty() ? "" : ", ") + u;
      fail_at(it->first, k, "unknown key", known.empty() ? "no keys here" : "one of " + known);
    }
  }
}

YAML::Node ParamMap::resolved() const { return out_; }

std::string ParamMap::resolved_yaml() const {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << out_;
  return std::string(e.c_str()) + "\n";
}

}  // namespace hv
