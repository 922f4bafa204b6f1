// A tiny aortic case for the end-to-end tests: the straight vessel (aortagen) in a
// 16 x 16 x 32 box at h = 4 mm, no valve, dt = 1e-4 s; the run file is written to a temp
// folder and fsirun is run as a process (exit codes and files are what is tested).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
inline std::string write_case(const std::string& dir, long steps, long checkpoint_every, double cfl_max = 0.5,
                              const std::string& extra = "") {
  fs::create_directories(dir);
  const std::string vdir = dir + "/vessel";
  if (!fs::exists(vdir + "/vessel.yaml")) {
    const std::string cmd = env("HV_BINARY_ROOT") + "/tools/aortagen/aortagen " + source_root() +
                            "/params/vessels/idealized_straight.yaml -o " + vdir + " > " + dir + "/aortagen.log 2>&1";
    EXPECT_EQ(run(cmd), 0) << cmd;
  }
  std::ostringstream y;
  y << "box: {lo_cm: [0, 0, 0], cells: [16, 16, 32], h_cm: 0.4}\n"
       "faces:\n"
       "  x_lo: {kind: traction, pressure_mmHg: 0}\n"
       "  x_hi: {kind: velocity, normal_velocity_cm_per_s: 0}\n"
       "  y_lo: {kind: traction, pressure_mmHg: 0}\n"
       "  y_hi: {kind: velocity, normal_velocity_cm_per_s: 0}\n"
       "  z_lo: {kind: mixed, openings: [{name: inlet, pressure_mmHg: 0, ring_file: vessel/aorta_inlet.vertex}]}\n"
       "  z_hi: {kind: mixed, openings: [{name: outlet, pressure_mmHg: 0, ring_file: vessel/aorta_outlet.vertex}]}\n"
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

inline std::string temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hv_fsirun_case_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace hv_case_test
