// The fsirun driver: a generic fluid (+ IB) run from a YAML description (run_config.h).
//   1. read and validate the whole input (config, rings, structures) - exit 2, nothing written
//   2. echo version and resolved configuration
//   3. step: IBMethod::step (structures present) or NavierStokes::advance; guards (NaN, CFL)
//   4. at the output cadence: a series.csv row, fields/fields_<step>.vti + fields.pvd
//   5. timing table (ns per cell-step by stage)
#pragma once

#include <string>

namespace hv::fsi {

struct DriverOptions {
  std::string config_path;
  std::string out_dir;
  bool print_config = false;  // print the resolved configuration and exit, writing nothing
  int threads = 0;            // 0: OpenMP default
  bool verbose = false;       // debug-level log (one solver report per step)
  bool resume = false;        // continue the run in out_dir from its last checkpoint
  bool overwrite = false;     // replace an earlier run's outputs in out_dir
};

// Returns the process exit code; throws hv::InputError / GuardError / ConvergenceError
// (mapped to exit codes by hv::run_guarded).
int run_fsirun(const DriverOptions& opt);

}  // namespace hv::fsi
