#include "fsirun/fluid/guard_scan.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>

#include "fsirun/fluid/cpu_features.h"
#include "fsirun/fluid/deterministic_sum.h"

namespace hv::fsi {

namespace {

// m = max(m, |x|) keeps m when x is NaN (max(NaN, m) is m in both paths), which
// z = sum x * 0 catches.
void scan_scalar(const double* a, size_t n, double& max_abs, double& zero_sum) {
  double m = max_abs, z = zero_sum;
  for (size_t i = 0; i < n; ++i) {
    m = std::max(m, std::abs(a[i]));
    z += a[i] * 0.0;
  }
  max_abs = m, zero_sum = z;
}

__attribute__((target("avx2"), always_inline)) inline void scan4(__m256d& m, __m256d& z,
                                                                 const double* p, __m256d sign,
                                                                 __m256d zero) {
  const __m256d x = _mm256_loadu_pd(p);
  m = _mm256_max_pd(_mm256_andnot_pd(sign, x), m);  // the second operand where x is NaN
  z = _mm256_add_pd(z, _mm256_mul_pd(x, zero));
}

__attribute__((target("avx2"))) void scan_avx2(const double* a, size_t n, double& max_abs,
                                               double& zero_sum) {
  const __m256d sign = _mm256_set1_pd(-0.0), zero = _mm256_setzero_pd();
  // Four independent max and sum chains (one chain is bound by the max's latency).
  __m256d m0 = _mm256_set1_pd(max_abs), m1 = m0, m2 = m0, m3 = m0, z0 = zero, z1 = zero, z2 = zero,
          z3 = zero;
  size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    scan4(m0, z0, a + i, sign, zero);
    scan4(m1, z1, a + i + 4, sign, zero);
    scan4(m2, z2, a + i + 8, sign, zero);
    scan4(m3, z3, a + i + 12, sign, zero);
  }
  for (; i + 4 <= n; i += 4) scan4(m0, z0, a + i, sign, zero);
  const __m256d m = _mm256_max_pd(_mm256_max_pd(m0, m1), _mm256_max_pd(m2, m3));
  const __m256d z = _mm256_add_pd(_mm256_add_pd(z0, z1), _mm256_add_pd(z2, z3));
  alignas(32) double ml[4], zl[4];
  _mm256_store_pd(ml, m);
  _mm256_store_pd(zl, z);
  double mm = std::max(std::max(ml[0], ml[1]), std::max(ml[2], ml[3]));
  double zz = zero_sum + ((zl[0] + zl[1]) + (zl[2] + zl[3]));
  scan_scalar(a + i, n - i, mm, zz);
  max_abs = mm, zero_sum = zz;
}

const bool g_avx2 = cpu_has_avx2();

}  // namespace

void guard_scan_row(const double* a, size_t n, double& max_abs, double& zero_sum) {
  if (g_avx2)
    scan_avx2(a, n, max_abs, zero_sum);
  else
    scan_scalar(a, n, max_abs, zero_sum);
}

GuardScan guard_scan(const double* a, size_t n) {
  constexpr size_t kChunk = 4096;
  const long chunks = long((n + kChunk - 1) / kChunk);
  double m = 0.0, z = 0.0;
#pragma omp parallel for schedule(static) if (use_threads(n)) reduction(max : m) reduction(+ : z)
  for (long c = 0; c < chunks; ++c) {
    const size_t lo = size_t(c) * kChunk;
    guard_scan_row(a + lo, std::min(kChunk, n - lo), m, z);
  }
  GuardScan s;
  s.max_abs = m;
  s.zero_sum = z;
  return s;
}

}  // namespace hv::fsi
