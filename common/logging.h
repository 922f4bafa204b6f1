// Logging through spdlog: a console logger, optionally mirrored to a file (run.log).
#pragma once

#include <spdlog/spdlog.h>

#include <string>

namespace hv {

// Installs the default logger: console (stderr) plus, if log_file is non-empty, that file.
// Pattern "[time] [level] message". Safe to call more than once (replaces the logger).
void setup_logging(const std::string& log_file = "", bool verbose = false);

}  // namespace hv
