// Logging through spdlog: console on stderr (stdout stays free for data), optionally mirrored
// to a file such as run.log (appended, so a restarted run keeps its history).
#include "common/logging.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace hv {

void setup_logging(const std::string& log_file, bool verbose) {
  std::vector<spdlog::sink_ptr> sinks;
  sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  if (!log_file.empty()) {
    try {
      sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file, false));
    } catch (const spdlog::spdlog_ex& e) {
      throw std::runtime_error("cannot open log file " + log_file + ": " + e.what());
    }
  }
  auto logger = std::make_shared<spdlog::logger>("hv", sinks.begin(), sinks.end());
  // "[2026-01-31 12:00:00.123] [info] message"
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  logger->set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  // Log lines are rare (never per time step): flush each one so run.log survives a crash.
  logger->flush_on(spdlog::level::debug);
  spdlog::set_default_logger(std::move(logger));
}

}  // namespace hv
