// Left-ventricular pressure P_LV(t) at the inlet (fsi-spec.md §2.2).
//
// Recipe (the reference's pressure_curves/lv_la_aorta_pressures.m at 8e666fd):
//   1. knots (t_s, P_mmHg) joined by straight lines, periodic with the cycle T = 0.8 s;
//   2. sampled at t_m = m dt_q (dt_q = 5e-6 s, m < T/dt_q) and smoothed with the normalized
//      cos^2 bump of radius r = 0.05 s:  w(s) = (1/h)(2/pi) cos^2(s/h), |s| <= r, h = 2r/pi,
//      as the Riemann sum y_m = dt_q sum_j v_j w(t_j - t_m - dt_q) (Matlab conv 'same' with
//      an even kernel: a one-sample lag, kept because the check values include it);
//   3. rectangle-rule Fourier coefficients on L = T:
//        a0 = (1/L) sum y dt_q,  a_j = (2/L) sum y cos(2 pi j t/L) dt_q,  b_j = (2/L) sum y sin(..)
//        dt_q
//      for j = 1..n (n = 600). Step 3 of a periodic circular convolution is exactly
//      (1/M) DFT(v) DFT(kernel), so the coefficients come from two FFTW r2c transforms;
//   4. the reference reader keeps j = 1..n-1 (599 harmonics):
//        P(t) = a0 + sum_{j=1}^{n-1} a_j cos(2 pi j t/L) + b_j sin(2 pi j t/L).
// The driver uses the reference's lookup table (tabulate(dt), table_mmHg(t)): values at
// t_k = k dt (t accumulated by repeated addition) for k < floor(L/dt), looked up at
// floor((t mod T) L/T / dt) mod N_times.
// A user table (CSV columns t_s,P_mmHg) replaces the knots and goes through the same recipe.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hv {
class ParamMap;
}

namespace hv::fsi::aortic {

struct LvWaveformParams {
  double cycle_s = 0.8;              // T (and L)
  double sample_dt_s = 5e-6;         // dt_q of the quadrature
  double smoothing_radius_s = 0.05;  // radius of the cos^2 bump (0: no smoothing)
  int n_coefficients = 600;          // n in the file; n-1 harmonics are used
  bool reference_lag = true;         // keep the one-sample lag of the Matlab convolution
  std::vector<std::pair<double, double>> knots;  // (t_s, P_mmHg); empty = reference knots
  std::string table_csv;  // a user table instead of the knots (informational)

  static std::vector<std::pair<double, double>> reference_knots();
  // Reads section `lv_pressure:` (keys: circulation_params.h); `table_csv` is resolved
  // against the YAML file's folder and loaded by CirculationParams::from_params.
  static LvWaveformParams from_params(hv::ParamMap& m);
};

// Reads a CSV with header "t_s,P_mmHg" (more columns ignored); '#' lines are comments.
// Times must be strictly increasing, within [0, cycle_s), every value finite.
// Errors: hv::InputError "file:line: what".
std::vector<std::pair<double, double>> read_pressure_table_csv(const std::string& path,
                                                               double cycle_s);

class LvWaveform {
 public:
  explicit LvWaveform(const LvWaveformParams& p);

  // Fourier coefficients (mmHg), b[0] and a[0] unused (a0 is separate); size n+1.
  double a0() const { return a0_; }
  const std::vector<double>& a() const { return a_; }
  const std::vector<double>& b() const { return b_; }
  int harmonics_used() const { return int(a_.size()) - 2; }  // n - 1
  double cycle_s() const { return cycle_s_; }

  // The truncated series at time t (any t; periodic), mmHg.
  double series_mmHg(double t) const;
  // The piecewise-linear knot curve at time t, mmHg (before smoothing).
  double knots_mmHg(double t) const;

  // The reference's table for simulation step dt; then table lookups.
  void tabulate(double dt);
  bool tabulated() const { return !table_.empty(); }
  double table_dt() const { return table_dt_; }
  size_t table_size() const { return table_.size(); }
  double table_at_index(size_t k) const { return table_[k % table_.size()]; }
  // floor(((t mod T) L/T)/dt) mod N_times (offset 0).
  size_t table_index(double t) const;
  double table_mmHg(double t) const { return table_[table_index(t)]; }

  // The coefficient file of the reference (n, L, a0, then n lines "a_j b_j").
  std::string coefficient_file_text() const;

 private:
  void build_coefficients(const LvWaveformParams& p);
  double cycle_s_ = 0.8;
  std::vector<std::pair<double, double>> knots_;
  double a0_ = 0.0;
  std::vector<double> a_, b_;
  std::vector<double> table_;
  double table_dt_ = 0.0;
};

}  // namespace hv::fsi::aortic
