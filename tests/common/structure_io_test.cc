// IBAMR structure files: round trips, the reference generator's exact text layout, and every
// bad-input path of the readers (each message must name the file and the line).
#include "common/structure_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>

#include "common/errors.h"

namespace {

namespace fs = std::filesystem;
using hv::Vec3;

class StructureIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("hv_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  static std::string slurp(const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

// The call must throw InputError whose message starts with "<file>:<line>: " and contains `what`.
void expect_error_at(const std::function<void()>& call, const std::string& file, int line,
                     const std::string& what) {
  try {
    call();
    ADD_FAILURE() << "no InputError; expected " << file << ":" << line << ": ..." << what;
  } catch (const hv::InputError& e) {
    const std::string msg = e.what();
    const std::string prefix = file + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "message: " << msg << "\nexpected prefix: " << prefix;
    EXPECT_NE(msg.find(what), std::string::npos) << "message: " << msg << "\nexpected: " << what;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

// %.14f keeps 14 decimals: |read - written| <= 0.5e-14 plus the double rounding of the parse.
constexpr double kFixed14 = 0.5e-14 + 4e-15;

TEST_F(StructureIo, VertexRoundTrip) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  std::vector<Vec3> x;
  for (int i = 0; i < 257; ++i) x.emplace_back(u(rng), u(rng), u(rng));
  x.emplace_back(0.0, -0.0, 1e-15);
  hv::write_vertex_file(path("v.vertex"), x);
  const auto y = hv::read_vertex_file(path("v.vertex"));
  ASSERT_EQ(y.size(), x.size());
  for (size_t i = 0; i < x.size(); ++i)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(y[i][d], x[i][d], kFixed14) << i;
  // Layout: count line, then "x\t y\t z" with %.14f.
  std::istringstream s(slurp(path("v.vertex")));
  std::string l1, l2;
  std::getline(s, l1);
  std::getline(s, l2);
  EXPECT_EQ(l1, "258");
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.14f\t %.14f\t %.14f", x[0].x(), x[0].y(), x[0].z());
  EXPECT_EQ(l2, buf);
}

TEST_F(StructureIo, SpringRoundTripAndExactLineLayout) {
  std::vector<hv::Spring> s(3);
  s[0] = {5, 2, 1234.5, 0.0125, 0, {}, "1"};  // written smaller index first
  s[1] = {0, 7, 3.25e4, 0.03333333333333, 2, {57.6, 0.5}, "0"};
  s[2] = {3, 4, 0.0, 1.0, 3, {}, ""};  // no comment
  hv::write_spring_file(path("a.spring"), s);
  const std::string text = slurp(path("a.spring"));
  std::istringstream is(text);
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line, "3");
  std::getline(is, line);
  EXPECT_EQ(line, "2\t 5\t 1234.50000000000000\t 0.01250000000000\t 0\t # 1");
  std::getline(is, line);
  EXPECT_EQ(line,
            "0\t 7\t 32500.00000000000000\t 0.03333333333333\t 2\t 57.60000000000000\t "
            "0.50000000000000\t # 0");
  std::getline(is, line);
  EXPECT_EQ(line, "3\t 4\t 0.00000000000000\t 1.00000000000000\t 3");

  const auto r = hv::read_spring_file(path("a.spring"), 8);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].i, 2);
  EXPECT_EQ(r[0].j, 5);
  EXPECT_EQ(r[0].kappa, 1234.5);
  EXPECT_EQ(r[0].rest, 0.0125);
  EXPECT_EQ(r[0].fn, 0);
  EXPECT_TRUE(r[0].extra.empty());
  EXPECT_EQ(r[0].comment, "1");
  EXPECT_EQ(r[1].fn, 2);
  EXPECT_EQ(r[1].extra, (std::vector<double>{57.6, 0.5}));
  EXPECT_NEAR(r[1].rest, 0.03333333333333, 1e-17);
  EXPECT_EQ(r[1].comment, "0");
  EXPECT_EQ(r[2].fn, 3);
  EXPECT_EQ(r[2].comment, "");
}

