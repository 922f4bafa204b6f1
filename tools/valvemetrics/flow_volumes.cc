#include "tools/valvemetrics/flow_volumes.h"

#include <algorithm>
#include <sstream>

#include "common/errors.h"

namespace hv::metrics {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// First index with t > x, or t.size() if none.
size_t first_after(const std::vector<double>& t, double x) {
  return size_t(std::upper_bound(t.begin(), t.end(), x) - t.begin());
}

}  // namespace

bool covers(const std::vector<double>& t, double end_s) {
  if (t.size() < 2) return false;
  double spacing = t[t.size() - 1] - t[t.size() - 2];
  return t.back() + 1.01 * spacing >= end_s;
}

double trapezoid(const std::vector<double>& t, const std::vector<double>& q, size_t a, size_t b) {
  double s = 0;
  for (size_t i = a; i < b; ++i) s += 0.5 * (t[i + 1] - t[i]) * (q[i] + q[i + 1]);
  return s;
}

FlowVolumes flow_volumes(const std::vector<double>& t, const std::vector<double>& q,
                         const FlowWindows& w, const std::string& source) {
  auto too_short = [&](const std::string& what, double need) {
    throw InputError(source + ": run too short for the " + what + " (needs t up to " + num(need) +
                     " s, last sample at t = " + num(t.empty() ? 0.0 : t.back()) + " s)");
  };
  if (t.size() != q.size() || t.size() < 2) throw InputError(source + ": flow series too short");
  if (!covers(t, w.cycle_end_s)) too_short("cycle window", w.cycle_end_s);
  FlowVolumes r;

  // Stroke volume: from the first sample after systole_start to the last +/- crossing.
  size_t i0 = first_after(t, w.systole_start_s);
  size_t search = first_after(t, w.systole_search_from_s);
  if (i0 >= t.size() || search >= t.size()) too_short("systolic window", w.systole_search_from_s);
  size_t i1 = t.size();
  for (size_t i = search; i + 1 < t.size(); ++i)
    if (q[i] > 0 && q[i + 1] < 0) i1 = i;  // keep scanning: the reference takes the last one
  // Net-flow window (c0 = first t > start, c1 = first t >= end, else the last sample).
  size_t c0 = first_after(t, w.cycle_start_s);
  if (c0 >= t.size()) too_short("cycle window", w.cycle_start_s);
  size_t c1 = size_t(std::lower_bound(t.begin(), t.end(), w.cycle_end_s) - t.begin());
  if (w.cycle_end_s >= t.back() || c1 >= t.size()) c1 = t.size() - 1;
  if (i1 == t.size() && w.window_end_without_crossing && c1 >= i0) {
    i1 = c1;
    r.ejection_end_found = false;
  }
  if (i1 == t.size())
    throw InputError(source + ": no end of ejection (Q > 0 followed by Q < 0) after t = " +
                     num(w.systole_search_from_s) + " s");
  if (i1 < i0)
    throw InputError(source + ": end of ejection at t = " + num(t[i1]) +
                     " s precedes the systolic window start " + num(w.systole_start_s) + " s");
  r.stroke_volume_ml = trapezoid(t, q, i0, i1);
  r.systole_start_time_s = t[i0];
  r.systole_end_time_s = t[i1];

  r.net_flow_ml = trapezoid(t, q, c0, c1);
  r.cycle_start_time_s = t[c0];
  r.cycle_end_time_s = t[c1];
  r.regurgitant_volume_ml = r.stroke_volume_ml - r.net_flow_ml;
  return r;
}

Regurgitation regurgitation(const std::vector<double>& t, const std::vector<double>& q,
                            const FlowWindows& w) {
  Regurgitation r;
  if (t.size() < 2 || t.size() != q.size()) return r;
  // [a, b]: the samples of the search window
  size_t a = size_t(std::lower_bound(t.begin(), t.end(), w.cycle_start_s - w.closure_lookback_s) -
                    t.begin());
  size_t b = first_after(t, w.systole_start_s);
  b = std::min(b == 0 ? 0 : b - 1, t.size() - 1);
  if (a >= b) return r;
  size_t m = a;
  for (size_t i = a; i <= b; ++i)
    if (q[i] < q[m]) m = i;
  r.peak_backflow_ml_per_s = std::min(0.0, q[m]);
  const double thr = -w.closed_below_ml_per_s;
  size_t e = a, c = a;
  if (q[m] < thr) {
    e = m;
    while (e > a && q[e - 1] < thr) --e;
    if (e > a) --e;  // from the last sample at or above the threshold (the crossing's start)
    c = m;
    while (c < b && q[c] < thr) ++c;
    r.closed = q[c] >= thr;
  }
  r.closing_start_time_s = t[e];
  r.closed_time_s = t[c];
  r.leakage_end_time_s = t[b];
  r.closing_volume_ml = -trapezoid(t, q, e, c);
  r.leakage_volume_ml = -trapezoid(t, q, c, b);
  return r;
}

}  // namespace hv::metrics
