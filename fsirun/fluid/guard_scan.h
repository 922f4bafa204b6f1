// The per-step run guards' scan of a field: max |a[i]| and whether every value is finite, in
// one pass. max is order-independent and the finiteness sum is a sum of zeros (or NaN), so
// any split of the values over rows and threads gives the same result.
#pragma once

#include <cstddef>
#include <limits>

namespace hv::fsi {

struct GuardScan {
  double max_abs = 0.0;   // max |a[i]| over the finite values seen
  double zero_sum = 0.0;  // sum a[i] * 0: 0 exactly when every a[i] is finite, else NaN

  // max |a[i]|, or NaN when some value seen is NaN or infinite.
  double max_abs_or_nan() const {
    return zero_sum == 0.0 ? max_abs : std::numeric_limits<double>::quiet_NaN();
  }
  bool finite() const { return zero_sum == 0.0; }
};

// Adds a[0, n) to (max_abs, zero_sum). Four lanes with AVX2 where the CPU has it; both paths
// give the same result (max and a sum of zeros are exact).
void guard_scan_row(const double* a, size_t n, double& max_abs, double& zero_sum);

// The whole array (OpenMP over chunks for large arrays).
GuardScan guard_scan(const double* a, size_t n);

}  // namespace hv::fsi
