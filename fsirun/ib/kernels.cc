#include "fsirun/ib/kernels.h"

#include <cmath>
#include <stdexcept>

namespace hv::fsi::ib {

namespace {

const double kK5 = (38.0 - std::sqrt(69.0)) / 60.0;

// psi(s) of IB_5 (even in s).
// The radicand 3123 - 6840K + 3600K^2 + (-12440 + 25680K - 12600K^2) s^2 + (8080 - 8400K) s^4
// - 1400 s^6, with its K-dependent coefficients evaluated once.
const double kD0 = 3123.0 - 6840.0 * kK5 + 3600.0 * kK5 * kK5;
const double kD2 = -12440.0 + 25680.0 * kK5 - 12600.0 * kK5 * kK5;
const double kD4 = 8080.0 - 8400.0 * kK5;

inline double psi5(double s) {
  const double K = kK5;
  const double s2 = s * s;
  const double disc = kD0 + s2 * (kD2 + s2 * (kD4 - 1400.0 * s2));
  constexpr double kSqrt2 = 1.4142135623730951;
  return (136.0 - 40.0 * K - 40.0 * s2 + kSqrt2 * std::sqrt(disc)) * (1.0 / 280.0);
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

void stencil_weights(Kernel k, double s, Stencil1D& out) {
  if (k == Kernel::kIB4) {
    // Points floor(s)-1 .. floor(s)+2 at distances 1+r, r, 1-r, 2-r with r = s - floor(s) in
    // [0,1); all four closed forms share q = sqrt(1 + 4r - 4r^2).
    const double f = std::floor(s);
    const double r = s - f;
    const double q = std::sqrt(1.0 + 4.0 * r - 4.0 * r * r);
    out.first = int(f) - 1;
    out.width = 4;
    out.w[0] = (3.0 - 2.0 * r - q) * 0.125;  // phi(1 + r)
    out.w[1] = (3.0 - 2.0 * r + q) * 0.125;  // phi(r)
    out.w[2] = (1.0 + 2.0 * r + q) * 0.125;  // phi(1 - r)
    out.w[3] = (1.0 + 2.0 * r - q) * 0.125;  // phi(2 - r)
    out.w[4] = 0.0;
    return;
  }
  // IB_5: nearest point c = floor(s + 1/2), r = s - c in [-1/2, 1/2). Distances to the points
  // c-2..c+2 are r+2, r+1, |r|, 1-r, 2-r; in the outer branches s' = |dist| - (1 or 2) equals
  // +-r, and psi is even, so all five weights use psi(r).
  const double K = kK5;
  const double c = std::floor(s + 0.5);
  const double r = s - c;
  const double p = psi5(r);
  // phi at distance 1 + t with s' = t:  (4 - 4p - K - 4t + 3Kt - t^2 + t^3) / 6
  auto inner = [&](double t) {
    return (4.0 - 4.0 * p - K - 4.0 * t + 3.0 * K * t - t * t + t * t * t) * (1.0 / 6.0);
  };
  // phi at distance 2 + t with s' = t: (-2 + 2p + 2K + t - 3Kt + 2t^2 - t^3) / 12
  auto outer = [&](double t) {
    return (-2.0 + 2.0 * p + 2.0 * K + t - 3.0 * K * t + 2.0 * t * t - t * t * t) * (1.0 / 12.0);
  };
  out.first = int(c) - 2;
  out.width = 5;
  out.w[0] = outer(r);   // point c-2 at distance 2 + r  (r >= -1/2, so 2 + r >= 3/2)
  out.w[1] = inner(r);   // point c-1 at distance 1 + r
  out.w[2] = p;          // point c   at distance |r|
  out.w[3] = inner(-r);  // point c+1 at distance 1 - r
  out.w[4] = outer(-r);  // point c+2 at distance 2 - r
}

}  // namespace hv::fsi::ib
