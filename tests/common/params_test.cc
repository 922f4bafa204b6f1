// Validated YAML parameters: every bad-input path gives one line naming file:line:column and
// the key path, and the resolved configuration round-trips.
#include "common/params.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/errors.h"

namespace hv {
namespace {

// Runs f and returns the InputError message ("" if none was thrown).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kCase =
    "geometry:\n"
    "  radius_cm: 1.25\n"
    "  N: 96\n"
    "solver:\n"
    "  tolerance: 1.0e-3\n"
    "  method: newton\n"
    "  verbose: true\n"
    "  pressures_mmHg: [0, -30, -60]\n";

TEST(Params, ReadsTypedValuesAndDefaults) {
  auto root = ParamMap::load_string(kCase, "case.yaml");
  auto g = root.map("geometry");
  EXPECT_DOUBLE_EQ(g.number("radius_cm", Range::positive()), 1.25);
  EXPECT_EQ(g.integer("N", Range::at_least(12)), 96);
  EXPECT_DOUBLE_EQ(g.number("height_cm", 1.75, Range::positive()), 1.75);  // default
  g.done();
  auto s = root.map("solver");
  EXPECT_DOUBLE_EQ(s.number("tolerance", Range::positive()), 1e-3);
  EXPECT_EQ(s.choice("method", {"newton", "ceres"}), "newton");
  EXPECT_TRUE(s.boolean("verbose"));
  auto p = s.numbers("pressures_mmHg", 0);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[2], -60);
  s.done();
  root.done();
}

TEST(Params, ResolvedConfigurationRoundTrips) {
  auto root = ParamMap::load_string(kCase, "case.yaml");
  auto g = root.map("geometry");
  g.number("radius_cm");
  g.integer("N");
  g.number("height_cm", 1.75);
  std::string text = root.resolved_yaml();
  auto again = ParamMap::load_string(text, "resolved.yaml");
  auto g2 = again.map("geometry");
  EXPECT_DOUBLE_EQ(g2.number("height_cm"), 1.75);
  EXPECT_DOUBLE_EQ(g2.number("radius_cm"), 1.25);
  EXPECT_EQ(g2.integer("N"), 96);
  g2.done();
  again.done();
}

TEST(Params, UnknownKeyNamesFileLineColumnAndPath) {
  auto root = ParamMap::load_string("geometry:\n  radius_cm: 1.25\n  raduis: 2\n", "c.yaml");
  auto g = root.map("geometry");
  g.number("radius_cm");
  std::string m = error_of([&] { g.done(); });
  EXPECT_EQ(m, "c.yaml:3:3: geometry.raduis: unknown key (expected one of radius_cm)");
}

TEST(Params, WrongTypeIsReported) {
  auto root = ParamMap::load_string("geometry:\n  radius_cm: wide\n", "c.yaml");
  auto g = root.map("geometry");
  std::string m = error_of([&] { g.number("radius_cm", Range::positive()); });
  EXPECT_EQ(m, "c.yaml:2:14: geometry.radius_cm: 'wide' is not a number (expected a number > 0)");
  auto r2 = ParamMap::load_string("geometry: 3\n", "c.yaml");
  EXPECT_NE(error_of([&] {
              r2.map("geometry");
            }).find("c.yaml:1:11: geometry: is a scalar (expected a mapping)"),
            std::string::npos);
  auto r3 = ParamMap::load_string("n: 2.5\nflag: maybe\nm: [1, 2]\n", "c.yaml");
  EXPECT_NE(error_of([&] { r3.integer("n"); }).find("c.yaml:1:4: n: '2.5' is not an integer"),
            std::string::npos);
  EXPECT_NE(
      error_of([&] { r3.boolean("flag"); }).find("c.yaml:2:7: flag: 'maybe' is not a boolean"),
      std::string::npos);
  EXPECT_NE(error_of([&] {
              r3.numbers("m", 3);
            }).find("c.yaml:3:4: m: has 2 entries (expected a sequence of 3"),
            std::string::npos);
}

TEST(Params, OutOfRangeAndNonFinite) {
  auto root = ParamMap::load_string("a: -1\nb: .nan\nc: 7\nd: euler\n", "c.yaml");
  EXPECT_EQ(error_of([&] { root.number("a", Range::positive()); }),
            "c.yaml:1:4: a: value -1 is out of range (expected a number > 0)");
  EXPECT_NE(error_of([&] { root.number("b"); }).find("c.yaml:2:4: b: '.nan' is not finite"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { root.integer("c", Range::closed(1, 6)); }),
            "c.yaml:3:4: c: value 7 is out of range (expected an integer, a number in [1, 6])");
  EXPECT_EQ(error_of([&] {
              root.choice("d", {"ab2", "rk3"});
            }),
            "c.yaml:4:4: d: 'euler' is not a valid choice (expected one of ab2, rk3)");
}

TEST(Params, MissingRequiredKeyPointsAtItsMapping) {
  auto root = ParamMap::load_string("solver:\n  method: newton\n", "c.yaml");
  auto s = root.map("solver");
  EXPECT_EQ(error_of([&] { s.number("tolerance", Range::positive()); }),
            "c.yaml:2:3: solver.tolerance: required key is missing (expected a number > 0)");
  EXPECT_NE(error_of([&] { root.map("geometry"); }).find("geometry: required section is missing"),
            std::string::npos);
}

// A required key that is absent while an unknown key within two edits is present: the message
// points at the misspelt key's line and names both spellings. Keys already read, the missing
// key's own absence without a near spelling, and far-off keys keep the plain message.
TEST(Params, MissingKeyNamesALikelyMisspelling) {
  auto root = ParamMap::load_string("N: 96\ntensoin:\n  alpha: 1.6\n", "v.yaml");
  root.number("N", Range::positive());
  EXPECT_EQ(
      error_of([&] { root.map("tension"); }),
      "v.yaml:2:1: tension: required section is missing: 'tensoin' here is not a known key, a "
      "misspelling of 'tension'? (expected a mapping)");
  auto t = ParamMap::load_string("time:\n  dts: 5.0e-5\n  end_time_s: 0.8\n", "r.yaml").map("time");
  EXPECT_NE(error_of([&] { t.number("dt_s", Range::positive()); }).find("r.yaml:2:3: time.dt_s"),
            std::string::npos);
  auto far = ParamMap::load_string("colour: red\n", "f.yaml");
  EXPECT_EQ(error_of([&] { far.map("geometry"); }).find("misspelling"), std::string::npos);
  auto short_key = ParamMap::load_string("M: 96\n", "s.yaml");
  EXPECT_EQ(error_of([&] { short_key.number("N", Range::positive()); }).find("misspelling"),
            std::string::npos);
}

// A path value that must exist: the error names the key's line, the resolved path, and what a
// folder given for a file (or the reverse) is.
TEST(Params, PathsMustExistAtTheirKey) {
  const std::string dir = ::testing::TempDir() + "hv_params_paths";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/ring.vertex") << "3\n"; }
  auto m = ParamMap::load_string("a:\n  ring_file: ring.vertex\n  dir: nowhere\n", "p.yaml");
  auto a = m.map("a");
  a.string("ring_file");
  a.string("dir");
  EXPECT_EQ(error_of([&] { a.check_file("ring_file", dir + "/ring.vertex"); }), "");
  EXPECT_EQ(
      error_of([&] { a.check_file("ring_file", dir + "/none.vertex"); }),
      "p.yaml:2:14: a.ring_file: no file " + dir + "/none.vertex (expected an existing file)");
  EXPECT_EQ(error_of([&] { a.check_file("ring_file", dir); }),
            "p.yaml:2:14: a.ring_file: " + dir + " is a folder (expected a file)");
  EXPECT_EQ(error_of([&] { a.check_dir("dir", dir); }), "");
  EXPECT_EQ(error_of([&] { a.check_dir("dir", dir + "/nowhere"); }),
            "p.yaml:3:8: a.dir: no folder " + dir + "/nowhere (expected an existing folder)");
  EXPECT_EQ(
      error_of([&] { a.check_dir("dir", dir + "/ring.vertex"); }),
      "p.yaml:3:8: a.dir: " + dir + "/ring.vertex is not a folder (expected an existing folder)");
  std::filesystem::remove_all(dir);
}

TEST(Params, MalformedYamlAndMissingFile) {
  std::string m = error_of([] { ParamMap::load_string("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_EQ(m.rfind("bad.yaml:", 0), 0u) << m;
  EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos);  // one line
  std::string f = error_of([] { ParamMap::load_file("/nonexistent/case.yaml"); });
  EXPECT_EQ(f, "/nonexistent/case.yaml: cannot open file (expected a readable YAML file)");
  EXPECT_NE(
      error_of([] { ParamMap::load_string("- 1\n- 2\n", "l.yaml"); }).find("expected a mapping"),
      std::string::npos);
  EXPECT_NE(error_of([] { ParamMap::load_string("", "e.yaml"); }).find("empty file"),
            std::string::npos);
}

// A key given twice is an error naming both lines, at any depth (yaml-cpp alone keeps the
// first silently).
TEST(Params, DuplicateKeysNameBothLines) {
  EXPECT_EQ(error_of([] { ParamMap::load_string("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3:1: a: duplicate key (first at line 1; a key may appear once)");
  EXPECT_EQ(error_of([] { ParamMap::load_string("s:\n  x: 1\n  y: 2\n  x: 1\n", "d.yaml"); }),
            "d.yaml:4:3: s.x: duplicate key (first at line 2; a key may appear once)");
  EXPECT_EQ(error_of([] { ParamMap::load_string("l:\n  - {k: 1, k: 2}\n", "d.yaml"); }),
            "d.yaml:2:12: l[0].k: duplicate key (first at line 2; a key may appear once)");
  EXPECT_EQ(error_of([] { ParamMap::load_string("a: 1\nb: {a: 1}\n", "d.yaml"); }),
            "");  // other maps
}

// An explicit null is not the default: an error wherever the key is read.
TEST(Params, ExplicitNullIsAnError) {
  for (const char* v : {"~", "null", ""}) {
    auto root = ParamMap::load_string(std::string("pressure_mmHg: ") + v + "\n", "n.yaml");
    const std::string m = error_of([&] { root.number("pressure_mmHg", 60.0, Range::positive()); });
    EXPECT_EQ(m.rfind("n.yaml:1:", 0), 0u) << v << ": " << m;
    EXPECT_NE(
        m.find("pressure_mmHg: is null (expected a value; leave the key out to take its default)"),
        std::string::npos)
        << m;
  }
  auto root = ParamMap::load_string("flag: null\nname: ~\nsec:\nlist: ~\n", "n.yaml");
  EXPECT_NE(error_of([&] { root.boolean("flag", true); }).find("flag: is null"), std::string::npos);
  EXPECT_NE(error_of([&] { root.string("name", "x"); }).find("name: is null"), std::string::npos);
  EXPECT_NE(error_of([&] { root.optional_map("sec"); }).find("sec: is null"), std::string::npos);
  EXPECT_NE(error_of([&] { root.optional_list("list"); }).find("list: is null"), std::string::npos);
  auto absent = ParamMap::load_string("other: 1\n", "n.yaml");
  EXPECT_EQ(absent.number("pressure_mmHg", 60.0), 60.0);  // leaving the key out is the default
}

TEST(Params, ADirectoryIsNotAYamlFile) {
  EXPECT_EQ(error_of([] { ParamMap::load_file("/tmp"); }),
            "/tmp: is a directory (expected a readable YAML file)");
}

TEST(Params, ListsOfMappingsCarryIndexInPath) {
  auto root = ParamMap::load_string(
      "structures:\n  - name: valve\n  - name: aorta\n    kernel: IB_7\n", "r.yaml");
  auto l = root.list("structures");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].string("name"), "valve");
  EXPECT_EQ(error_of([&] {
              l[1].choice("kernel", {"IB_4", "IB_5"});
            }),
            "r.yaml:4:13: structures[1].kernel: 'IB_7' is not a valid choice (expected one of "
            "IB_4, IB_5)");
}

TEST(Params, RangeDescriptions) {
  EXPECT_EQ(Range::closed(0, 1).describe(), "a number in [0, 1]");
  EXPECT_EQ(Range::non_negative().describe(), "a number >= 0");
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_FALSE(Range::any().contains(std::nan("")));
}

}  // namespace
}  // namespace hv
