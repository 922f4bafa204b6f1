// Error kinds and the exit codes the command-line tools map them to.
//   2  bad input (YAML, flags, files): one line naming file, line and key; nothing written
//   3  a solve did not converge (message carries the last residual / state reached)
//   4  a run guard tripped (NaN, CFL, marker out of the box); outputs so far stay intact
#pragma once

#include <stdexcept>
#include <string>

namespace hv {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNoConvergence = 3;
inline constexpr int kExitGuard = 4;

// Bad input. what() is already the complete one-line message, e.g.
//   "params/x.yaml:12:5: solver.tolerance: must be > 0 (expected a positive number)"
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A numerical solve failed to reach its tolerance.
struct ConvergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run guard tripped during time stepping.
struct GuardError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "file:line: what" for text-file readers (line is 1-based).
std::string located(const std::string& file, int line, const std::string& what);

}  // namespace hv
