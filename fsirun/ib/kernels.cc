#include "fsirun/ib/kernels.h"

#include <cmath>
#include <stdexcept>

namespace hv::fsi::ib {

namespace {
// The reference formulas, written exactly as in fsi-spec.md §4.5 (the inline stencil in
// kernels.h folds the constants; the tests compare the two).
const double kK5 = (38.0 - std::sqrt(69.0)) / 60.0;

double psi5(double s) {
  const double K = kK5;
  const double s2 = s * s, s4 = s2 * s2, s6 = s4 * s2;
  const double disc = 3123.0 - 6840.0 * K + 3600.0 * K * K - 12440.0 * s2 + 25680.0 * K * s2 -
                      12600.0 * K * K * s2 + 8080.0 * s4 - 8400.0 * K * s4 - 1400.0 * s6;
  return (136.0 - 40.0 * K - 40.0 * s2 + std::sqrt(2.0) * std::sqrt(disc)) / 280.0;
}
}  // namespace

std::string kernel_name(Kernel k) { return k == Kernel::kIB4 ? "IB_4" : "IB_5"; }

Kernel kernel_from_name(const std::string& name) {
  if (name == "IB_4") return Kernel::kIB4;
  if (name == "IB_5") return Kernel::kIB5;
  throw std::invalid_argument("unknown IB kernel '" + name + "' (expected IB_4 or IB_5)");
}

double ib5_second_moment() { return kK5; }

double phi_ib4(double r) {
  const double a = std::fabs(r);
  if (a <= 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
  if (a <= 2.0) {
    // -7 + 12a - 4a^2 >= 0 on [1, 2]; guard round-off at the ends.
    const double d = std::max(0.0, -7.0 + 12.0 * a - 4.0 * a * a);
    return (5.0 - 2.0 * a - std::sqrt(d)) / 8.0;
  }
  return 0.0;
}

double phi_ib5(double r) {
  const double K = kK5;
  const double a = std::fabs(r);
  if (a <= 0.5) return psi5(a);
  if (a <= 1.5) {
    const double s = a - 1.0;
    return (4.0 - 4.0 * psi5(s) - K - 4.0 * s + 3.0 * K * s - s * s + s * s * s) / 6.0;
  }
  if (a <= 2.5) {
    const double s = a - 2.0;
    return (-2.0 + 2.0 * psi5(s) + 2.0 * K + s - 3.0 * K * s + 2.0 * s * s - s * s * s) / 12.0;
  }
  return 0.0;
}

double phi(Kernel k, double r) { return k == Kernel::kIB4 ? phi_ib4(r) : phi_ib5(r); }

}  // namespace hv::fsi::ib
