// Progress line: "label  42.0% (420/1000 steps), 85.3 steps/s, elapsed 4.9 s, ETA 6.8 s | status".
#include "common/progress.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <utility>

namespace hv {

namespace {

double seconds_between(std::chrono::steady_clock::time_point a,
                       std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

constexpr double kTtyRedrawS = 0.2;  // at most five redraws a second on a terminal

}  // namespace

Progress::Progress(std::string label, double total, std::string unit, double interval_s)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      interval_s_(interval_s),
      tty_(::isatty(2) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

// "12.3 s" below a minute, then "4m05s", "2h03m", "3d04h"; "--" when unknown.
std::string Progress::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  char buf[48];
  if (seconds < 59.95) {
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
    return buf;
  }
  const long s = std::lround(seconds);
  if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else if (s < 86400)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else
    std::snprintf(buf, sizeof buf, "%ldd%02ldh", s / 86400, (s % 86400) / 3600);
  return buf;
}

// rate = (done - done0) / elapsed; ETA = (total - done) / rate.
std::string Progress::line(double done, const std::string& status) const {
  const double elapsed = seconds_between(start_, std::chrono::steady_clock::now());
  const std::string u = unit_.empty() ? "" : " " + unit_;
  const double percent = total_ > 0 ? 100.0 * done / total_ : 0.0;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %5.1f%% (%.6g/%.6g%s)", label_.c_str(), percent, done, total_,
                u.c_str());
  std::string s = buf;
  const double rate = (elapsed > 0 && done > done0_) ? (done - done0_) / elapsed : 0.0;
  if (rate > 0) {
    std::snprintf(buf, sizeof buf, ", %.4g%s/s", rate, unit_.empty() ? "" : (" " + unit_).c_str());
    s += buf;
  }
  s += ", elapsed " + format_duration(elapsed);
  s += ", ETA " + (rate > 0 ? format_duration(std::max(0.0, total_ - done) / rate) : "--");
  if (!status.empty()) s += " | " + status;
  return s;
}

void Progress::update(double done, const std::string& status) {
  last_done_ = done;
  const auto now = std::chrono::steady_clock::now();
  const double since = seconds_between(last_print_, now);
  if (since < (tty_ ? kTtyRedrawS : interval_s_)) return;
  last_print_ = now;
  printed_ = true;
  if (tty_) {
    // Redraw in place: carriage return, the line, clear to the end of the terminal line.
    std::fprintf(stderr, "\r%s\x1b[K", line(done, status).c_str());
    std::fflush(stderr);
  } else {
    spdlog::info("{}", line(done, status));
  }
}

void Progress::finish(const std::string& status) {
  const double elapsed = seconds_between(start_, std::chrono::steady_clock::now());
  if (tty_ && printed_) {
    std::fprintf(stderr, "\r\x1b[K");
    std::fflush(stderr);
  }
  std::string s = label_ + " done";
  if (last_done_ > 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (%.6g%s)", last_done_,
                  unit_.empty() ? "" : (" " + unit_).c_str());
    s += buf;
  }
  s += " in " + format_duration(elapsed);
  if (!status.empty()) s += " | " + status;
  spdlog::info("{}", s);
}

}  // namespace hv
