// valve.yaml: exact round trip, normalisation, and located errors for bad manifests.
#include "common/manifest.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>

#include "common/errors.h"

namespace {

namespace fs = std::filesystem;

// A manifest laid out like valvegen's N = 384 case (valvegen-spec.md §2: j_max = N,
// k_max = N/6 + 1, three layers), with awkward doubles to prove the round trip is exact.
hv::ValveManifest sample() {
  hv::ValveManifest m;
  m.name = "aortic_no_partition_384";
  m.scaffold_name = "aortic_no_partition_384_scaffold";
  m.N = 384;
  m.n_leaflets = 2;
  m.j_max = 384;
  m.k_max = 65;
  m.layers = 3;
  m.layer_offset = {0, 24960, 49920};
  m.ring_offset = 74880;
  m.ring_count = 384;
  m.n_vertices = 75264;
  m.thickness_cm = 0.044;
  m.frame.centre = {0.1 + 0.2, -1.0 / 3.0, 1e-300};
  m.frame.normal = Eigen::Vector3d(0.1, -0.2, 0.9).normalized();
  m.frame.reference = Eigen::Vector3d(1.0, 0.0, -0.1 / 0.9 * 0.1).normalized();
  m.annulus_diameter_cm = 2.5;
  m.b_circ = 57.6;
  m.b_rad = 22.0 / 7.0;
  m.summary = {{"free_edge_rest_length_cm", 3.9262},
               {"radial_rest_height_cm", 1.2345678901234567},
               {"solver_residual", 3.0e-13},
               {"negative", -0.5}};
  m.provenance = {{"parameter_file", "params/valves/1.57d.yaml"},
                  {"parameter_sha256", "0123456789"},  // digits only: must stay a string
                  {"version", "0.1.0"},
                  {"note", "key: value # not a comment"}};
  return m;
}

class Manifest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("hv_manifest_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  static std::string slurp(const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  // The sample written, then one line replaced (by exact match) or appended.
  std::string variant(const std::string& from, const std::string& to) {
    const std::string f = path("valve.yaml");
    hv::write_manifest(f, sample());
    std::string t = slurp(f);
    if (from.empty()) {
      t += to;
    } else {
      const auto p = t.find(from);
      EXPECT_NE(p, std::string::npos) << "no '" << from << "' in\n" << t;
      if (p != std::string::npos) t.replace(p, from.size(), to);
    }
    const std::string g = path("bad.yaml");
    std::ofstream(g) << t;
    return g;
  }
  // Line (1-based) of the first occurrence of `needle` in file f.
  static int line_of(const std::string& f, const std::string& needle) {
    std::istringstream s(slurp(f));
    std::string l;
    for (int n = 1; std::getline(s, l); ++n)
      if (l.find(needle) != std::string::npos) return n;
    return -1;
  }
  fs::path dir_;
};

// InputError "<file>:<line>:<col>: ..." containing `what`.
void expect_located(const std::function<void()>& call, const std::string& file, int line,
                    const std::string& what) {
  try {
    call();
    ADD_FAILURE() << "no InputError (expected " << what << ")";
  } catch (const hv::InputError& e) {
    const std::string msg = e.what();
    const std::string prefix = file + ":" + std::to_string(line) + ":";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg << "\nexpected prefix " << prefix;
    EXPECT_TRUE(std::regex_search(msg, std::regex("^[^:]+:[0-9]+:[0-9]+: "))) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg << "\nexpected " << what;
  }
}

TEST_F(Manifest, RoundTripIsExact) {
  const auto m = sample();
  hv::write_manifest(path("valve.yaml"), m);
  const auto r = hv::read_manifest(path("valve.yaml"));
  EXPECT_EQ(r.format_version, 1);
  EXPECT_EQ(r.name, m.name);
  EXPECT_EQ(r.scaffold_name, m.scaffold_name);
  EXPECT_EQ(r.units, "cm");
  EXPECT_EQ(r.N, m.N);
  EXPECT_EQ(r.n_leaflets, m.n_leaflets);
  EXPECT_EQ(r.j_max, m.j_max);
  EXPECT_EQ(r.k_max, m.k_max);
  EXPECT_EQ(r.layers, m.layers);
  EXPECT_EQ(r.layer_offset, m.layer_offset);
  EXPECT_EQ(r.ring_offset, m.ring_offset);
  EXPECT_EQ(r.ring_count, m.ring_count);
  EXPECT_EQ(r.n_vertices, m.n_vertices);
  EXPECT_EQ(r.thickness_cm, m.thickness_cm);
  EXPECT_EQ(r.frame.centre, m.frame.centre);  // bit-exact, incl. 1e-300 and 0.1 + 0.2
  // Stored unit vectors are re-normalised on reading: equal to within an ulp or two.
  EXPECT_LT((r.frame.normal - m.frame.normal).norm(), 4e-16);
  EXPECT_LT((r.frame.reference - m.frame.reference).norm(), 4e-16);
  EXPECT_EQ(r.annulus_diameter_cm, m.annulus_diameter_cm);
  EXPECT_EQ(r.b_circ, m.b_circ);
  EXPECT_EQ(r.b_rad, m.b_rad);
  EXPECT_EQ(r.summary, m.summary);
  EXPECT_EQ(r.provenance, m.provenance);
  // The index map of the header comment.
  EXPECT_EQ(r.vertex(2, 5, 3), 49920 + 3 * 384 + 5);
  EXPECT_EQ(r.n_each(), 192);
}

TEST_F(Manifest, WrittenTextIsReadableYaml) {
  hv::write_manifest(path("valve.yaml"), sample());
  const std::string t = slurp(path("valve.yaml"));
  EXPECT_NE(t.find("layer_offset: [0, 24960, 49920]"), std::string::npos) << t;
  EXPECT_NE(t.find("thickness_cm: 0.044\n"), std::string::npos) << t;  // shortest exact form
  EXPECT_NE(t.find("b_circ: 57.6\n"), std::string::npos) << t;
  EXPECT_NE(t.find("parameter_sha256: \"0123456789\""), std::string::npos) << t;
  EXPECT_FALSE(fs::exists(path("valve.yaml.tmp." + std::to_string(::getpid()))));
}

TEST_F(Manifest, ReadNormalisesFrameAndDefaultsScaffoldName) {
  const std::string f = path("hand.yaml");
  std::ofstream(f) << "format_version: 1\nname: v\nunits: cm\nN: 4\nn_leaflets: 2\nj_max: 4\n"
                      "k_max: 2\nlayers: 1\nlayer_offset: [0]\nring_offset: 8\nring_count: 4\n"
                      "n_vertices: 12\nthickness_cm: 0.05\n"
                      "annulus_frame:\n  centre: [0, 0, 1]\n  normal: [0, 0, 2.5]\n"
                      "  reference: [3, 4, 0]\nannulus_diameter_cm: 2\n"
                      "law: {b_circ: 1, b_rad: 2}\n";
  const auto m = hv::read_manifest(f);
  EXPECT_EQ(m.scaffold_name, "v_scaffold");
  EXPECT_EQ(m.frame.normal, Eigen::Vector3d(0, 0, 1));
  EXPECT_LT((m.frame.reference - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 1e-16);
  EXPECT_TRUE(m.summary.empty());
  EXPECT_TRUE(m.provenance.empty());
}

TEST_F(Manifest, EmptyScaffoldNameWrittenAsDefault) {
  hv::ValveManifest m = sample();
  m.scaffold_name.clear();
  hv::write_manifest(path("valve.yaml"), m);
  EXPECT_EQ(hv::read_manifest(path("valve.yaml")).scaffold_name, m.name + "_scaffold");
}

TEST_F(Manifest, MissingAndMalformedFiles) {
  try {
    hv::read_manifest(path("none.yaml"));
    ADD_FAILURE() << "no error";
  } catch (const hv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path("none.yaml")), std::string::npos) << e.what();
  }
  const std::string f = path("broken.yaml");
  std::ofstream(f) << "name: v\nN: [1, 2\n";
  EXPECT_THROW(hv::read_manifest(f), hv::InputError);
}

