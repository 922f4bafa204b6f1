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

// SHA-256 of a file's bytes as lowercase hex (provenance of parameter files).
std::string sha256_file(const std::string& path);

}  // namespace hv
