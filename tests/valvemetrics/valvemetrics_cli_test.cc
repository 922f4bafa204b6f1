// valvemetrics end to end on a synthetic run directory with known answers
// (synthetic_run.h), and its bad-input paths: one line naming the file (and key), exit 2,
// nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/units.h"
#include "tests/valvemetrics/synthetic_run.h"

namespace hv::metrics::testing {
namespace {
namespace fs = std::filesystem;

struct Result {
  int rc = -1;
  std::string err;
};

std::string binary() {
  const char* b = std::getenv("HV_BINARY_ROOT");
  return std::string(b ? b : ".") + "/tools/valvemetrics/valvemetrics";
}

Result run(const std::string& args, const std::string& tag) {
  std::string err = fs::temp_directory_path() / ("valvemetrics_cli_" + tag + ".err");
  int st = std::system((binary() + " " + args + " >/dev/null 2>" + err).c_str());
  Result r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

// Error lines on stderr (the log also goes to stderr; the error itself is one line).
int lines(const std::string& s) {
  int n = 0;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);)
    n += l.find("valvemetrics: error:") != std::string::npos;
  return n;
}

class ValvemetricsCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new SyntheticRun;
    run_->write((fs::temp_directory_path() / "valvemetrics_cli_run").string());
  }
  static void TearDownTestSuite() { delete run_; }
  static SyntheticRun* run_;
};
SyntheticRun* ValvemetricsCli::run_ = nullptr;

TEST_F(ValvemetricsCli, KnownAnswersOfTheSyntheticRun) {
  std::string out = run_->root + "/metrics.yaml";
  Result r = run(run_->run_dir + " -o " + out, "ok");
  ASSERT_EQ(r.rc, 0) << r.err;
  YAML::Node m = YAML::LoadFile(out);
  auto sys = m["systole"], dia = m["diastole"];
  // Orifice: the innermost layer's rim, a regular 24-gon of radius 0.5 cm.
  EXPECT_NEAR(sys["orifice_area_cm2"].as<double>(), SyntheticRun::rim_ngon_area(), 1e-9);
  EXPECT_NEAR(sys["frame_time_s"].as<double>(), 1.48, 1e-12);  // nearest to 1.484166
  // Gradient: frames 1.43 .. 1.53 (first after 1.42 to first after 1.52), mean time 1.48;
  // dp is linear in t, so the mean is dp(1.48). Peak over 0.81 .. 1.59 (1.60 dropped).
  EXPECT_EQ(sys["mean_gradient_frames"].as<int>(), 11);
  EXPECT_NEAR(sys["mean_gradient_window_s"][0].as<double>(), 1.43, 1e-12);
  EXPECT_NEAR(sys["mean_gradient_window_s"][1].as<double>(), 1.53, 1e-12);
  EXPECT_NEAR(sys["mean_gradient_mmHg"].as<double>(), SyntheticRun::gradient_mmHg(1.48), 1e-4);
  EXPECT_NEAR(sys["peak_gradient_mmHg"].as<double>(), SyntheticRun::gradient_mmHg(1.59), 1e-4);
  EXPECT_NEAR(sys["peak_gradient_time_s"].as<double>(), 1.59, 1e-12);
  EXPECT_NEAR(sys["stroke_volume_ml"].as<double>(), SyntheticRun::stroke_volume_ml(), 1e-6);
  // Morphology at 1.29 s: straight fibres.
  EXPECT_NEAR(dia["frame_time_s"].as<double>(), 1.29, 1e-12);
  const double gh = (SyntheticRun::kK - 1) * std::hypot(SyntheticRun::kDr, SyntheticRun::kDz);
  const double r_edge = SyntheticRun::kR - (SyntheticRun::kK - 1) * SyntheticRun::kDr;
  for (const char* leaf : {"leaflet_1", "leaflet_2"}) {
    auto l = dia[leaf];
    EXPECT_NEAR(l["geometric_height_cm"].as<double>(), gh, 1e-9);
    EXPECT_NEAR(l["effective_height_cm"].as<double>(), (SyntheticRun::kK - 1) * SyntheticRun::kDz,
                1e-9);
    EXPECT_NEAR(l["billow_cm"].as<double>(), -0.044, 1e-9);
    EXPECT_NEAR(l["free_edge_length_cm"].as<double>(), 12 * 2 * r_edge * std::sin(M_PI / 24), 1e-9);
    EXPECT_NEAR(l["f_over_d"].as<double>(), 12 * 2 * r_edge * std::sin(M_PI / 24) / 2.5, 1e-9);
  }
  EXPECT_EQ(m["run"]["grid_n"][2].as<int>(), 44);
}