TEST_F(StructureIo, SpringOptionalColumnsAndIbamrDuplicates) {
  // The 2025 aorta writer: "i j k rest" with no function index -> fn 0. Repeated pairs (in
  // either order) are skipped, first kept, as IBAMR does; blank and comment lines are skipped.
  const auto f = write("b.spring",
                       "# springs\n4\n0 1 10 0.5\n\n1 0 99 9\n1 2 20 0.25 1 7 8  # collagen\n"
                       "2 3 30 0.125\n");
  const auto r = hv::read_spring_file(f, 4);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].fn, 0);
  EXPECT_EQ(r[0].kappa, 10.0);  // the first (0, 1) kept
  EXPECT_EQ(r[1].fn, 1);
  EXPECT_EQ(r[1].extra, (std::vector<double>{7, 8}));
  EXPECT_EQ(r[1].comment, "collagen");
  EXPECT_EQ(r[2].j, 3);
}

TEST_F(StructureIo, TargetRoundTripEtaColumnOnlyWhenDamped) {
  std::vector<hv::Target> t = {{0, 2.5e5, 0.0}, {9, 1.0 / 3.0, 12.5}};
  hv::write_target_file(path("a.target"), t);
  EXPECT_EQ(slurp(path("a.target")),
            "2\n0\t 250000.00000000000000\n9\t 0.33333333333333\t 12.50000000000000\n");
  const auto r = hv::read_target_file(path("a.target"), 10);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].idx, 0);
  EXPECT_EQ(r[0].kappa, 2.5e5);
  EXPECT_EQ(r[0].eta, 0.0);
  EXPECT_EQ(r[1].idx, 9);
  EXPECT_NEAR(r[1].kappa, 1.0 / 3.0, kFixed14);
  EXPECT_EQ(r[1].eta, 12.5);
}

TEST_F(StructureIo, BeamRoundTripWithAndWithoutCurvature) {
  std::vector<hv::Beam> b(2);
  b[0] = {0, 1, 2, 0.75, false, Vec3::Zero()};
  b[1] = {1, 2, 3, 1.5, true, Vec3(0.1, -0.2, 0.3)};
  hv::write_beam_file(path("a.beam"), b);
  EXPECT_EQ(slurp(path("a.beam")),
            "2\n0\t 1\t 2\t 0.75000000000000\n1\t 2\t 3\t 1.50000000000000\t 0.10000000000000\t "
            "-0.20000000000000\t 0.30000000000000\n");
  const auto r = hv::read_beam_file(path("a.beam"), 4);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].has_curvature);
  EXPECT_EQ(r[0].bend, 0.75);
  EXPECT_TRUE(r[1].has_curvature);
  EXPECT_EQ(r[1].master, 2);
  EXPECT_LT((r[1].curvature - Vec3(0.1, -0.2, 0.3)).norm(), 1e-15);
}

TEST_F(StructureIo, InstExactGeneratorLayoutAndRoundTrip) {
  hv::Instruments inst;
  inst.meter_names = {"meter_0"};
  for (int m = 0; m < 3; ++m) inst.points.push_back({1874 + m, 0, m});
  hv::write_inst_file(path("a.inst"), inst);
  EXPECT_EQ(slurp(path("a.inst")),
            "1   # num meters in file\n"
            "meter_0   # name\n"
            "3  # number of meter points\n"
            "1874 \t0 \t 0\n"
            "1875 \t0 \t 1\n"
            "1876 \t0 \t 2\n");
  const auto r = hv::read_inst_file(path("a.inst"), 1877);
  EXPECT_EQ(r.meter_names, inst.meter_names);
  ASSERT_EQ(r.points.size(), 3u);
  for (int m = 0; m < 3; ++m) {
    EXPECT_EQ(r.points[m].vertex, 1874 + m);
    EXPECT_EQ(r.points[m].meter, 0);
    EXPECT_EQ(r.points[m].node, m);
  }
}

