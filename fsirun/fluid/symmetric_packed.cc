#include "fsirun/fluid/symmetric_packed.h"

#include <immintrin.h>

#include <stdexcept>

#include "fsirun/fluid/cpu_features.h"

namespace hv::fsi {

namespace {

// Row i of the packed triangle against x: y[0, i) += a x_i (the upper part of column i) and
// the returned dot product a . x[0, i), both over j < i, in four lanes l = j mod 4 summed as
// (l0 + l1) + (l2 + l3) (lane l's terms in increasing j). The scalar path keeps the same
// lanes and order.
inline double row_scalar(const double* a, const double* x, double xi, double* y, size_t i) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  size_t j = 0;
  for (; j + 4 <= i; j += 4)
    for (int l = 0; l < 4; ++l) {
      s[l] += a[j + l] * x[j + l];
      y[j + l] += a[j + l] * xi;
    }
  for (; j < i; ++j) {
    s[j % 4] += a[j] * x[j];
    y[j] += a[j] * xi;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

void multiply_scalar(const double* p, size_t n, const double* x, double* y) {
  for (size_t i = 0; i < n; ++i) y[i] = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double* a = p + i * (i + 1) / 2;
    const double dot = row_scalar(a, x, x[i], y, i);
    y[i] += dot + a[i] * x[i];
  }
}

__attribute__((target("avx2"))) void multiply_avx2(const double* p, size_t n, const double* x,
                                                   double* y) {
  for (size_t i = 0; i < n; ++i) y[i] = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double* a = p + i * (i + 1) / 2;
    const double xi = x[i];
    const __m256d xv = _mm256_set1_pd(xi);
    __m256d s = _mm256_setzero_pd();
    size_t j = 0;
    for (; j + 4 <= i; j += 4) {
      const __m256d av = _mm256_loadu_pd(a + j);
      s = _mm256_add_pd(s, _mm256_mul_pd(av, _mm256_loadu_pd(x + j)));
      _mm256_storeu_pd(y + j, _mm256_add_pd(_mm256_loadu_pd(y + j), _mm256_mul_pd(av, xv)));
    }
    alignas(32) double sl[4];
    _mm256_store_pd(sl, s);
    for (; j < i; ++j) {
      sl[j % 4] += a[j] * x[j];
      y[j] += a[j] * xi;
    }
    const double dot = (sl[0] + sl[1]) + (sl[2] + sl[3]);
    y[i] += dot + a[i] * xi;
  }
}

double lane_dot_scalar(const double* a, const double* x, size_t n) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  size_t j = 0;
  for (; j + 4 <= n; j += 4)
    for (int l = 0; l < 4; ++l) s[l] += a[j + l] * x[j + l];
  for (; j < n; ++j) s[j % 4] += a[j] * x[j];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

__attribute__((target("avx2"))) double lane_dot_avx2(const double* a, const double* x, size_t n) {
  __m256d s = _mm256_setzero_pd();
  size_t j = 0;
  for (; j + 4 <= n; j += 4)
    s = _mm256_add_pd(s, _mm256_mul_pd(_mm256_loadu_pd(a + j), _mm256_loadu_pd(x + j)));
  alignas(32) double sl[4];
  _mm256_store_pd(sl, s);
  for (; j < n; ++j) sl[j % 4] += a[j] * x[j];
  return (sl[0] + sl[1]) + (sl[2] + sl[3]);
}

bool g_avx2 = cpu_has_avx2();

}  // namespace

SymmetricPacked::SymmetricPacked(const Eigen::MatrixXd& a) : n_(size_t(a.rows())) {
  if (a.rows() != a.cols()) throw std::invalid_argument("SymmetricPacked: matrix is not square");
  p_.resize(n_ * (n_ + 1) / 2);
  for (size_t i = 0; i < n_; ++i)
    for (size_t j = 0; j <= i; ++j) p_[i * (i + 1) / 2 + j] = a(long(i), long(j));
}

void SymmetricPacked::multiply(const double* x, double* y) const {
  if (g_avx2)
    multiply_avx2(p_.data(), n_, x, y);
  else
    multiply_scalar(p_.data(), n_, x, y);
}

double lane_dot(const double* a, const double* x, size_t n) {
  return g_avx2 ? lane_dot_avx2(a, x, n) : lane_dot_scalar(a, x, n);
}

void SymmetricPacked::set_vector_path_for_tests(bool on) { g_avx2 = on && cpu_has_avx2(); }

}  // namespace hv::fsi
