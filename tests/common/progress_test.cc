// Progress line formatting: durations, percent, rate and ETA consistent with elapsed time.
#include "common/progress.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using hv::Progress;

TEST(Progress, FormatDuration) {
  EXPECT_EQ(Progress::format_duration(0.0), "0.0 s");
  EXPECT_EQ(Progress::format_duration(0.04), "0.0 s");
  EXPECT_EQ(Progress::format_duration(12.34), "12.3 s");
  EXPECT_EQ(Progress::format_duration(59.9), "59.9 s");
  EXPECT_EQ(Progress::format_duration(59.96), "1m00s");  // would round to "60.0 s"
  EXPECT_EQ(Progress::format_duration(65.0), "1m05s");
  EXPECT_EQ(Progress::format_duration(3599.4), "59m59s");
  EXPECT_EQ(Progress::format_duration(3600.0), "1h00m");
  EXPECT_EQ(Progress::format_duration(2 * 3600 + 3 * 60 + 59), "2h03m");
  EXPECT_EQ(Progress::format_duration(86400.0 * 3 + 4 * 3600 + 100), "3d04h");
  EXPECT_EQ(Progress::format_duration(-1.0), "--");
  EXPECT_EQ(Progress::format_duration(std::nan("")), "--");
  EXPECT_EQ(Progress::format_duration(std::numeric_limits<double>::infinity()), "--");
}

TEST(Progress, LineBeforeAnyWorkHasNoRate) {
  Progress p("relax", 400, "iterations");
  const std::string l = p.line(0, "");
  EXPECT_EQ(l.rfind("relax   0.0% (0/400 iterations), elapsed ", 0), 0u) << l;
  EXPECT_NE(l.find("ETA --"), std::string::npos) << l;
  EXPECT_EQ(l.find(" | "), std::string::npos) << l;
}

// rate = done / elapsed, ETA = (total - done) / rate, checked against the wall time measured
// around the call.
TEST(Progress, LineRateAndEtaFollowElapsedTime) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  Progress p("fsi", 1000, "steps");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto t1 = clock::now();
  const std::string l = p.line(250, "P_LV 12.3 mmHg");
  const auto t2 = clock::now();
  EXPECT_EQ(l.rfind("fsi  25.0% (250/1000 steps), ", 0), 0u) << l;
  const std::string tail = " | P_LV 12.3 mmHg";
  ASSERT_GE(l.size(), tail.size());
  EXPECT_EQ(l.substr(l.size() - tail.size()), tail) << l;

  std::smatch m;
  ASSERT_TRUE(std::regex_search(l, m,
                                std::regex(", ([0-9.eE+]+) steps/s, elapsed ([0-9.]+) s, "
                                           "ETA ([0-9.]+) s")))
      << l;
  const double rate = std::stod(m[1]), elapsed = std::stod(m[2]), eta = std::stod(m[3]);
  const double lo = std::chrono::duration<double>(t1 - t0).count() - 1e-3;
  const double hi = std::chrono::duration<double>(t2 - t0).count() + 1e-3;
  EXPECT_GE(elapsed, lo - 0.05);  // printed with 0.1 s resolution
  EXPECT_LE(elapsed, hi + 0.05);
  EXPECT_GE(rate, 250 / hi * (1 - 1e-3));  // 4 significant digits
  EXPECT_LE(rate, 250 / lo * (1 + 1e-3));
  EXPECT_NEAR(eta, 750 / rate, 0.05 + 1e-3 * eta);
}

TEST(Progress, ResumedRunRateCountsOnlyTheNewWork) {
  Progress p("fsi", 1000, "steps");
  p.set_already_done(600);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string l = p.line(650, "");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      l, m, std::regex(", ([0-9.eE+]+) steps/s, elapsed ([0-9.]+) s, ETA ([0-9.]+) s")))
      << l;
  const double rate = std::stod(m[1]), eta = std::stod(m[3]);
  EXPECT_LT(rate, 50 / 0.2 * 1.01);  // 50 new steps in >= 0.2 s, not 650
  EXPECT_NEAR(eta, 350 / rate, 0.05 + 1e-3 * eta);
}

TEST(Progress, PercentClampsNothingAndUnitOptional) {
  Progress p("grid", 8, "");
  const std::string l = p.line(8, "");
  EXPECT_EQ(l.rfind("grid 100.0% (8/8), ", 0), 0u) << l;
  EXPECT_NE(l.find("ETA 0.0 s"), std::string::npos) << l;
  Progress z("empty", 0);
  EXPECT_EQ(z.line(0, "x").rfind("empty   0.0% (0/0), elapsed", 0), 0u);
}

// Without a terminal (ctest, a log) update() prints a plain log line at most every interval_s
// and finish() prints the total time; captured through an ostream sink.
TEST(Progress, UpdateThrottlesPlainLinesWithoutTerminal) {
  if (::isatty(2)) GTEST_SKIP() << "stderr is a terminal: redraw mode";
  std::ostringstream out;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out);
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("progress_test", sink));
  spdlog::set_pattern("%v");
  {
    Progress p("loop", 100, "items", 1e6);  // interval far beyond the test: only finish prints
    for (int i = 0; i <= 100; ++i) p.update(i, "ok");
    p.finish("all good");
  }
  const std::string quiet = out.str();
  out.str("");
  {
    Progress p("loop", 3, "items", 0.0);  // no interval: every update prints
    for (int i = 1; i <= 3; ++i) p.update(i, "i=" + std::to_string(i));
    p.finish();
  }
  const std::string loud = out.str();
  spdlog::set_default_logger(previous);
  EXPECT_TRUE(
      std::regex_match(quiet, std::regex(R"(loop done \(100 items\) in 0\.[0-9] s \| all good\n)")))
      << quiet;
  std::istringstream ls(loud);
  std::string l;
  std::vector<std::string> lines;
  while (std::getline(ls, l)) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u) << loud;
  EXPECT_EQ(lines[0].rfind("loop  33.3% (1/3 items), ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(" | i=1"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[2].rfind("loop 100.0% (3/3 items), ", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("loop done (3 items) in ", 0), 0u) << lines[3];
}

}  // namespace
