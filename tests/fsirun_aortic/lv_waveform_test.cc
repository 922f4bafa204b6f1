// P_LV(t) against the check values of fsi-spec.md §2.2 (recomputed in review with numpy
// from the knots and the Matlab recipe, 599 harmonics).
#include "fsirun/aortic/lv_waveform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/errors.h"

namespace hv::fsi::aortic {
namespace {

const LvWaveform& reference() {
  static const LvWaveform w{LvWaveformParams{}};
  return w;
}

TEST(LvWaveform, ReferenceCoefficients) {
  const auto& w = reference();
  // The check values are printed to 5 decimals: rounding error 5e-6.
  EXPECT_NEAR(w.a0(), 38.28748, 6e-6);
  EXPECT_NEAR(w.a()[1], 26.03560, 6e-6);
  EXPECT_NEAR(w.b()[1], -51.82855, 6e-6);
  // a0 by hand: the knot curve's area is 30.63 mmHg s; smoothing keeps the mean; the left
  // rectangle rule samples the jump 8 -> 0 at t = 0 with 0 instead of 4: -4 dt_q.
  EXPECT_NEAR(w.a0(), (30.63 - 4 * 5e-6) / 0.8, 1e-9);
  EXPECT_EQ(w.harmonics_used(), 599);
}

// The 80 entries of the table in §2.2 (2 decimals): every one to rounding (0.005 + 1e-4).
TEST(LvWaveform, ReferenceTable) {
  const double table[80] = {21.06,  9.30,   2.44,   -0.39,  -0.66,  0.12,   0.98,   1.65,   2.07,
                            2.32,   2.47,   2.59,   2.71,   2.82,   2.94,   3.06,   3.18,   3.29,
                            3.41,   3.53,   3.65,   3.76,   3.88,   4.00,   4.12,   4.24,   4.35,
                            4.47,   4.59,   4.71,   4.82,   4.94,   5.06,   5.18,   5.29,   5.41,
                            5.53,   5.66,   5.82,   6.05,   6.37,   6.79,   7.29,   7.86,   8.46,
                            9.08,   9.69,   10.31,  10.92,  11.57,  12.67,  15.21,  20.42,  29.31,
                            42.21,  58.33,  75.68,  91.80,  104.68, 113.55, 118.74, 121.25, 122.32,
                            122.94, 123.53, 124.12, 124.71, 125.29, 125.88, 126.47, 127.06, 127.61,
                            127.61, 125.86, 120.87, 111.42, 97.04,  78.40,  57.63,  37.64};
  const auto& w = reference();
  for (int i = 0; i < 80; ++i) {
    const double t = 0.01 * i;
    EXPECT_NEAR(w.series_mmHg(t), table[i], 0.0051) << "t = " << t;
  }
}

TEST(LvWaveform, ExtremaAndMean) {
  const auto& w = reference();
  double lo = 1e9, hi = -1e9, t_hi = 0, sum = 0;
  const int n = 80000;
  for (int i = 0; i < n; ++i) {
    const double t = 0.8 * i / n;
    const double p = w.series_mmHg(t);
    sum += p;
    if (p < lo) lo = p;
    if (p > hi) hi = p, t_hi = t;
  }
  EXPECT_NEAR(lo, -0.76, 0.005);
  EXPECT_NEAR(hi, 127.74, 0.005);
  EXPECT_NEAR(t_hi, 0.716, 0.0015);
  EXPECT_NEAR(sum / n, 38.29, 0.005);
}

// Without the one-sample lag (a centred kernel) the curve moves by <= 0.011 mmHg (§2.2).
TEST(LvWaveform, CentredKernelDiffersByAtMostOneHundredth) {
  LvWaveformParams p;
  p.reference_lag = false;
  const LvWaveform c(p);
  double dmax = 0;
  for (int i = 0; i < 8000; ++i) {
    const double t = 1e-4 * i;
    dmax = std::max(dmax, std::abs(c.series_mmHg(t) - reference().series_mmHg(t)));
  }
  EXPECT_GT(dmax, 1e-3);
  EXPECT_LT(dmax, 0.0115);
}

// The series reproduces the smoothed curve; without smoothing it is the knot curve, whose
// 599-term series converges away from the jump at t = 0.8 -> 0 (8 -> 0 mmHg).
TEST(LvWaveform, UnsmoothedSeriesApproachesKnots) {
  LvWaveformParams p;
  p.smoothing_radius_s = 0.0;
  const LvWaveform w(p);
  EXPECT_NEAR(w.series_mmHg(0.30), w.knots_mmHg(0.30), 0.02);
  EXPECT_NEAR(w.knots_mmHg(0.30), 2.0 + 4.0 * (0.30 - 0.06) / 0.34, 1e-12);
  EXPECT_NEAR(w.knots_mmHg(0.665), 125.0, 1e-12);
  EXPECT_NEAR(w.knots_mmHg(0.8 + 0.01), -2.0, 1e-12);  // periodic
}

// The reference lookup table: t_k = k dt, N = floor(L/dt); lookups floor(t/dt) mod N.
TEST(LvWaveform, ReferenceTableLookup) {
  LvWaveform w{LvWaveformParams{}};
  w.tabulate(6e-6);
  EXPECT_EQ(w.table_size(), 133333u);
  EXPECT_NEAR(w.table_at_index(0), 21.06, 0.0051);
  EXPECT_EQ(w.table_index(0.1), size_t(std::floor(0.1 / 6e-6)));
  EXPECT_EQ(w.table_index(0.8 + 0.1), w.table_index(0.1));
  EXPECT_NEAR(w.table_mmHg(0.72), w.series_mmHg(0.72), 2e-3);  // within one dt of slope
  w.tabulate(2e-5);
  EXPECT_EQ(w.table_size(), 40000u);
}

TEST(LvWaveform, UserTableCsv) {
  const auto dir = std::filesystem::temp_directory_path() / "hv_lv_table_test";
  std::filesystem::create_directories(dir);
  const auto good = (dir / "good.csv").string();
  {
    std::ofstream f(good);
    f << "# a user waveform\nt_s,P_mmHg\n0,0\n0.02,-4\n0.06,2\n0.40,6\n0.53,14\n0.58,120\n"
         "0.75,130\n0.80,8\n";
  }
  LvWaveformParams p;
  p.knots = read_pressure_table_csv(good, 0.8);
  ASSERT_EQ(p.knots.size(), 8u);
  const LvWaveform w(p);
  EXPECT_NEAR(w.a0(), reference().a0(), 1e-12);  // the same knots as the reference

  const auto bad = (dir / "bad.csv").string();
  {
    std::ofstream f(bad);
    f << "t_s,P_mmHg\n0,0\n0.5,x\n";
  }
  try {
    read_pressure_table_csv(bad, 0.8);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(bad);
    f << "t_s,P_mmHg\n0,0\n0.5,1\n0.4,2\n";
  }
  EXPECT_THROW(read_pressure_table_csv(bad, 0.8), InputError);
  {
    std::ofstream f(bad);
    f << "time,P\n0,0\n";
  }
  EXPECT_THROW(read_pressure_table_csv(bad, 0.8), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hv::fsi::aortic
