#include "fsirun/aortic/lv_waveform.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/errors.h"
#include "common/units.h"

namespace hv::fsi::aortic {

std::vector<std::pair<double, double>> LvWaveformParams::reference_knots() {
  // Yellin, beat 1 (lv_la_aorta_pressures.m at 8e666fd), t in s, P in mmHg.
  return {{0.00, 0.0},  {0.02, -4.0},  {0.06, 2.0},   {0.40, 6.0},
          {0.53, 14.0}, {0.58, 120.0}, {0.75, 130.0}, {0.80, 8.0}};
}

namespace {

// The normalized cos^2 bump of radius r: w(s) = (1/h)(2/pi) cos^2(s/h), h = 2r/pi.
double cos2_bump(double s, double r) {
  if (std::abs(s) > r) return 0.0;
  const double h = 2.0 * r / units::kPi;
  const double c = std::cos(s / h);
  return (2.0 / (units::kPi * h)) * c * c;
}

// Forward real DFT X_j = sum_m x_m exp(-2 pi i j m / M), j = 0..M/2, by FFTW.
std::vector<std::complex<double>> real_dft(std::vector<double> x) {
  const int m = int(x.size());
  std::vector<std::complex<double>> out(m / 2 + 1);
  fftw_plan plan =
      fftw_plan_dft_r2c_1d(m, x.data(), reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
  if (!plan) throw std::runtime_error("lv_waveform: FFTW plan failed");
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  return out;
}

}  // namespace

LvWaveform::LvWaveform(const LvWaveformParams& p) : cycle_s_(p.cycle_s) {
  knots_ = p.knots.empty() ? LvWaveformParams::reference_knots() : p.knots;
  if (knots_.size() < 2) throw std::invalid_argument("lv_waveform: need at least two knots");
  build_coefficients(p);
}

double LvWaveform::knots_mmHg(double t) const {
  // Periodic piecewise-linear interpolation through the knots (times in [0, T]).
  const double T = cycle_s_;
  double tau = std::fmod(t, T);
  if (tau < 0) tau += T;
  const size_t n = knots_.size();
  // Interval [k_i, k_{i+1}] containing tau, wrapping the last knot to the first + T.
  for (size_t i = 0; i + 1 < n; ++i) {
    const auto& [t0, p0] = knots_[i];
    const auto& [t1, p1] = knots_[i + 1];
    if (tau >= t0 && tau < t1) return p0 + (p1 - p0) * (tau - t0) / (t1 - t0);
  }
  // Before the first knot or after the last: the wrap-around segment.
  const double tl = knots_.back().first, pl = knots_.back().second;
  const double tf = knots_.front().first + T, pf = knots_.front().second;
  if (tf - tl <= 0) return pl;
  double x = tau < knots_.front().first ? tau + T : tau;
  return pl + (pf - pl) * (x - tl) / (tf - tl);
}

void LvWaveform::build_coefficients(const LvWaveformParams& p) {
  const double T = cycle_s_;
  const int M = int(std::llround(T / p.sample_dt_s));  // samples per cycle (160000)
  const double dtq = T / M;
  if (p.n_coefficients < 2 || p.n_coefficients > M / 2)
    throw std::invalid_argument("lv_waveform: n_coefficients out of range");

  // 1. samples of the knot curve v_m = v(m dt_q)
  std::vector<double> v(M);
  for (int m = 0; m < M; ++m) v[m] = knots_mmHg(m * p.sample_dt_s);

  // 2. y = v (circular *) k, with k_d = dt_q w((d + lag) dt_q), d signed in (-M/2, M/2]:
  //    y_m = sum_j v_j k_{m-j} = dt_q sum_j v_j w(t_j - t_m - lag dt_q)  (w even).
  std::vector<std::complex<double>> Y;
  const auto V = real_dft(v);
  if (p.smoothing_radius_s > 0) {
    std::vector<double> k(M, 0.0);
    const double lag = p.reference_lag ? 1.0 : 0.0;
    for (int d = 0; d < M; ++d) {
      const int ds = d <= M / 2 ? d : d - M;
      k[d] = dtq * cos2_bump((ds + lag) * dtq, p.smoothing_radius_s);
    }
    const auto K = real_dft(std::move(k));
    Y.resize(V.size());
    for (size_t j = 0; j < V.size(); ++j) Y[j] = V[j] * K[j];
  } else {
    Y = V;
  }

  // 3. rectangle rule: a0 = Y_0/M, a_j = (2/M) Re Y_j, b_j = -(2/M) Im Y_j.
  const int n = p.n_coefficients;
  a0_ = Y[0].real() / M;
  a_.assign(n + 1, 0.0);
  b_.assign(n + 1, 0.0);
  for (int j = 1; j <= n; ++j) {
    a_[j] = 2.0 * Y[j].real() / M;
    b_[j] = -2.0 * Y[j].imag() / M;
  }
}

double LvWaveform::series_mmHg(double t) const {
  // P(t) = a0 + sum_{j=1}^{n-1} a_j cos(j w t) + b_j sin(j w t), w = 2 pi / L, by the
  // angle-addition recurrence (cos, sin of j w t from those of w t).
  const int nh = int(a_.size()) - 2;
  const double wt = 2.0 * units::kPi * t / cycle_s_;
  const double c1 = std::cos(wt), s1 = std::sin(wt);
  double c = c1, s = s1, sum = a0_;
  for (int j = 1; j <= nh; ++j) {
    sum += a_[j] * c + b_[j] * s;
    const double cn = c * c1 - s * s1;
    s = s * c1 + c * s1;
    c = cn;
  }
  return sum;
}

void LvWaveform::tabulate(double dt) {
  if (!(dt > 0)) throw std::invalid_argument("lv_waveform: dt must be > 0");
  // N_times = floor(L/dt); the tiny relative slack keeps L/dt = 40000 (dt 2e-5) from
  // rounding down to 39999 (the reference's plain floor would; at dt 6e-6 no difference).
  const size_t n = size_t(std::floor(cycle_s_ / dt * (1.0 + 1e-12)));
  table_.assign(n, 0.0);
  table_dt_ = dt;
  double t = 0.0;  // accumulated by repeated addition, as the reference does
  for (size_t k = 0; k < n; ++k) {
    table_[k] = series_mmHg(t);
    t += dt;
  }
}

size_t LvWaveform::table_index(double t) const {
  const double T = cycle_s_;
  double tau = std::fmod(t, T);
  if (tau < 0) tau += T;
  const double x = std::floor(tau * (cycle_s_ / T) / table_dt_);
  return size_t(x) % table_.size();
}

std::string LvWaveform::coefficient_file_text() const {
  std::ostringstream os;
  os.precision(17);
  os << (a_.size() - 1) << "\n" << cycle_s_ << "\n" << a0_ << "\n";
  for (size_t j = 1; j < a_.size(); ++j) os << a_[j] << " " << b_[j] << "\n";
  return os.str();
}

std::vector<std::pair<double, double>> read_pressure_table_csv(const std::string& path,
                                                               double cycle_s) {
  std::ifstream in(path);
  if (!in) throw InputError(located(path, 0, "cannot open the pressure table"));
  std::string line;
  int lineno = 0;
  int col_t = -1, col_p = -1;
  std::vector<std::pair<double, double>> out;
  auto split = [](const std::string& s) {
    std::vector<std::string> f;
    std::stringstream ss(s);
    std::string x;
    while (std::getline(ss, x, ',')) {
      x.erase(0, x.find_first_not_of(" \t\r"));
      x.erase(x.find_last_not_of(" \t\r") + 1);
      f.push_back(x);
    }
    return f;
  };
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    auto f = split(line);
    if (col_t < 0) {
      for (size_t i = 0; i < f.size(); ++i) {
        if (f[i] == "t_s") col_t = int(i);
        if (f[i] == "P_mmHg") col_p = int(i);
      }
      if (col_t < 0 || col_p < 0)
        throw InputError(located(path, lineno, "header must name the columns t_s and P_mmHg"));
      continue;
    }
    if (int(f.size()) <= std::max(col_t, col_p))
      throw InputError(located(path, lineno, "too few columns"));
    double t, p;
    try {
      size_t u1 = 0, u2 = 0;
      t = std::stod(f[col_t], &u1);
      p = std::stod(f[col_p], &u2);
      if (u1 != f[col_t].size() || u2 != f[col_p].size()) throw std::invalid_argument("x");
    } catch (const std::exception&) {
      throw InputError(located(path, lineno, "not a number"));
    }
    if (!std::isfinite(t) || !std::isfinite(p))
      throw InputError(located(path, lineno, "non-finite value"));
    if (t < 0 || t > cycle_s) throw InputError(located(path, lineno, "t_s outside [0, cycle_s]"));
    if (!out.empty() && t <= out.back().first)
      throw InputError(located(path, lineno, "t_s must increase strictly"));
    out.emplace_back(t, p);
  }
  if (col_t < 0) throw InputError(located(path, lineno, "empty pressure table"));
  if (out.size() < 2) throw InputError(located(path, lineno, "need at least two rows"));
  return out;
}

}  // namespace hv::fsi::aortic
