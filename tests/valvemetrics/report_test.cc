// tools/report/make_report.py on a synthetic metrics set: three cases whose metrics.yaml is
// written by valvemetrics' own writer (so the format the script parses is the real one) plus a
// series.csv each. The report must hold the tables with one row per case and the values, the
// CSV files, and the PNG plots (the trends against F/d and the systolic waveforms of all cases).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/valvemetrics/metrics_config.h"
#include "tools/valvemetrics/metrics_yaml.h"

namespace hv::metrics {
namespace {
namespace fs = std::filesystem;

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunMetrics synthetic(int i) {
  RunMetrics r;
  r.run_dir = "synthetic";
  r.info.grid_n = {96, 48, 128};
  r.info.h_cm = 0.1;
  r.info.dt_s = 2e-5;
  r.info.cycle_s = 0.8;
  r.info.cycles = 2;
  r.info.output_interval_steps = 83;
  r.valve_name = "valve";
  r.N = 192, r.j_max = 192, r.k_max = 33, r.layers = 3, r.n_leaflets = 2;
  r.annulus_diameter_cm = 2.5;
  r.orifice_area_cm2 = 1.5 + 0.25 * i;
  r.mean_gradient_mmHg = 20.0 - 3.0 * i;
  r.peak_gradient_mmHg = 40.0 - 5.0 * i;
  r.flow.stroke_volume_ml = 70.0 + i;
  r.flow.regurgitant_volume_ml = 2.0 + 0.5 * i;
  r.regurgitation.closing_volume_ml = 3.0 + 0.5 * i;
  r.regurgitation.leakage_volume_ml = 0.3 + 0.1 * i;
  r.regurgitation.peak_backflow_ml_per_s = -150.0 - i;
  r.flow.systole_start_time_s = 1.251;
  r.flow.systole_end_time_s = 1.58;
  r.systole_frame_time_s = 1.484166;
  r.diastole_frame_time_s = 1.28805;
  r.mean_window_first_s = 1.421, r.mean_window_last_s = 1.521;
  r.mean_window_frames = 61;
  for (int c = 0; c < 2; ++c) {
    LeafletMorphology m;
    m.geometric_height_cm = 1.7 + 0.01 * c;
    m.gh_over_r = m.geometric_height_cm / 1.25;
    m.billow_cm = -0.1 - 0.1 * i;
    m.effective_height_cm = 0.9 + 0.05 * i;
    m.effective_height_min_cm = m.effective_height_cm - m.billow_cm;
    m.eh_over_gh = m.effective_height_cm / m.geometric_height_cm;
    m.ehmin_over_gh = m.effective_height_min_cm / m.geometric_height_cm;
    m.free_edge_length_cm = 2.75 + 0.5 * i;
    m.f_over_d = m.free_edge_length_cm / 2.5;
    r.leaflets.push_back(m);
  }
  return r;
}

TEST(Report, WritesBothTablesCsvAndPlots) {
  const char* py = std::getenv("HV_PYTHON");
  const char* src = std::getenv("HV_SOURCE_ROOT");
  ASSERT_NE(py, nullptr);
  ASSERT_NE(src, nullptr);
  fs::path root = fs::temp_directory_path() / "valvemetrics_report";
  fs::remove_all(root);
  std::string runs;
  const char* names[] = {"case_1.1d-coarse", "case_1.3d-coarse", "case_1.5d-coarse"};
  MetricsConfig cfg = default_metrics_config();
  for (int i = 0; i < 3; ++i) {
    fs::path d = root / names[i];
    fs::create_directories(d);
    write_metrics_yaml((d / "metrics.yaml").string(), synthetic(i), cfg);
    std::ofstream s(d / "series.csv");
    s << "t_s,P_LV_mmHg,P_Ao_mmHg,P_Wk_mmHg,Q_inlet_ml_per_s,Q_outlet_ml_per_s,Q_valve_ml_per_s\n";
    for (int k = 1; k <= 160; ++k) {
      double t = 0.01 * k, ph = 2 * M_PI * t / 0.8;
      s << t << "," << 60 + 60 * std::sin(ph) << "," << 90 + 10 * std::cos(ph) << ",88,"
        << 300 * std::max(0.0, std::sin(ph)) << "," << 300 * std::max(0.0, std::sin(ph)) - 5
        << ",0\n";
    }
    runs += " " + d.string();
  }
  fs::path out = root / "report";
  std::string cmd = std::string(py) + " " + src + "/tools/report/make_report.py" + runs + " -o " +
                    out.string() + " > " + (root / "log.txt").string() + " 2>&1";
  int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << slurp((root / "log.txt").string());

  std::string md = slurp((out / "report.md").string());
  EXPECT_NE(md.find("## Systole"), std::string::npos);
  EXPECT_NE(md.find("## Diastole, leaflet 1"), std::string::npos);
  EXPECT_NE(md.find("## Run settings"), std::string::npos);
  // Case 1.3d: area 1.75, mean gradient 17.00, SV 71.00; F/d = 3.25/2.5 = 1.30, billow -0.20.
  EXPECT_NE(md.find("| case_1.3d-coarse | 1.75 | 17.00 | 35.00 | 71.00 | 2.50 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| case_1.3d-coarse | 1.70 | 1.36 | -0.20 | 0.95 | 1.15 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("96x48x128"), std::string::npos);
  EXPECT_NE(md.find("2e-05"), std::string::npos);

  std::string csv = slurp((out / "report.csv").string());
  int rows = 0;
  for (char c : csv) rows += c == '\n';
  EXPECT_EQ(rows, 4);  // header + 3 cases
  EXPECT_NE(csv.find("orifice_area_cm2"), std::string::npos);
  EXPECT_NE(csv.find("leaflet1_f_over_d"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "systole.csv"));
  EXPECT_TRUE(fs::exists(out / "diastole.csv"));
  // The regurgitation table (case 1.3d: closing 3.50 ml = 4.9 % of 71 ml, leakage 0.40 ml).
  EXPECT_NE(md.find("## Regurgitation"), std::string::npos);
  EXPECT_NE(md.find("| case_1.3d-coarse | 3.50 | 4.9 | 0.40 | 0.6 | -151.0 |"), std::string::npos)
      << md;
  EXPECT_NE(csv.find("closing_volume_ml"), std::string::npos);
  // The paper's conclusions, checked against these cases (gradients 20, 17, 14 mmHg; billow
  // 0.1, 0.2, 0.3 cm below the annulus; leakage 0.4-0.7 % of the forward volume).
  EXPECT_NE(md.find("| Stenosis (mean gradient > 12 mmHg) at free-edge lengths of 1.3d or less | "
                    "reproduced | mean gradient (mmHg): 1.1d 20.0, 1.3d 17.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("at 1.57d and longer | not tested | no case of 1.57d or longer |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| Billow grows with the free-edge length | reproduced | billow below the annulus "
              "(cm, mean of the leaflets): 1.1d 0.10, 1.3d 0.20, 1.5d 0.30 |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("of the forward volume) | reproduced | leakage: case_1.1d-coarse 0.30 ml"),
            std::string::npos)
      << md;
  for (std::string png :
       {"trends_vs_Fd.png", "systolic_waveforms.png", "waveforms_case_1.1d-coarse.png"}) {
    std::string b = slurp((out / png).string());
    ASSERT_GT(b.size(), 1000u) << png;
    EXPECT_EQ(b.substr(1, 3), "PNG") << png;
  }
}

// A result that disagrees with the paper is said so: 1.57d at 8.0 mmHg is not "below 8".
TEST(Report, ConclusionsSayWhereTheRunsDisagree) {
  const char* py = std::getenv("HV_PYTHON");
  const char* src = std::getenv("HV_SOURCE_ROOT");
  ASSERT_NE(py, nullptr);
  ASSERT_NE(src, nullptr);
  fs::path root = fs::temp_directory_path() / "valvemetrics_report_conclusions";
  fs::remove_all(root);
  std::string runs;
  MetricsConfig cfg = default_metrics_config();
  const std::pair<const char*, int> cases[] = {{"case_1.57d-coarse", 4}, {"case_1.8d-coarse", 5}};
  for (const auto& [name, i] : cases) {
    fs::create_directories(root / name);
    write_metrics_yaml((root / name / "metrics.yaml").string(), synthetic(i), cfg);
    runs += " " + (root / name).string();
  }
  const fs::path out = root / "report";
  std::string cmd = std::string(py) + " " + src + "/tools/report/make_report.py" + runs + " -o " +
                    out.string() + " > " + (root / "log.txt").string() + " 2>&1";
  int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << slurp((root / "log.txt").string());
  const std::string md = slurp((out / "report.md").string());
  EXPECT_NE(md.find("at 1.57d and longer | not reproduced | mean gradient (mmHg): 1.57d 8.0, "
                    "1.8d 5.0; spread 3.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("or less | not tested | no case of 1.3d or less |"), std::string::npos) << md;
  fs::remove_all(root);
}

TEST(Report, MissingMetricsIsAnError) {
  const char* py = std::getenv("HV_PYTHON");
  const char* src = std::getenv("HV_SOURCE_ROOT");
  ASSERT_NE(py, nullptr);
  fs::path root = fs::temp_directory_path() / "valvemetrics_report_missing";
  fs::remove_all(root);
  fs::create_directories(root / "run");
  std::string cmd = std::string(py) + " " + src + "/tools/report/make_report.py " +
                    (root / "run").string() + " -o " + (root / "report").string() +
                    " > /dev/null 2>&1";
  int st = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 2);
  EXPECT_FALSE(fs::exists(root / "report" / "report.md"));
}

}  // namespace
}  // namespace hv::metrics
