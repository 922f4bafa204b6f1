#include "common/memory_bandwidth.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

namespace hv {

TriadBandwidth measure_triad_bandwidth(int threads, double budget_s, size_t array_bytes) {
  const size_t n = std::max<size_t>(array_bytes / sizeof(double), 1024);
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  const long ln = long(n);
  // First touch by the threads that will stream them (page placement).
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < ln; ++i) a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;
  const double s = 0.5;
  std::vector<double> rates;
  const auto start = std::chrono::steady_clock::now();
  while (rates.size() < 3 ||
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
             budget_s) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long i = 0; i < ln; ++i) a[i] = b[i] + s * c[i];  // the triad
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(24.0 * double(n) / std::max(dt, 1e-9));
    std::swap(a, b);  // keep the compiler from dropping repeated identical passes
    if (rates.size() > 1000) break;
  }
  TriadBandwidth r;
  r.passes = int(rates.size());
  r.threads = threads;
  r.array_bytes = n * sizeof(double);
  std::sort(rates.begin(), rates.end());
  r.bytes_per_s = rates.back();
  r.median_bytes_per_s = rates[rates.size() / 2];
  return r;
}

}  // namespace hv
