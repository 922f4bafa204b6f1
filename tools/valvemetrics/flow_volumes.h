// Stroke volume, net cycle flow and regurgitant volume from the outlet flow Q(t)
// (fsi-spec.md §5.1: the reference integrates q_aorta, the OUTLET face flux, positive out of
// the box; the paper's "flow through the inlet" is a misnomer, §8.2).
//
//   i0  = first sample with t > systole_start                       (reference 1.25 s)
//   i1  = LAST sample i with t_i > systole_search_from, Q_i > 0 and Q_{i+1} < 0 (1.5 s)
//   SV  = trapz_{i0..i1} Q dt                                        [ml]
//   net = trapz over samples from the first t > cycle_start to the first t >= cycle_end
//         (or the last sample when cycle_end >= max t)               [ml]
//   regurgitant volume = SV - net   (what flows back after the systolic ejection)
//
// The reference sums with unit spacing times the step dt (its log has one row per step);
// series.csv has one row per k steps, so the trapezoid uses the actual sample times. On a
// uniform spacing the two are identical.
#pragma once

#include <string>
#include <vector>

namespace hv::metrics {

// The backflow of one diastole split the way valve testing does (ISO 5840): the closing
// volume flows back while the valve closes, the leakage volume through the closed valve.
//   search window  [cycle_start - closure_lookback, systole_start] (the diastole before the
//                  cycle's ejection; it begins with the previous ejection's end)
//   closing phase  the contiguous stretch around the most negative Q in that window where
//                  Q < -closed_below (from t_e, where the backflow starts, to t_c, where the
//                  valve is closed: Q >= -closed_below again)
//   closing volume = -trapz_{t_e..t_c} Q dt,  leakage volume = -trapz_{t_c..systole_start} Q dt
// Both also as % of the forward (stroke) volume. A window with no Q below -closed_below has
// no closing phase (closing volume 0, t_e = t_c = the window start).
struct FlowWindows {
  double cycle_start_s = 0.8;
  double cycle_end_s = 1.6;
  double systole_start_s = 1.25;
  double systole_search_from_s = 1.5;
  // No +/- crossing after systole_search_from (a run shorter than a beat, e.g. the demo):
  // false = input error (the reference), true = integrate to the end of the cycle window.
  bool window_end_without_crossing = false;
  double closure_lookback_s = 0.1;     // the search window starts this long before cycle_start
  double closed_below_ml_per_s = 5.0;  // |Q| under this: the valve is closed
};

struct Regurgitation {
  double closing_volume_ml = 0, leakage_volume_ml = 0;
  double closing_start_time_s = 0, closed_time_s = 0, leakage_end_time_s = 0;
  double peak_backflow_ml_per_s = 0;  // the most negative Q of the window (<= 0)
  bool closed = true;                 // false: Q never came back above -closed_below
};

struct FlowVolumes {
  double stroke_volume_ml = 0;
  double net_flow_ml = 0;
  double regurgitant_volume_ml = 0;
  double systole_start_time_s = 0;  // t[i0]
  double systole_end_time_s = 0;    // t[i1]
  double cycle_start_time_s = 0;    // first sample of the net-flow window
  double cycle_end_time_s = 0;      // last sample of the net-flow window
  bool ejection_end_found = true;   // false: SV integrated to the window end
};

// Trapezoid rule over samples [a, b] (inclusive) with the given times.
double trapezoid(const std::vector<double>& t, const std::vector<double>& q, size_t a, size_t b);

// Throws InputError naming `source` when the series does not cover a window (run too short)
// or when no end-of-ejection crossing is found.
FlowVolumes flow_volumes(const std::vector<double>& t_s, const std::vector<double>& q_ml_per_s,
                         const FlowWindows& w, const std::string& source);

// Closing and leakage volume of the diastole before the cycle's ejection (see above).
Regurgitation regurgitation(const std::vector<double>& t_s, const std::vector<double>& q_ml_per_s,
                            const FlowWindows& w);

// True when the series reaches `end_s` up to one sample spacing (the last sample may fall
// just short of a nominal end time such as 1.6 s).
bool covers(const std::vector<double>& t_s, double end_s);

}  // namespace hv::metrics