TEST_F(ValvemetricsCli, StjOffsetMovesTheStjPlaneAlongItsNormal) {
  // p is linear along the axis: moving the STJ plane 0.3 cm downstream adds 0.3 cm of slope.
  std::string cfg = run_->root + "/offset.yaml";
  std::ofstream(cfg) << "gradient: {stj_offset_cm: 0.3}\n";
  std::string out = run_->root + "/offset_metrics.yaml";
  Result r = run(run_->run_dir + " --config " + cfg + " -o " + out, "offset");
  ASSERT_EQ(r.rc, 0) << r.err;
  YAML::Node m = YAML::LoadFile(out);
  const double t = 1.48;
  const double expect = (SyntheticRun::kSlope0 + SyntheticRun::kSlope1 * t) *
                        (SyntheticRun::kSlvot - SyntheticRun::kSstj - 0.3) /
                        hv::units::kDynPerCm2PerMmHg;
  EXPECT_NEAR(m["systole"]["mean_gradient_mmHg"].as<double>(), expect, 1e-4);
  EXPECT_GT(std::abs(expect - SyntheticRun::gradient_mmHg(t)), 0.1);  // the offset matters
}

TEST_F(ValvemetricsCli, ReportDrawsTheValveAtTheMetricFrames) {
  // metrics.yaml in the run folder, then the report: valve_<case>.png from the systole and
  // diastole frames and run_info.yaml's annulus frame, flow_<case>.png from the fields frame
  // nearest to the systole frame.
  const char* py = std::getenv("HV_PYTHON");
  const char* src = std::getenv("HV_SOURCE_ROOT");
  ASSERT_NE(py, nullptr);
  ASSERT_NE(src, nullptr);
  Result r = run(run_->run_dir + " -o " + run_->run_dir + "/metrics.yaml", "report");
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string out = run_->root + "/report";
  const std::string cmd = std::string(py) + " " + src + "/tools/report/make_report.py " +
                          run_->run_dir + " --labels synth -o " + out + " > " + run_->root +
                          "/report.log 2>&1";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  std::ifstream png(out + "/valve_synth.png", std::ios::binary);
  std::string head(4, '\0');
  png.read(head.data(), 4);
  EXPECT_EQ(head.substr(1, 3), "PNG");
  std::ifstream md(out + "/report.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("valve_synth.png"), std::string::npos);
  // The mid-systole flow slices and the closed valve from above (flow_<case>.png).
  std::ifstream flow(out + "/flow_synth.png", std::ios::binary);
  std::string fh(4, '\0');
  flow.read(fh.data(), 4);
  EXPECT_EQ(fh.substr(1, 3), "PNG");
  EXPECT_NE(ss.str().find("flow_synth.png"), std::string::npos);
  fs::remove(run_->run_dir + "/metrics.yaml");
}

TEST_F(ValvemetricsCli, TimeBaseCycleScalesTheWindows) {
  // The same run read as a 1.6 s cycle with windows given for 0.8 s: every time doubles, so the
  // mid-systolic window (2.84, 3.04] lies past the run's end: too short, exit 2.
  std::string cfg = run_->root + "/cycle.yaml";
  std::ofstream(cfg) << "time_base: cycle\nreference_cycle_s: 0.4\n";
  std::string out = run_->root + "/cycle_metrics.yaml";
  Result r = run(run_->run_dir + " --config " + cfg + " -o " + out, "cycle");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("too short"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ValvemetricsCli, TimeBaseCycleMovesEveryWindow) {
  // Windows given for a 0.8/0.7 s cycle, run cycle 0.8 s: every time x 0.7. Mean window
  // (0.994, 1.064] -> frames 1.00 .. 1.07 (8 frames, mean time 1.035 s); frames nearest
  // 1.0389 s and 0.9016 s. The end-of-ejection scan is not bounded by the cycle window (the
  // reference takes the run's LAST +/- crossing after the search start), so with the series
  // unscaled it still finds the ejection ending at 1.58 s; SV is integrated from 0.876 s.
  std::string cfg = run_->root + "/cycle07.yaml";
  std::ofstream(cfg) << "time_base: cycle\nreference_cycle_s: 1.142857142857143\n"
                        "flow: {no_crossing: window_end}\n";
  std::string out = run_->root + "/cycle07_metrics.yaml";
  Result r = run(run_->run_dir + " --config " + cfg + " -o " + out, "cycle07");
  ASSERT_EQ(r.rc, 0) << r.err;
  YAML::Node m = YAML::LoadFile(out);
  EXPECT_NEAR(m["run"]["time_scale"].as<double>(), 0.7, 1e-12);
  EXPECT_EQ(m["systole"]["mean_gradient_frames"].as<int>(), 8);
  EXPECT_NEAR(m["systole"]["mean_gradient_mmHg"].as<double>(), SyntheticRun::gradient_mmHg(1.035),
              1e-4);
  EXPECT_NEAR(m["systole"]["frame_time_s"].as<double>(), 1.04, 1e-12);
  EXPECT_NEAR(m["diastole"]["frame_time_s"].as<double>(), 0.90, 1e-12);
  EXPECT_TRUE(m["systole"]["ejection_end_found"].as<bool>());
  EXPECT_NEAR(m["systole"]["stroke_window_s"][0].as<double>(), 0.876, 1e-9);
  EXPECT_NEAR(m["systole"]["stroke_window_s"][1].as<double>(), 1.580, 1e-9);
  EXPECT_NEAR(m["systole"]["stroke_volume_ml"].as<double>(), SyntheticRun::stroke_volume_ml(),
              1e-6);
}

TEST_F(ValvemetricsCli, BadYamlKeyNamesFileLineAndKey) {
  std::string cfg = run_->root + "/bad.yaml";
  std::ofstream(cfg) << "gradient:\n  mean_window_s: [1.42, 1.52]\n  mean_windw: 3\n";
  std::string out = run_->root + "/bad_metrics.yaml";
  Result r = run(run_->run_dir + " --config " + cfg + " -o " + out, "badkey");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find(cfg + ":3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mean_windw"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ValvemetricsCli, BadWindowValueIsRejected) {
  std::string cfg = run_->root + "/badwin.yaml";
  std::ofstream(cfg) << "gradient:\n  mean_window_s: [1.52, 1.42]\n";
  Result r = run(run_->run_dir + " --config " + cfg + " -o " + run_->root + "/x.yaml", "badwin");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find(cfg + ":2:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(run_->root + "/x.yaml"));
}

TEST(ValvemetricsCliInputs, MissingFrameFile) {
  SyntheticRun s;
  s.write((fs::temp_directory_path() / "valvemetrics_cli_missing").string());
  const std::string gone = s.run_dir + "/fields/fields_000150.vti";  // t = 1.50, in the window
  ASSERT_TRUE(fs::exists(gone));
  fs::remove(gone);
  Result r = run(s.run_dir, "missing");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find(gone), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(s.run_dir + "/metrics.yaml"));
}

TEST(ValvemetricsCliInputs, RunTooShortForTheWindow) {
  SyntheticRun s;
  s.write((fs::temp_directory_path() / "valvemetrics_cli_short").string(), 1.45);
  Result r = run(s.run_dir, "short");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("too short"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(s.run_dir), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(s.run_dir + "/metrics.yaml"));
}

TEST(ValvemetricsCliInputs, MissingRunInfoAndBadFlag) {
  SyntheticRun s;
  s.write((fs::temp_directory_path() / "valvemetrics_cli_noinfo").string(), 0.05);
  fs::remove(s.run_dir + "/run_info.yaml");
  Result r = run(s.run_dir, "noinfo");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("run_info.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(s.run_dir + "/metrics.yaml"));
  Result f = run(s.run_dir + " --no-such-flag", "flag");
  EXPECT_EQ(f.rc, 2) << f.err;
  EXPECT_EQ(lines(f.err), 1) << f.err;
}

TEST(ValvemetricsCliInputs, DefaultConfigFileEqualsTheBuiltInDefaults) {
  // params/metrics/default.yaml spells out the reference values; it must resolve to the same
  // configuration as no file at all.
  const char* src = std::getenv("HV_SOURCE_ROOT");
  ASSERT_NE(src, nullptr);
  std::string a = fs::temp_directory_path() / "valvemetrics_cfg_a.txt";
  std::string b = fs::temp_directory_path() / "valvemetrics_cfg_b.txt";
  int s1 = std::system((binary() + " x --print-config > " + a).c_str());
  int s2 = std::system((binary() + " x --print-config --config " + std::string(src) +
                        "/params/metrics/default.yaml > " + b)
                           .c_str());
  ASSERT_EQ(s1, 0);
  ASSERT_EQ(s2, 0);
  YAML::Node na = YAML::LoadFile(a), nb = YAML::LoadFile(b);
  EXPECT_EQ(YAML::Dump(na), YAML::Dump(nb));
}

}  // namespace
}  // namespace hv::metrics::testing
