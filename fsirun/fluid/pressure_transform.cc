#include "fsirun/fluid/pressure_transform.h"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "fsirun/fluid/deterministic_sum.h"

namespace hv::fsi {

std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

void fftw_init_threads_once() {
  static bool done = false;
  if (!done) {
    fftw_init_threads();
    done = true;
  }
}

namespace {

fftw_r2r_kind forward_kind(AxisBc b) {
  switch (b) {
    case AxisBc::kPeriodic:
      return FFTW_R2HC;
    case AxisBc::kNeumannNeumann:
      return FFTW_REDFT10;
    case AxisBc::kDirichletDirichlet:
      return FFTW_RODFT10;
    case AxisBc::kNeumannDirichlet:
      return FFTW_REDFT11;
    case AxisBc::kDirichletNeumann:
      return FFTW_RODFT11;
  }
  return FFTW_R2HC;
}

fftw_r2r_kind backward_kind(AxisBc b) {
  switch (b) {
    case AxisBc::kPeriodic:
      return FFTW_HC2R;
    case AxisBc::kNeumannNeumann:
      return FFTW_REDFT01;
    case AxisBc::kDirichletDirichlet:
      return FFTW_RODFT01;
    case AxisBc::kNeumannDirichlet:
      return FFTW_REDFT11;
    case AxisBc::kDirichletNeumann:
      return FFTW_RODFT11;
  }
  return FFTW_HC2R;
}

// theta_k of the 1-D transform basis, see the header.
double theta(AxisBc b, int k, int n) {
  const double pi = 3.14159265358979323846;
  switch (b) {
    case AxisBc::kPeriodic: {
      const int f = k <= n / 2 ? k : n - k;
      return 2.0 * pi * f / n;
    }
    case AxisBc::kNeumannNeumann:
      return pi * k / n;
    case AxisBc::kDirichletDirichlet:
      return pi * (k + 1) / n;
    default:
      return pi * (k + 0.5) / n;
  }
}

}  // namespace

TransformPoisson::TransformPoisson(std::array<int, 3> n, double h, std::array<AxisBc, 3> bc,
                                   bool regularize_zero_mode, bool planner_measure, bool type4)
    : n_(n), bc_(bc) {
  double norm = 1.0;
  bool any_zero = true;
  double lmin = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    lambda_[a].resize(n[a]);
    for (int k = 0; k < n[a]; ++k)
      lambda_[a][k] = (2.0 - 2.0 * std::cos(theta(bc[a], k, n[a]))) / (h * h);
    norm *= bc[a] == AxisBc::kPeriodic ? n[a] : 2.0 * n[a];
    const bool zero_here = bc[a] == AxisBc::kPeriodic || bc[a] == AxisBc::kNeumannNeumann;
    any_zero = any_zero && zero_here;
    // The smallest nonzero 3-D eigenvalue is the smallest nonzero 1-D one (others at their 0).
    if (n[a] > 1 || !zero_here)
      lmin = std::min(lmin, zero_here ? lambda_[a][n[a] > 1 ? 1 : 0] : lambda_[a][0]);
  }
  scale_ = 1.0 / norm;
  // s / lambda per mode, evaluated as the solves did (lambda_x + (lambda_y + lambda_z)).
  sinv_.resize(size_t(n[0]) * n[1] * n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) {
      const double lyz = lambda_[1][j] + lambda_[2][k];
      double* row = sinv_.data() + (size_t(k) * n[1] + j) * n[0];
      for (int i = 0; i < n[0]; ++i) row[i] = scale_ / (lambda_[0][i] + lyz);
    }
  singular_ = any_zero;
  zero_mode_inverse_ =
      (singular_ && regularize_zero_mode && std::isfinite(lmin)) ? 1.0 / lmin : 0.0;

  const size_t total = size_t(n[0]) * n[1] * n[2];
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_init_threads_once();
  fftw_plan_with_nthreads(use_threads(total) ? omp_get_max_threads() : 1);
  buf_ = fftw_alloc_real(total);
  if (!buf_) throw std::bad_alloc();
  const unsigned flags = planner_measure ? FFTW_MEASURE : FFTW_ESTIMATE;
  bool all_type4 = type4 && Type4Transform3D::supported(n);
  for (int a = 0; a < 3; ++a)
    all_type4 =
        all_type4 && (bc[a] == AxisBc::kNeumannDirichlet || bc[a] == AxisBc::kDirichletNeumann);
  if (all_type4) {
    fftw_plan_with_nthreads(1);  // the line plans run inside the transform's own threads
    type4_ = std::make_unique<Type4Transform3D>(
        n,
        std::array<bool, 3>{bc[0] == AxisBc::kDirichletNeumann, bc[1] == AxisBc::kDirichletNeumann,
                            bc[2] == AxisBc::kDirichletNeumann},
        planner_measure);
    return;
  }
  // FFTW is row-major: the last dimension is the fastest, so (nz, ny, nx) with kinds (z, y, x).
  forward_ = fftw_plan_r2r_3d(n[2], n[1], n[0], buf_, buf_, forward_kind(bc[2]),
                              forward_kind(bc[1]), forward_kind(bc[0]), flags);
  backward_ = fftw_plan_r2r_3d(n[2], n[1], n[0], buf_, buf_, backward_kind(bc[2]),
                               backward_kind(bc[1]), backward_kind(bc[0]), flags);
  if (!forward_ || !backward_)
    throw std::runtime_error("FFTW could not plan the Poisson transforms");
}

