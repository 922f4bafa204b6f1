// Runs the valvegen executable from a test: exit code and combined output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hv::valvegen::testing {

struct ExeResult {
  int rc = -1;
  std::string out;
};

// Killed after 300 s (exit code 124): a hang is a failure, not a stuck test.
inline ExeResult run_valvegen(const std::string& args, const std::string& log) {
  const std::string cmd =
      "timeout 300 " + std::string(VALVEGEN_EXE) + " " + args + " > " + log + " 2>&1";
  const int st = std::system(cmd.c_str());
  ExeResult r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.out = ss.str();
  return r;
}

inline std::string scratch_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("valvegen_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

inline std::string source_root() {
  const char* s = std::getenv("HV_SOURCE_ROOT");
  return s ? s : SOURCE_ROOT_FALLBACK;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace hv::valvegen::testing