TEST_F(Manifest, UnknownKeyIsLocated) {
  const auto f = variant("", "tickness_cm: 0.05\n");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "tickness_cm"),
                 "tickness_cm: unknown key");
}

TEST_F(Manifest, LayerOffsetMustHaveLayersEntries) {
  const auto f = variant("layer_offset: [0, 24960, 49920]", "layer_offset: [0, 24960]");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "layer_offset:"),
                 "layer_offset: has 2 entries");
}

TEST_F(Manifest, NonPositiveSizesRejected) {
  auto f = variant("\nN: 384", "\nN: 0");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "N: 0"),
                 "N: value 0 is out of range");
  f = variant("k_max: 65", "k_max: -1");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "k_max:"), "k_max");
  f = variant("j_max: 384", "j_max: 12.5");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "j_max:"), "not an integer");
}

TEST_F(Manifest, FrameVectorsMustBeUsable) {
  auto f = variant("normal: [", "normal: [0, 0, 0]\n  old_normal: [");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "normal: [0, 0, 0]"),
                 "annulus_frame.normal: has zero length");
  f = variant("centre: [", "centre: [0, nan, 1]\n  old_centre: [");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "centre"), "centre");
  hv::ValveManifest m = sample();
  m.frame.reference = -3.0 * m.frame.normal;
  EXPECT_THROW(hv::write_manifest(path("p.yaml"), m), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path("p.yaml")));
}