TEST_F(StructureIo, StructureRoundTripAndOptionalFiles) {
  hv::Structure s;
  s.name = "aortic_no_partition_8";
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5}};
  s.springs = {{0, 1, 10, 1, 0, {}, "0"}, {1, 2, 20, 1, 2, {}, "1"}};
  s.targets = {{3, 5.0, 0.0}};
  s.instruments.meter_names = {"meter_0"};
  s.instruments.points = {{0, 0, 0}, {1, 0, 1}, {2, 0, 2}};
  const std::string d = path("valve");
  hv::write_structure(d, s);
  EXPECT_FALSE(fs::exists(d + "/aortic_no_partition_8.beam"));
  auto r = hv::read_structure(d, s.name);
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.vertices, s.vertices);
  ASSERT_EQ(r.springs.size(), 2u);
  EXPECT_EQ(r.springs[1].fn, 2);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_EQ(r.targets[0].idx, 3);
  EXPECT_TRUE(r.beams.empty());
  EXPECT_EQ(r.instruments.points.size(), 3u);
  // Rewritten without springs: the stale .spring goes, reading gives no springs.
  s.springs.clear();
  hv::write_structure(d, s);
  EXPECT_FALSE(fs::exists(d + "/aortic_no_partition_8.spring"));
  r = hv::read_structure(d, s.name);
  EXPECT_TRUE(r.springs.empty());
  // Index range is checked against the structure's own vertex count.
  write("valve/aortic_no_partition_8.target", "1\n4 1.0\n");
  expect_error_at([&] { hv::read_structure(d, s.name); }, d + "/aortic_no_partition_8.target", 2,
                  "out of range [0, 4)");
  // No .vertex: an error naming the file.
  EXPECT_THROW(
      {
        try {
          hv::read_structure(d, "nothing");
        } catch (const hv::InputError& e) {
          EXPECT_NE(std::string(e.what()).find(d + "/nothing.vertex"), std::string::npos);
          throw;
        }
      },
      hv::InputError);
}

TEST_F(StructureIo, CrlfLineEndingsAndTrailingComments) {
  const auto f = write("crlf.vertex", "2\r\n0 0.5 1 # first\r\n\t-1\t2\t3\r\n");
  const auto x = hv::read_vertex_file(f);
  ASSERT_EQ(x.size(), 2u);
  EXPECT_EQ(x[0], Vec3(0, 0.5, 1));
  EXPECT_EQ(x[1], Vec3(-1, 2, 3));
}

TEST_F(StructureIo, WritesReplaceAtomicallyWithoutLeftovers) {
  hv::write_target_file(path("t.target"), {{1, 2.0, 0.0}});
  hv::write_target_file(path("t.target"), {{3, 4.0, 0.0}, {5, 6.0, 0.0}});
  EXPECT_EQ(hv::read_target_file(path("t.target")).size(), 2u);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "t.target");
  }
  EXPECT_EQ(files, 1);
}

// ------------------------------------------------------------------------------ bad input

