// Shared command-line plumbing for the executables: the version string, the exit-code
// mapping of errors, and one-line messages.
#pragma once

#include <functional>
#include <string>

namespace hv {

// "heartvalve <version>+<git describe>", fixed at configure time.
const char* version_string();

// Runs body(); maps exceptions to exit codes with one line on stderr (common/errors.h):
//   InputError -> 2, ConvergenceError -> 3, GuardError -> 4, OutputError -> 5,
//   std::bad_alloc -> 6, anything else -> 1 (an internal error).
// `program` prefixes the message ("valvegen: error: ...").
int run_guarded(const std::string& program, const std::function<int()>& body);

// The OpenMP thread count for `--threads n`: n itself up to the processors this process may
// run on; above that, those processors, with a warning on stderr ("<program>: warning: ...").
// More threads than processors only slow a run down (they share cores and caches), and
// thousands of threads exhaust the stacks. n >= 1 (checked by the flag).
int threads_for(const std::string& program, int n);

// SHA-256 of a file's bytes as lowercase hex (provenance of parameter files).
std::string sha256_file(const std::string& path);

}  // namespace hv