bool import_fftw_wisdom(const std::string& path) {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_init_threads_once();  // threaded plans in the wisdom need the threads layer first
  return fftw_import_wisdom_from_filename(path.c_str()) != 0;
}

std::string export_fftw_wisdom() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  char* w = fftw_export_wisdom_to_string();
  if (!w) return {};
  std::string s(w);
  fftw_free(w);
  return s;
}

std::vector<double> TransformPoisson::eigenvectors(int a) const {
  const int n = n_[a];
  const double pi = 3.14159265358979323846;
  std::vector<double> psi(size_t(n) * n);
  for (int k = 0; k < n; ++k) {
    const double th = theta(bc_[a], k, n);
    double norm2 = 0.0;
    for (int i = 0; i < n; ++i) {
      double v;
      switch (bc_[a]) {
        case AxisBc::kPeriodic: {
          const int f = k <= n / 2 ? k : n - k;
          v = k <= n / 2 ? std::cos(2 * pi * f * i / n) : std::sin(2 * pi * f * i / n);
          break;
        }
        case AxisBc::kNeumannNeumann:
        case AxisBc::kNeumannDirichlet:
          v = std::cos(th * (i + 0.5));
          break;
        default:
          v = std::sin(th * (i + 0.5));
          break;
      }
      psi[size_t(k) * n + i] = v;
      norm2 += v * v;
    }
    const double s = 1.0 / std::sqrt(norm2);
    for (int i = 0; i < n; ++i) psi[size_t(k) * n + i] *= s;
  }
  return psi;
}

TransformPoisson::~TransformPoisson() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  type4_.reset();
  if (forward_) fftw_destroy_plan(static_cast<fftw_plan>(forward_));
  if (backward_) fftw_destroy_plan(static_cast<fftw_plan>(backward_));
  fftw_free(buf_);
}

void TransformPoisson::solve(const double* b, double* x) {
  forward_scaled(b);
  backward(x);
}

void TransformPoisson::forward_unscaled(const double* b) {
  if (singular_) throw std::logic_error("TransformPoisson::forward_unscaled: singular operator");
  transform_forward(b);
}

void TransformPoisson::transform_forward(const double* b) {
  const size_t total = size_t(n_[0]) * n_[1] * n_[2];
  if (type4_) {
    type4_->execute(b, buf_);  // out of place: no copy
  } else {
    if (b != buf_) std::memcpy(buf_, b, total * sizeof(double));
    fftw_execute(static_cast<fftw_plan>(forward_));
  }
}

void TransformPoisson::forward_scaled(const double* b) {
  const bool par = use_threads(size_t(n_[0]) * n_[1] * n_[2]);
  const int nx = n_[0], ny = n_[1], nz = n_[2];
  transform_forward(b);
  // Divide by the eigenvalue of each mode: xhat = bhat / lambda.
  const double s = scale_;
  const double zero_mode = buf_[0];
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const size_t r = (size_t(k) * ny + j) * nx;
      double* row = buf_ + r;
      const double* si = sinv_.data() + r;
      for (int i = 0; i < nx; ++i) row[i] *= si[i];  // s / lambda
    }
  // The zero mode of a singular operator: 0 (mean-free x) or regularised by 1/lambda_min.
  if (singular_) buf_[0] = zero_mode * s * zero_mode_inverse_;
}

void TransformPoisson::backward(double* x) {
  const size_t total = size_t(n_[0]) * n_[1] * n_[2];
  if (type4_) {
    type4_->execute(buf_, x);  // out of place: no copy (buf_ is left as it was when x != buf_)
    return;
  }
  fftw_execute(static_cast<fftw_plan>(backward_));
  if (x != buf_) std::memcpy(x, buf_, total * sizeof(double));
}

std::vector<double> TransformPoisson::transform_matrix(int a, bool forward) const {
  const int n = n_[a];
  std::vector<double> m(size_t(n) * n);
  double* v = fftw_alloc_real(size_t(n));
  if (!v) throw std::bad_alloc();
  fftw_plan p;
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_plan_with_nthreads(1);
    p = fftw_plan_r2r_1d(n, v, v, forward ? forward_kind(bc_[a]) : backward_kind(bc_[a]),
                         FFTW_ESTIMATE);
  }
  if (!p) {
    fftw_free(v);
    throw std::runtime_error("FFTW could not plan a 1-D transform");
  }
  for (int j = 0; j < n; ++j) {
    std::fill(v, v + n, 0.0);
    v[j] = 1.0;
    fftw_execute(p);
    for (int k = 0; k < n; ++k) m[size_t(k) * n + j] = v[k];
  }
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_destroy_plan(p);
  }
  fftw_free(v);
  return m;
}

}  // namespace hv::fsi