TEST_F(StructureIo, MissingFileNamesTheFile) {
  const std::string f = path("absent.vertex");
  try {
    hv::read_vertex_file(f);
    ADD_FAILURE() << "no error";
  } catch (const hv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
  EXPECT_THROW(hv::read_spring_file(path("absent.spring")), hv::InputError);
  EXPECT_THROW(hv::read_inst_file(path("absent.inst")), hv::InputError);
}

TEST_F(StructureIo, CountLargerThanLines) {
  const auto f = write("few.vertex", "3\n0 0 0\n1 1 1\n");
  expect_error_at([&] { hv::read_vertex_file(f); }, f, 1, "says 3 vertices but only 2 follow");
  const auto g = write("few.spring", "# header comment\n\n2\n0 1 1 1\n");
  expect_error_at([&] { hv::read_spring_file(g); }, g, 3, "says 2 springs but only 1 follow");
}

TEST_F(StructureIo, CountSmallerThanLines) {
  const auto f = write("many.vertex", "2\n0 0 0\n1 1 1\n\n# note\n2 2 2\n");
  expect_error_at([&] { hv::read_vertex_file(f); }, f, 6, "more vertices than the 2");
  const auto g = write("many.target", "1\n0 1\n1 1\n");
  expect_error_at([&] { hv::read_target_file(g); }, g, 3, "more target points");
}

TEST_F(StructureIo, HugeCountFailsCleanly) {
  const auto f = write("huge.vertex", "999999999999\n0 0 0\n");
  expect_error_at([&] { hv::read_vertex_file(f); }, f, 1, "says 999999999999 vertices but only 1");
  const auto g = write("huge.inst", "999999999999\nmeter_0\n");
  expect_error_at([&] { hv::read_inst_file(g); }, g, 1, "meter names but only 1 follow");
}

TEST_F(StructureIo, BadCountLine) {
  const auto f = write("c1.vertex", "3.5\n");
  expect_error_at([&] { hv::read_vertex_file(f); }, f, 1, "not an integer");
  const auto g = write("c2.vertex", "2 1\n0 0 0\n");
  expect_error_at([&] { hv::read_vertex_file(g); }, g, 1, "count line must hold one integer");
  const auto h = write("c3.vertex", "");
  expect_error_at([&] { hv::read_vertex_file(h); }, h, 1, "file ends early");
  const auto k = write("c4.spring", "-1\n");
  expect_error_at([&] { hv::read_spring_file(k); }, k, 1, "must be >= 0");
}

TEST_F(StructureIo, IndexOutOfRange) {
  const auto f = write("r.spring", "2\n0 1 1 1\n1 5 1 1\n");
  expect_error_at([&] { hv::read_spring_file(f, 5); }, f, 3,
                  "spring vertex j 5 out of range [0, 5)");
  EXPECT_NO_THROW(hv::read_spring_file(f, 6));
  EXPECT_NO_THROW(hv::read_spring_file(f));  // range unchecked without a vertex count
  const auto g = write("r2.spring", "1\n-1 1 1 1\n");
  expect_error_at([&] { hv::read_spring_file(g); }, g, 2, "out of range");
  const auto h = write("r.beam", "1\n0 1 9 1.0\n");
  expect_error_at([&] { hv::read_beam_file(h, 9); }, h, 2, "beam vertex next 9 out of range");
  const auto k = write("r.inst", "1\nmeter_0\n2\n0 0 0\n1 1 1\n");
  expect_error_at([&] { hv::read_inst_file(k, 10); }, k, 5, "meter index 1 out of range [0, 1)");
  const auto m = write("self.spring", "1\n3 3 1 1\n");
  expect_error_at([&] { hv::read_spring_file(m); }, m, 2, "to itself");
}

TEST_F(StructureIo, NonFiniteNumbersRejected) {
  const auto f = write("nan.vertex", "2\n0 0 0\n1 nan 1\n");
  expect_error_at([&] { hv::read_vertex_file(f); }, f, 3, "y: 'nan' is not finite");
  const auto g = write("inf.spring", "1\n0 1 inf 1\n");
  expect_error_at([&] { hv::read_spring_file(g); }, g, 2, "not finite");
  const auto h = write("nan.target", "1\n0 1 NaN\n");
  expect_error_at([&] { hv::read_target_file(h); }, h, 2, "not finite");
  const auto k = write("big.vertex", "1\n1e999 0 0\n");
  expect_error_at([&] { hv::read_vertex_file(k); }, k, 2, "x: '1e999' is not finite");
}

TEST_F(StructureIo, MalformedNumbersRejected) {
  const auto f = write("m.vertex", "2\n0 0 0\n1.0abc 1 1\n");
  expect_error_at([&] { hv::read_vertex_file(f); }, f, 3, "x: '1.0abc' is not a number");
  const auto g = write("m.spring", "1\n0 1.5 1 1\n");
  expect_error_at([&] { hv::read_spring_file(g); }, g, 2, "'1.5' is not an integer");
  const auto h = write("m2.spring", "1\n0 1 1 1 2 x7\n");
  expect_error_at([&] { hv::read_spring_file(h); }, h, 2, "'x7' is not a number");
  const auto k = write("m.inst", "1\nmeter_0\n1\n0 0 two\n");
  expect_error_at([&] { hv::read_inst_file(k); }, k, 4, "'two' is not an integer");
  // A leading '+' is a valid number (strtod accepts it too).
  const auto p = write("plus.vertex", "1\n+1.5 -2 3e-2\n");
  EXPECT_EQ(hv::read_vertex_file(p)[0], Vec3(1.5, -2, 0.03));
}

TEST_F(StructureIo, NegativeStiffnessOrRestRejected) {
  const auto f = write("neg.spring", "2\n0 1 1 1\n1 2 -3.5 1\n");
  expect_error_at([&] { hv::read_spring_file(f); }, f, 3, "kappa must be >= 0, got -3.5");
  const auto g = write("negrest.spring", "1\n0 1 1 -0.1\n");
  expect_error_at([&] { hv::read_spring_file(g); }, g, 2, "rest length must be >= 0");
  const auto h = write("neg.target", "1\n0 -1\n");
  expect_error_at([&] { hv::read_target_file(h); }, h, 2, "kappa must be >= 0");
  const auto k = write("negeta.target", "1\n0 1 -2\n");
  expect_error_at([&] { hv::read_target_file(k); }, k, 2, "eta must be >= 0");
}

TEST_F(StructureIo, WrongFieldCounts) {
  const auto f = write("w.vertex", "1\n0 0\n");
  expect_error_at([&] { hv::read_vertex_file(f); }, f, 2, "expected 3 numbers");
  const auto g = write("w.spring", "1\n0 1 1\n");
  expect_error_at([&] { hv::read_spring_file(g); }, g, 2, "found 3 fields");
  const auto h = write("w.beam", "1\n0 1 2 1.0 0.1 0.2\n");
  expect_error_at([&] { hv::read_beam_file(h); }, h, 2, "all three components");
  const auto k = write("w.target", "1\n0 1 2 3\n");
  expect_error_at([&] { hv::read_target_file(k); }, k, 2, "'idx kappa [eta]'");
  const auto m = write("w.inst", "1\nmeter 0\n0\n");
  expect_error_at([&] { hv::read_inst_file(m); }, m, 2, "one word");
  const auto n = write("w2.inst", "2\nmeter_0\n");
  expect_error_at([&] { hv::read_inst_file(n); }, n, 1, "says 2 meter names but only 1 follow");
  const auto q = write("w3.inst", "1\nmeter_0\n2\n0 0 0\n");
  expect_error_at([&] { hv::read_inst_file(q); }, q, 3, "says 2 meter points but only 1 follow");
  const auto r = write("w4.inst", "1\nmeter_0\n2\n0 0 0\n1 0 0\n");
  expect_error_at([&] { hv::read_inst_file(r); }, r, 5, "node 0 given twice");
}

TEST_F(StructureIo, WritersRejectWhatReadersWould) {
  EXPECT_THROW(hv::write_vertex_file(path("x.vertex"), {Vec3(0, std::nan(""), 0)}),
               std::invalid_argument);
  EXPECT_THROW(hv::write_spring_file(path("x.spring"), {{0, 1, -1.0, 1.0, 0, {}, ""}}),
               std::invalid_argument);
  hv::Instruments bad;
  bad.meter_names = {"two words"};
  EXPECT_THROW(hv::write_inst_file(path("x.inst"), bad), std::invalid_argument);
  for (const char* f : {"x.vertex", "x.spring", "x.inst"}) EXPECT_FALSE(fs::exists(path(f))) << f;
}

}  // namespace
