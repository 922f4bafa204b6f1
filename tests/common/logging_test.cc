// setup_logging: pattern "[time] [level] message", file mirror, verbose switch, re-install.
#include "common/logging.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class Logging : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("hv_log_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    hv::setup_logging();  // release the file before removing it
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(Logging, FileSinkGetsTimestampedLevelledLines) {
  const std::string log = (dir_ / "run.log").string();
  hv::setup_logging(log);
  spdlog::info("hello {}", 42);
  spdlog::warn("careful");
  spdlog::debug("hidden");
  const std::string text = slurp(log);
  const std::regex line(R"(\[\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2}\.\d{3}\] \[info\] hello 42\n)"
                        R"(\[\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2}\.\d{3}\] \[warning\] careful\n)");
  EXPECT_TRUE(std::regex_match(text, line)) << text;
}

TEST_F(Logging, VerboseShowsDebugAndSecondCallReplacesLogger) {
  const std::string a = (dir_ / "a.log").string(), b = (dir_ / "b.log").string();
  hv::setup_logging(a, true);
  spdlog::debug("detail");
  hv::setup_logging(b, false);  // replaces: a.log gets nothing more
  spdlog::debug("not shown");
  spdlog::info("to b");
  EXPECT_NE(slurp(a).find("[debug] detail"), std::string::npos) << slurp(a);
  EXPECT_EQ(slurp(a).find("to b"), std::string::npos);
  EXPECT_EQ(slurp(b).find("not shown"), std::string::npos);
  EXPECT_NE(slurp(b).find("[info] to b"), std::string::npos) << slurp(b);
}

TEST_F(Logging, AppendsToAnExistingLog) {
  const std::string log = (dir_ / "run.log").string();
  std::ofstream(log) << "earlier run\n";
  hv::setup_logging(log);
  spdlog::info("restarted");
  const std::string text = slurp(log);
  EXPECT_EQ(text.rfind("earlier run\n", 0), 0u) << text;
  EXPECT_NE(text.find("[info] restarted"), std::string::npos) << text;
}

TEST_F(Logging, UnwritableLogFileThrows) {
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(hv::setup_logging((dir_ / "file" / "run.log").string()), std::runtime_error);
}

}  // namespace
