// Reductions whose result depends only on the thread count: each thread sums its static
// chunk, the partial sums are added in thread order (an OpenMP reduction clause may combine
// them in any order, which breaks bit-identical reruns).
#pragma once

#include <omp.h>

#include <array>
#include <cstddef>

namespace hv::fsi {

inline constexpr int kMaxThreads = 256;

// Loops over fewer items than this run on one thread: on small grids an OpenMP fork/join
// costs more than the loop (on a 128-cell box 25 times more). Depends only on the size, so
// results stay
// reproducible for a given thread count.
inline constexpr size_t kMinItemsForThreads = 32768;
inline bool use_threads(size_t items) { return items >= kMinItemsForThreads; }

// sum_i a[i] * b[i]
inline double deterministic_dot(const double* a, const double* b, size_t n) {
  std::array<double, kMaxThreads> part{};
  int used = 1;
  const bool par = use_threads(n);
#pragma omp parallel if (par)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
    used = nt;
    const size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    double s = 0.0;
    for (size_t i = lo; i < hi; ++i) s += a[i] * b[i];
    part[t] = s;
  }
  double s = 0.0;
  for (int t = 0; t < used; ++t) s += part[t];
  return s;
}

inline double deterministic_sum(const double* a, size_t n) {
  std::array<double, kMaxThreads> part{};
  int used = 1;
  const bool par = use_threads(n);
#pragma omp parallel if (par)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
    used = nt;
    const size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    double s = 0.0;
    for (size_t i = lo; i < hi; ++i) s += a[i];
    part[t] = s;
  }
  double s = 0.0;
  for (int t = 0; t < used; ++t) s += part[t];
  return s;
}

}  // namespace hv::fsi
