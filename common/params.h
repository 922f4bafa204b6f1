// Validated YAML parameters.
//
// A ParamMap wraps one YAML mapping of a file. Each accessor reads one key, checks its type
// and range, records the resolved value (defaults included) for --print-config/provenance,
// and marks the key as used. done() rejects every key that was not read, so a typo in a
// parameter file is an error, not a silently ignored setting.
//
// Every failure throws hv::InputError with one line:
//   file:line:column: key.path: what is wrong (expected ...)
//
// Typical use:
//   auto root = hv::ParamMap::load_file(path);
//   auto g = root.map("geometry");
//   cfg.radius_cm = g.number("radius_cm", 1.25, hv::Range::positive());
//   g.done();
//   root.done();
//   std::string resolved = root.resolved_yaml();
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hv {

// Closed or open bounds for a number; the description goes into "(expected ...)".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range at_least(double a) {
    return {a, std::numeric_limits<double>::infinity(), false, false};
  }
  bool contains(double v) const;
  std::string describe() const;
};

class ParamList;

class ParamMap {
 public:
  // Loads and parses a file; a missing file or malformed YAML throws InputError.
  // The top level must be a mapping.
  static ParamMap load_file(const std::string& path);
  // Parses text (file_label is used in messages).
  static ParamMap load_string(const std::string& text, const std::string& file_label);

  // Required / optional-with-default scalars.
  double number(const std::string& key, Range r = Range::any());
  double number(const std::string& key, double def, Range r = Range::any());
  long integer(const std::string& key, Range r = Range::any());
  long integer(const std::string& key, long def, Range r = Range::any());
  bool boolean(const std::string& key);
  bool boolean(const std::string& key, bool def);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& def);
  // "file:line:col: path.key", the start of a message about the value of `key` (a file it
  // names that turns out to be missing when it is read, say).
  std::string where(const std::string& key) const;
  // `path` (the value of `key`, resolved by the caller) must be an existing file / folder
  // (require_file / require_dir below, located at the key).
  void check_file(const std::string& key, const std::string& path) const;
  void check_dir(const std::string& key, const std::string& path) const;
  // A string restricted to a set of choices.
  std::string choice(const std::string& key, const std::vector<std::string>& choices);
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& choices);
  // A fixed-size (n > 0) or any-size (n == 0) sequence of numbers.
  std::vector<double> numbers(const std::string& key, size_t n, Range r = Range::any());
  std::vector<double> numbers(const std::string& key, const std::vector<double>& def,
                              Range r = Range::any());

  bool has(const std::string& key) const;
  // Nested mapping: required, or nullopt when absent.
  ParamMap map(const std::string& key);
  std::optional<ParamMap> optional_map(const std::string& key);
  // Sequence of mappings (each element is a ParamMap).
  ParamList list(const std::string& key);
  std::optional<ParamList> optional_list(const std::string& key);

  // Throws for the first key that no accessor has read.
  void done();

  // Throws InputError located at `key` (or at this map when key is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& what,
                         const std::string& expected = "") const;

  // Resolved configuration (every value read, with defaults), as YAML text / node.
  std::string resolved_yaml() const;
  YAML::Node resolved() const;

  const std::string& file() const { return ctx_->file; }
  const std::string& path() const { return path_; }
  // Directory of the file (for resolving relative paths in the file), "." if none.
  std::string file_dir() const;

 private:
  struct Context {
    std::string file;
  };
  ParamMap(std::shared_ptr<Context> ctx, YAML::Node node, std::string path, YAML::Node out);
  YAML::Node lookup(const std::string& key) const;  // marks used; null node if absent
  std::string key_path(const std::string& key) const;
  [[noreturn]] void fail_at(const YAML::Node& where, const std::string& key,
                            const std::string& what, const std::string& expected) const;
  // A required key is absent: the message points at a key of this mapping that looks like a
  // misspelling of it (an unknown key within two edits), else at the mapping.
  [[noreturn]] void fail_missing(const std::string& key, const std::string& what,
                                 const std::string& expected) const;
  double to_number(const YAML::Node& n, const std::string& key, Range r) const;

  std::shared_ptr<Context> ctx_;
  YAML::Node node_;
  std::string path_;
  YAML::Node out_;
  std::shared_ptr<std::set<std::string>> used_;
  friend class ParamList;
};

class ParamList {
 public:
  size_t size() const { return items_.size(); }
  ParamMap& operator[](size_t i) { return items_[i]; }
  std::vector<ParamMap>::iterator begin() { return items_.begin(); }
  std::vector<ParamMap>::iterator end() { return items_.end(); }

 private:
  friend class ParamMap;
  std::vector<ParamMap> items_;
};

// `path` must be an existing file / folder; else an InputError "<where>: no file /abs/path
// (expected an existing file)", or "... is a folder" where a file is needed (and the reverse).
// `where` is ParamMap::where(key) of the key that named it.
void require_file(const std::string& where, const std::string& path);
void require_dir(const std::string& where, const std::string& path);

}  // namespace hv
