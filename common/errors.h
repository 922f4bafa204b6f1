// Error kinds and the exit codes the command-line tools map them to.
//   2  bad input (YAML, flags, files): one line naming file, line and key; nothing written
//   3  a solve did not converge (message carries the last residual / state reached)
//   4  a run guard tripped (NaN, CFL, marker out of the box); outputs so far stay intact
//   5  an output cannot be written (disk full, no permission, ...): the message names the file
//      and the cause (ENOSPC, EACCES, ...); what was written before stays intact
//   6  out of memory: the input asks for more memory than the machine has
//   1  anything else: an internal error (a bug; please report it with the message)
#pragma once

#include <stdexcept>
#include <string>

namespace hv {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNoConvergence = 3;
inline constexpr int kExitGuard = 4;
inline constexpr int kExitOutput = 5;
inline constexpr int kExitOutOfMemory = 6;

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

// An output file or folder cannot be written. what() names it and the cause.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The exit codes as --help states them (every tool's footer).
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 done; 2 bad input (one line naming the file, line and key; nothing written); "
    "3 a solve did not converge; 4 a run guard stopped the run (outputs intact); 5 an output "
    "cannot be written (the cause, e.g. disk full); 6 out of memory; 1 an internal error.";

// A value echoed in a message, cut to at most `max` characters (a 10 MB name stays one line).
std::string echo(const std::string& value, size_t max = 80);

// "file:line: what" for text-file readers (line is 1-based).
std::string located(const std::string& file, int line, const std::string& what);

}  // namespace hv
