// RCR Windkessel against the analytic solution of C dP/dt = Q(t) - P/R_d (fsi-spec.md §2.3).
#include "fsirun/aortic/windkessel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.h"

namespace hv::fsi::aortic {
namespace {

constexpr double kMmHg = units::kDynPerCm2PerMmHg;

// The reference derivation (compute_rcr_values.py): mean 96 mmHg at 5.6 l/min, R_p/R_d =
// 77/1185, diastolic decay 100 -> 80 mmHg over 0.48 s.
TEST(Windkessel, DefaultsMatchTheirDerivation) {
  const WindkesselParams p;
  const double r_total = 96.0 * kMmHg / (5600.0 / 60.0);
  const double r_d = r_total / (1.0 + 77.0 / 1185.0);
  EXPECT_NEAR(p.R_d, r_d, 1e-9 * r_d);
  EXPECT_NEAR(p.R_p, r_total - r_d, 1e-9 * p.R_p);
  EXPECT_NEAR(p.C, -0.48 / (r_d * std::log(0.8)), 1e-9 * p.C);
}

// Exact P_Wk(t) for Q(t) = q0 + q1 sin(w t'), t' = t - t0, P(t0) = P0, tau = R_d C:
//   P = P0 e^{-t'/tau} + q0 R_d (1 - e^{-t'/tau})
//     + (q1/C) tau (sin w t' - w tau cos w t' + w tau e^{-t'/tau}) / (1 + w^2 tau^2)
double exact(const WindkesselParams& p, double P0, double q0, double q1, double w, double tp) {
  const double tau = p.R_d * p.C, e = std::exp(-tp / tau);
  return P0 * e + q0 * p.R_d * (1 - e) +
         (q1 / p.C) * tau * (std::sin(w * tp) - w * tau * std::cos(w * tp) + w * tau * e) /
             (1 + w * w * tau * tau);
}

// Runs the Windkessel from t = 0 with the prescribed outflow; returns |P_Wk - exact| at t_end.
double run_error(double dt, double q0, double q1, double w, double t_end, double* p_ao_err) {
  WindkesselParams p;
  RcrWindkessel wk(p, 0.0, 0.0);
  const double t_on = p.rcr_on_time_s, P0 = p.P_wk0_mmHg * kMmHg;
  const long n = std::lround(t_end / dt);
  double t = 0.0, q = 0.0;
  for (long i = 0; i < n; ++i) {
    const double t_next = (i + 1) * dt;
    q = q0 + q1 * std::sin(w * (t_next - t_on));  // Q_Ao from u^{n+1}
    if (t_next <= t_on + 1e-12) q = q0;           // steady before the RCR starts
    wk.update(t, dt, q, 0.0);
    t = t_next;
  }
  const double pe = exact(p, P0, q0, q1, w, t_end - t_on);
  if (p_ao_err) *p_ao_err = std::abs(wk.P_Ao() - (wk.P_Wk() + p.R_p * q));
  return std::abs(wk.P_Wk() - pe);
}

TEST(Windkessel, ConstantOutflowFirstOrder) {
  const double q0 = 5600.0 / 60.0;  // ml/s
  double prev = 0, p_ao_err = 1;
  for (int r = 0; r < 4; ++r) {
    const double dt = 1e-3 / (1 << r);
    const double err = run_error(dt, q0, 0.0, 0.0, 1.2, &p_ao_err);
    std::printf("constant Q: dt %.3e  |P_Wk - exact| at 1.2 s = %.4e mmHg\n", dt, err / kMmHg);
    EXPECT_LT(p_ao_err, 1e-9);
    if (r > 0) {
      EXPECT_NEAR(prev / err, 2.0, 0.05) << "dt " << dt;
    }
    prev = err;
  }
  // At the driver's dt the error is far below a mmHg.
  EXPECT_LT(run_error(2e-5, q0, 0.0, 0.0, 1.2, nullptr), 1e-3 * kMmHg);
}

TEST(Windkessel, SinusoidalOutflowFirstOrder) {
  const double q0 = 90.0, q1 = 300.0, w = 2 * units::kPi / 0.8;
  double prev = 0;
  for (int r = 0; r < 4; ++r) {
    const double dt = 1e-3 / (1 << r);
    const double err = run_error(dt, q0, q1, w, 1.7, nullptr);
    std::printf("sinusoidal Q: dt %.3e  |P_Wk - exact| at 1.7 s = %.4e mmHg\n", dt, err / kMmHg);
    if (r > 0) {
      EXPECT_NEAR(prev / err, 2.0, 0.05) << "dt " << dt;
    }
    prev = err;
  }
}

// Backward Euler keeps the steady state exactly: P_Wk = Q R_d is a fixed point.
TEST(Windkessel, SteadyStateIsAFixedPoint) {
  WindkesselParams p;
  p.P_wk0_mmHg = 100.0 * p.R_d / kMmHg;  // = Q R_d with Q = 100 ml/s
  RcrWindkessel wk(p, 0.0, 0.0);
  for (int i = 0; i < 100; ++i) wk.update(0.3 + i * 1e-3, 1e-3, 100.0, 0.0);
  EXPECT_NEAR(wk.P_Wk(), 100.0 * p.R_d, 1e-9 * wk.P_Wk());
  EXPECT_NEAR(wk.P_Ao(), 100.0 * (p.R_d + p.R_p), 1e-9 * wk.P_Ao());
}

TEST(Windkessel, StartUpPhases) {
  const WindkesselParams p;
  const double p0 = 21.06 * kMmHg, pmin = 2.47 * kMmHg, pwk0 = 94.0 * kMmHg;
  RcrWindkessel wk(p, p0, pmin);
  EXPECT_DOUBLE_EQ(wk.P_Ao(), p0);  // construction: P_Ao = P_LV table value at index 0
  EXPECT_DOUBLE_EQ(wk.P_Wk(), pwk0);
  // phase 1 (t_n < 0.02): P_Ao = P_LV(t_n), whatever the flow
  wk.update(0.01, 1e-3, 50.0, 9.3 * kMmHg);
  EXPECT_DOUBLE_EQ(wk.P_Ao(), 9.3 * kMmHg);
  // phase 2: at t_n = 0.02 the ramp is P_min; at 0.11 half-way; plus (R_p + R_d) Q
  wk.update(0.02, 1e-3, 0.0, 0.0);
  EXPECT_NEAR(wk.P_Ao(), pmin, 1e-9 * pmin);
  wk.update(0.11, 1e-3, 10.0, 0.0);
  EXPECT_NEAR(wk.P_Ao(), 0.5 * (pmin + pwk0) + (p.R_p + p.R_d) * 10.0, 1e-6);
  EXPECT_DOUBLE_EQ(wk.P_Wk(), pwk0);  // untouched during the ramp
  // phase 3: the first RCR step starts from P_Wk0 and drops the distal part of R Q
  wk.update(0.2, 1e-3, 10.0, 0.0);
  const double c_dt = p.C / 1e-3;
  const double pwk1 = (c_dt * pwk0 + 10.0) / (c_dt + 1.0 / p.R_d);
  EXPECT_NEAR(wk.P_Wk(), pwk1, 1e-9 * pwk1);
  EXPECT_NEAR(wk.P_Ao(), pwk1 + p.R_p * 10.0, 1e-9 * pwk1);
}

TEST(Windkessel, StateRoundTrip) {
  const WindkesselParams p;
  RcrWindkessel a(p, 1.0, 2.0), b(p, 0.0, 0.0);
  for (int i = 0; i < 300; ++i) a.update(i * 1e-3, 1e-3, 80.0 + i, 0.0);
  b.restore(a.state());
  a.update(0.3, 1e-3, 70.0, 0.0);
  b.update(0.3, 1e-3, 70.0, 0.0);
  EXPECT_EQ(a.P_Wk(), b.P_Wk());
  EXPECT_EQ(a.P_Ao(), b.P_Ao());
  EXPECT_THROW(b.restore({1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace hv::fsi::aortic
