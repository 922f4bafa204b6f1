// A tiny aortic case for the end-to-end tests: the straight vessel (aortagen) in a
// 16 x 16 x 32 box at h = 4 mm, no valve, dt = 1e-4 s; the run file is written to a temp
// folder and fsirun is run as a process (exit codes and files are what is tested).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace hv_case_test {

namespace fs = std::filesystem;

inline std::string env(const char* k) {
  const char* v = std::getenv(k);
  return v ? v : "";
}
inline std::string fsirun_exe() { return env("HV_BINARY_ROOT") + "/fsirun/fsirun"; }
inline std::string source_root() { return env("HV_SOURCE_ROOT"); }

inline std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Exit status of a shell command (-1 if it did not exit normally).
inline int run(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Makes the vessel once per test binary (in dir/vessel) and returns the run file's path.
inline std::string write_case(const std::string& dir, long steps, long checkpoint_every,
                              double cfl_max = 0.5, const std::string& extra = "") {
  fs::create_directories(dir);
  const std::string vdir = dir + "/vessel";
  if (!fs::exists(vdir + "/vessel.yaml")) {
    const std::string cmd = env("HV_BINARY_ROOT") + "/tools/aortagen/aortagen " + source_root() +
                            "/params/vessels/idealized_straight.yaml -o " + vdir + " > " + dir +
                            "/aortagen.log 2>&1";
    EXPECT_EQ(run(cmd), 0) << cmd;
  }
  std::ostringstream y;
  y << "box: {lo_cm: [0, 0, 0], cells: [16, 16, 32], h_cm: 0.4}\n"
       "faces:\n"
       "  x_lo: {kind: traction, pressure_mmHg: 0}\n"
       "  x_hi: {kind: velocity, normal_velocity_cm_per_s: 0}\n"
       "  y_lo: {kind: traction, pressure_mmHg: 0}\n"
       "  y_hi: {kind: velocity, normal_velocity_cm_per_s: 0}\n"
       "  z_lo: {kind: mixed, openings: [{name: inlet, pressure_mmHg: 0, ring_file: "
       "vessel/aorta_inlet.vertex}]}\n"
       "  z_hi: {kind: mixed, openings: [{name: outlet, pressure_mmHg: 0, ring_file: "
       "vessel/aorta_outlet.vertex}]}\n"
       "fluid: {rho_g_per_cm3: 1.0, mu_poise: 0.04, convection: upwind_biased3}\n"
       "time: {dt_s: 1.0e-4, steps: "
    << steps
    << ", output_every_steps: 100}\n"
       "checkpoint: {interval_steps: "
    << checkpoint_every
    << ", keep: 3}\n"
       "guards: {cfl_max: "
    << cfl_max
    << "}\n"
       "circulation: {cycle_s: 0.8, series_interval_steps: 1}\n"
       "vessel: {manifest: vessel/vessel.yaml, mask: flood_fill}\n"
    << extra;
  const std::string path = dir + "/run.yaml";
  std::ofstream(path) << y.str();
  return path;
}

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

// The demo setup of the pipeline (params/fsi/demo.yaml, the straight vessel, a paper valve at
// N = 96) in `dir`: aortagen and valvegen run there, the run file's paths pointed at them and
// the end time set. Returns the run file's path.
inline std::string write_demo_case(const std::string& dir, const std::string& valve_case,
                                   double end_time_s) {
  const std::string bin = env("HV_BINARY_ROOT"), src = source_root();
  fs::create_directories(dir);
  const std::string a = bin + "/tools/aortagen/aortagen " + src +
                        "/params/vessels/idealized_straight.yaml -o " + dir + "/vessel > " + dir +
                        "/aortagen.log 2>&1";
  EXPECT_EQ(run(a), 0) << slurp(dir + "/aortagen.log");
  const std::string v = bin + "/valvegen/valvegen " + src + "/params/valves/" + valve_case +
                        ".yaml --N 96 -o " + dir + "/valve > " + dir + "/valvegen.log 2>&1";
  EXPECT_EQ(run(v), 0) << slurp(dir + "/valvegen.log");
  std::string y = slurp(src + "/params/fsi/demo.yaml");
  y = replace_all(y, "../../out/vessels/idealized_straight", "vessel");
  y = replace_all(y, "../../out/valves/bicuspid_1.57d_N96", "valve");
  y = std::regex_replace(y, std::regex("end_time_s: [0-9.]+"),
                         "end_time_s: " + std::to_string(end_time_s));
  const std::string yaml = dir + "/run.yaml";
  std::ofstream(yaml) << y;
  return yaml;
}

// series.csv as rows of numbers (the header skipped).
inline std::vector<std::vector<double>> read_series(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) v.push_back(std::stod(c));
    rows.push_back(std::move(v));
  }
  return rows;
}

// Mean Q_valve (column 6) and mean P_Ao - P_LV (columns 2, 1) over rows with t in (a, b].
struct DiastolicFlow {
  double q_valve_ml_per_s = 0, dp_mmHg = 0;
  long rows = 0;
};
inline DiastolicFlow diastolic_flow(const std::vector<std::vector<double>>& rows, double a,
                                    double b) {
  DiastolicFlow d;
  for (const auto& v : rows)
    if (v.size() >= 7 && v[0] > a && v[0] <= b) {
      d.q_valve_ml_per_s += v[6];
      d.dp_mmHg += v[2] - v[1];
      ++d.rows;
    }
  if (d.rows) d.q_valve_ml_per_s /= double(d.rows), d.dp_mmHg /= double(d.rows);
  return d;
}

inline std::string temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("hv_fsirun_case_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace hv_case_test