TEST_F(Manifest, ReferenceParallelToNormalRejected) {
  const std::string f = path("par.yaml");
  std::ofstream(f) << "format_version: 1\nname: v\nN: 4\nn_leaflets: 2\nj_max: 4\nk_max: 2\n"
                      "layers: 1\nlayer_offset: [0]\nring_offset: 8\nring_count: 4\n"
                      "n_vertices: 12\nthickness_cm: 0.05\n"
                      "annulus_frame:\n  centre: [0, 0, 1]\n  normal: [0, 0, 1]\n"
                      "  reference: [0, 0, -2]\nannulus_diameter_cm: 2\n"
                      "law: {b_circ: 1, b_rad: 2}\n";
  expect_located([&] { hv::read_manifest(f); }, f, 16, "reference: is parallel to the normal");
}

TEST_F(Manifest, SummaryValuesMustBeNumbers) {
  const auto f = variant("negative: -0.5", "negative: lots");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "negative: lots"),
                 "summary.negative: 'lots' is not a number");
}

TEST_F(Manifest, IndexMapMustFitTheVertexCount) {
  auto f = variant("n_vertices: 75264", "n_vertices: 74000");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "layer_offset:"),
                 "layer 2 block [49920, 74880) does not fit in n_vertices = 74000");
  f = variant("ring_count: 384", "ring_count: 385");
  expect_located([&] { hv::read_manifest(f); }, f, line_of(f, "ring_count"),
                 "meter ring [74880, 75265)");
  f = variant("format_version: 1", "format_version: 2");
  expect_located([&] { hv::read_manifest(f); }, f, 2, "format_version");
}

TEST_F(Manifest, WriterRejectsInconsistentManifestAndWritesNothing) {
  hv::ValveManifest m = sample();
  m.layer_offset.pop_back();
  EXPECT_THROW(hv::write_manifest(path("w.yaml"), m), std::invalid_argument);
  m = sample();
  m.summary["bad"] = std::nan("");
  EXPECT_THROW(hv::write_manifest(path("w.yaml"), m), std::invalid_argument);
  m = sample();
  m.j_max = 383;  // not a multiple of n_leaflets
  EXPECT_THROW(hv::write_manifest(path("w.yaml"), m), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path("w.yaml")));
}

}  // namespace
