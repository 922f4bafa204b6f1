// Stroke volume / net flow / regurgitant volume against a piecewise-linear outlet flow whose
// kinks sit on sample times, so the trapezoid rule is exact and the expected volumes are the
// exact integrals of the knots (fsi-spec.md §5.1 windows).
#include "tools/valvemetrics/flow_volumes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "common/errors.h"

namespace hv::metrics {
namespace {

using Knots = std::vector<std::pair<double, double>>;

double eval(const Knots& k, double t) {
  if (t <= k.front().first) return k.front().second;
  for (size_t i = 0; i + 1 < k.size(); ++i)
    if (t <= k[i + 1].first) {
      double s = (t - k[i].first) / (k[i + 1].first - k[i].first);
      return k[i].second + s * (k[i + 1].second - k[i].second);
    }
  return k.back().second;
}

// Exact integral of the piecewise-linear function over [a, b].
double integral(const Knots& k, double a, double b) {
  std::vector<double> pts{a};
  for (auto& kn : k)
    if (kn.first > a && kn.first < b) pts.push_back(kn.first);
  pts.push_back(b);
  double s = 0;
  for (size_t i = 0; i + 1 < pts.size(); ++i)
    s += 0.5 * (pts[i + 1] - pts[i]) * (eval(k, pts[i]) + eval(k, pts[i + 1]));
  return s;
}

// Ejection 1.30-1.58 s (zero crossing at 1.5805 s, between samples), backflow after it.
const double kCross = 1.5805;
Knots ejection() {
  const double slope = 400.0 / (kCross - 1.5);
  return {{0.0, 0.0},  {1.30, 0.0}, {1.35, 400.0}, {1.50, 400.0}, {1.62, 400.0 - slope * 0.12},
          {1.70, 0.0}, {2.0, 0.0}};
}

void sample(const Knots& k, double dt, double t_end, std::vector<double>& t,
            std::vector<double>& q) {
  for (long i = 1; i * dt <= t_end + 1e-12; ++i) {
    t.push_back(double(i) * dt);
    q.push_back(eval(k, t.back()));
  }
}

TEST(FlowVolumes, ExactStrokeVolumeOfPiecewiseLinearFlow) {
  Knots k = ejection();
  std::vector<double> t, q;
  sample(k, 1e-3, 1.7, t, q);
  FlowVolumes v = flow_volumes(t, q, FlowWindows{}, "synthetic");
  EXPECT_NEAR(v.systole_start_time_s, 1.251, 1e-9);  // first sample with t > 1.25
  EXPECT_NEAR(v.systole_end_time_s, 1.580, 1e-9);    // last Q > 0 before Q < 0
  // 0 + 10 + 60 + 0.08 * (400 + Q(1.58)) / 2
  const double q158 = 400.0 * (kCross - 1.58) / (kCross - 1.5);
  EXPECT_NEAR(v.stroke_volume_ml, 10.0 + 60.0 + 0.04 * (400.0 + q158), 1e-9);
  EXPECT_NEAR(v.stroke_volume_ml, integral(k, 1.251, 1.580), 1e-9);
  EXPECT_NEAR(v.cycle_start_time_s, 0.801, 1e-9);
  EXPECT_NEAR(v.cycle_end_time_s, 1.6, 1.01e-3);
  EXPECT_NEAR(v.net_flow_ml, integral(k, v.cycle_start_time_s, v.cycle_end_time_s), 1e-9);
  EXPECT_NEAR(v.regurgitant_volume_ml, integral(k, 1.58, v.cycle_end_time_s) * -1.0, 1e-9);
  EXPECT_GT(v.regurgitant_volume_ml, 0.0);
}

TEST(FlowVolumes, SparseRowsUseActualSampleTimes) {
  // One row per 4 "steps": same answer, because all knots are still sample times.
  Knots k = ejection();
  std::vector<double> t, q;
  sample(k, 5e-3, 1.7, t, q);
  FlowVolumes v = flow_volumes(t, q, FlowWindows{}, "synthetic");
  EXPECT_NEAR(v.systole_end_time_s, 1.580, 1e-9);
  EXPECT_NEAR(v.stroke_volume_ml, integral(k, v.systole_start_time_s, 1.580), 1e-9);
}

TEST(FlowVolumes, TakesTheLastPositiveToNegativeCrossing) {
  // A brief backflow dip at 1.52 s followed by renewed forward flow: the end of ejection is
  // the LAST +/- crossing (the reference's loop does not stop early).
  Knots k = {{0.0, 0.0},    {1.30, 0.0},   {1.35, 400.0},   {1.51, 400.0}, {1.52, -10.0},
             {1.53, 100.0}, {1.55, 100.0}, {1.5615, -10.0}, {1.7, -10.0}};
  std::vector<double> t, q;
  sample(k, 1e-3, 1.7, t, q);
  FlowVolumes v = flow_volumes(t, q, FlowWindows{}, "synthetic");
  EXPECT_NEAR(v.systole_end_time_s, 1.560, 1e-9);
}

TEST(FlowVolumes, WindowsAreConfigurable) {
  // The same wave compressed in time by 4 (a 0.2 s demo cycle) with the windows scaled.
  Knots k;
  for (auto [tk, qk] : ejection()) k.emplace_back(tk / 4, qk);
  std::vector<double> t, q;
  sample(k, 2.5e-4, 1.7 / 4, t, q);
  FlowWindows w{0.8 / 4, 1.6 / 4, 1.25 / 4, 1.5 / 4};
  FlowVolumes v = flow_volumes(t, q, w, "synthetic");
  EXPECT_NEAR(v.stroke_volume_ml, integral(k, v.systole_start_time_s, v.systole_end_time_s), 1e-9);
  EXPECT_NEAR(v.systole_end_time_s, 1.58 / 4, 1e-9);
}

TEST(FlowVolumes, RunTooShortIsAnInputError) {
  Knots k = ejection();
  std::vector<double> t, q;
  sample(k, 1e-3, 1.45, t, q);
  try {
    flow_volumes(t, q, FlowWindows{}, "out/runs/x/series.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out/runs/x/series.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos);
  }
}

TEST(FlowVolumes, NoEndOfEjectionIsAnInputError) {
  Knots k = {{0.0, 0.0}, {1.3, 0.0}, {1.35, 400.0}, {2.0, 400.0}};
  std::vector<double> t, q;
  sample(k, 1e-3, 1.7, t, q);
  EXPECT_THROW(flow_volumes(t, q, FlowWindows{}, "s.csv"), InputError);
}

TEST(FlowVolumes, WindowEndWithoutCrossingWhenAsked) {
  Knots k = {{0.0, 0.0}, {1.3, 0.0}, {1.35, 400.0}, {2.0, 400.0}};
  std::vector<double> t, q;
  sample(k, 1e-3, 1.7, t, q);
  FlowWindows w;
  w.window_end_without_crossing = true;
  FlowVolumes v = flow_volumes(t, q, w, "s.csv");
  EXPECT_FALSE(v.ejection_end_found);
  EXPECT_NEAR(v.systole_end_time_s, v.cycle_end_time_s, 1e-15);
  EXPECT_NEAR(v.stroke_volume_ml, integral(k, v.systole_start_time_s, v.cycle_end_time_s), 1e-9);
}

}  // namespace
}  // namespace hv::metrics

namespace hv::metrics {
namespace {

// The diastole before the metric systole: the previous ejection ends at 0.78 s, the closing
// backflow dips to -200 ml/s at 0.80 s and is back above -5 ml/s at 0.8195 s (between samples:
// the closed sample is 0.820 s), then a steady 1 ml/s leak until systole starts (1.25 s). Kinks
// on sample times: the trapezoid integrals are exact.
Knots diastole() {
  return {{0.70, 100.0}, {0.78, 0.0},   {0.80, -200.0}, {0.82, 0.0}, {0.821, -1.0}, {1.25, -1.0},
          {1.30, 0.0},   {1.35, 400.0}, {1.5, 400.0},   {1.58, 0.0}, {1.6, -100.0}};
}

TEST(FlowVolumes, ClosingAndLeakageVolumesOfOneDiastole) {
  const Knots k = diastole();
  std::vector<double> t, q;
  sample(k, 1e-3, 1.6, t, q);
  const Regurgitation r = regurgitation(t, q, FlowWindows{});
  EXPECT_TRUE(r.closed);
  EXPECT_DOUBLE_EQ(r.peak_backflow_ml_per_s, -200.0);
  // closing: from the last sample at or above -5 ml/s before the dip (0.780 s, Q = 0 at the
  // crossing's start) to the first after it (0.820 s, Q = 0)
  EXPECT_NEAR(r.closing_start_time_s, 0.780, 1e-12);
  EXPECT_NEAR(r.closed_time_s, 0.820, 1e-12);
  EXPECT_NEAR(r.closing_volume_ml, -integral(k, 0.780, 0.820), 1e-9);
  EXPECT_NEAR(r.closing_volume_ml, 4.0, 1e-9);  // a triangle of 0.04 s x 200 ml/s / 2
  // leakage: 0.820 .. 1.250 s (the last sample of the window), 1 ml/s after 0.821 s
  EXPECT_NEAR(r.leakage_end_time_s, 1.250, 1e-12);
  EXPECT_NEAR(r.leakage_volume_ml, -integral(k, 0.820, 1.250), 1e-9);
  EXPECT_NEAR(r.leakage_volume_ml, 0.4295, 1e-9);
}

TEST(FlowVolumes, AValveThatNeverClosesIsAllClosingVolume) {
  const Knots k = {{0.70, 100.0}, {0.78, 0.0}, {0.80, -200.0}, {0.82, -50.0}, {1.6, -50.0}};
  std::vector<double> t, q;
  sample(k, 1e-3, 1.6, t, q);
  const Regurgitation r = regurgitation(t, q, FlowWindows{});
  EXPECT_FALSE(r.closed);
  EXPECT_NEAR(r.closed_time_s, 1.250, 1e-12);
  EXPECT_NEAR(r.leakage_volume_ml, 0.0, 1e-12);
  EXPECT_NEAR(r.closing_volume_ml, -integral(k, 0.780, 1.250), 1e-9);
}

TEST(FlowVolumes, NoBackflowMeansNoClosingPhase) {
  std::vector<double> t, q;
  sample({{0.0, 0.0}, {1.3, 0.0}, {1.35, 300.0}, {1.58, 0.0}}, 1e-3, 1.6, t, q);
  const Regurgitation r = regurgitation(t, q, FlowWindows{});
  EXPECT_TRUE(r.closed);
  EXPECT_DOUBLE_EQ(r.closing_volume_ml, 0.0);
  EXPECT_DOUBLE_EQ(r.leakage_volume_ml, 0.0);
}

}  // namespace
}  // namespace hv::metrics
