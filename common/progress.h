// Progress line for long loops: done/total, rate, ETA, plus a caller-supplied status text.
// On a terminal it redraws one line (carriage return); otherwise (a log, CI) it prints a
// plain line at most every `interval_s` seconds.
#pragma once

#include <chrono>
#include <string>

namespace hv {

class Progress {
 public:
  Progress(std::string label, double total, std::string unit = "", double interval_s = 5.0);
  // Report that `done` units are complete; `status` is appended (e.g. "P_LV 12.3 mmHg").
  // Cheap when nothing is printed: call it every iteration.
  void update(double done, const std::string& status = "");
  // Units already done before this process began (a resumed run): the rate and ETA count
  // only the work done since the Progress was made.
  void set_already_done(double done0) { done0_ = done0; }
  // Final line with the total time.
  void finish(const std::string& status = "");
  // Formatting helpers (public for tests).
  static std::string format_duration(double seconds);
  std::string line(double done, const std::string& status) const;

 private:
  std::string label_, unit_;
  double total_, interval_s_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_print_;
  double last_done_ = 0.0;
  double done0_ = 0.0;
  bool printed_ = false;
};

}  // namespace hv
