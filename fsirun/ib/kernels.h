// Regularized delta-function kernels of the immersed-boundary method (fsi-spec.md §4.5).
// r is the distance in units of h; the 3-D kernel is the tensor product
//     delta_h(x) = prod_d phi(x_d / h) / h^3.
//
// IB_4 (Peskin, 4 points, support |r| < 2):
//     |r| <= 1:      phi = (3 - 2|r| + sqrt(1 + 4|r| - 4 r^2)) / 8
//     1 <= |r| <= 2: phi = (5 - 2|r| - sqrt(-7 + 12|r| - 4 r^2)) / 8
// IB_5 (5 points, support |r| <= 5/2), K = (38 - sqrt(69)) / 60 (the second moment), and
//     psi(s) = [136 - 40K - 40 s^2 + sqrt(2) sqrt(3123 - 6840K + 3600K^2 - 12440 s^2
//              + 25680K s^2 - 12600K^2 s^2 + 8080 s^4 - 8400K s^4 - 1400 s^6)] / 280
//     |r| <= 1/2:       phi = psi(r)
//     1/2 < |r| <= 3/2: s = |r| - 1, phi = (4 - 4 psi(s) - K - 4s + 3Ks - s^2 + s^3) / 6
//     3/2 < |r| <= 5/2: s = |r| - 2, phi = (-2 + 2 psi(s) + 2K + s - 3Ks + 2s^2 - s^3) / 12
#pragma once

#include <cmath>
#include <string>

namespace hv::fsi::ib {

enum class Kernel { kIB4, kIB5 };

constexpr int kMaxStencil = 5;  // points per direction of the widest kernel (IB_5)

// Points per direction of a kernel.
inline int stencil_width(Kernel k) { return k == Kernel::kIB4 ? 4 : 5; }

// "IB_4" / "IB_5".
std::string kernel_name(Kernel k);
// Inverse of kernel_name; throws std::invalid_argument for anything else.
Kernel kernel_from_name(const std::string& name);

// Point values phi(r) (reference formulas, one square root per call).
double phi_ib4(double r);
double phi_ib5(double r);
double phi(Kernel k, double r);

// The second moment of IB_5, K = sum_j (s - j)^2 phi(s - j) for every shift s.
double ib5_second_moment();

// One-dimensional stencil of a point at grid coordinate s (in units of h, grid points at the
// integers): weights w[q] = phi(s - (first + q)) for q < width. IB_4 starts at
// floor(s) - 1; IB_5 is centred on the nearest point, first = floor(s + 1/2) - 2.
// Every weight of one stencil comes from a single square root (the closed forms share it).
struct Stencil1D {
  int first = 0;
  int width = 0;
  double w[kMaxStencil] = {0, 0, 0, 0, 0};
};
inline void stencil_weights(Kernel k, double s, Stencil1D& out);
// IB_5 stencils of kBatch points at once (the same formulas lane by lane, so the compiler
// vectorises the square roots): out[i] = stencil_weights(kIB5, s[i]) to round-off.
constexpr int kBatch = 8;
inline void stencil_weights_ib5_batch(const double (&s)[kBatch], Stencil1D (&out)[kBatch]);
// The same, lane by lane: w[q][i] is weight q of point i, first[i] its first point (width 5).
inline void stencil_weights_ib5_batch(const double (&s)[kBatch], double (&w)[5][kBatch],
                                      int (&first)[kBatch]);

// ---- inline implementation (the per-marker hot path) ---------------------------------------

namespace detail {
// K = (38 - sqrt 69)/60 and the K-dependent coefficients of psi's radicand
//   3123 - 6840K + 3600K^2 + (-12440 + 25680K - 12600K^2) s^2 + (8080 - 8400K) s^4 - 1400 s^6,
// to double precision (checked against the formulas in the kernel tests).
constexpr double kK5 = 0.4948896022846988;
constexpr double kD0 = 619.6517067908866;
constexpr double kD2 = -2817.1730657927274;
constexpr double kD4 = 3922.92734080853;
constexpr double kSqrt2 = 1.4142135623730951;

// psi(s) of IB_5 (even in s).
inline double psi5(double s) {
  const double s2 = s * s;
  const double disc = kD0 + s2 * (kD2 + s2 * (kD4 - 1400.0 * s2));
  return (136.0 - 40.0 * kK5 - 40.0 * s2 + kSqrt2 * std::sqrt(disc)) * (1.0 / 280.0);
}
}  // namespace detail

inline void stencil_weights(Kernel k, double s, Stencil1D& out) {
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
  // c-2..c+2 are 2+r, 1+r, |r|, 1-r, 2-r; in the outer branches s' = dist - (1 or 2) equals
  // +-r, and psi is even, so all five weights use psi(r).
  constexpr double K = detail::kK5;
  const double c = std::floor(s + 0.5);
  const double r = s - c;
  const double p = detail::psi5(r);
  // phi at distance 1 + t (s' = t): (4 - 4p - K - 4t + 3Kt - t^2 + t^3) / 6
  auto inner = [&](double t) {
    return (4.0 - 4.0 * p - K + t * ((3.0 * K - 4.0) + t * (t - 1.0))) * (1.0 / 6.0);
  };
  // phi at distance 2 + t (s' = t): (-2 + 2p + 2K + t - 3Kt + 2t^2 - t^3) / 12
  auto outer = [&](double t) {
    return (-2.0 + 2.0 * p + 2.0 * K + t * ((1.0 - 3.0 * K) + t * (2.0 - t))) * (1.0 / 12.0);
  };
  out.first = int(c) - 2;
  out.width = 5;
  out.w[0] = outer(r);   // point c-2 at distance 2 + r
  out.w[1] = inner(r);   // point c-1 at distance 1 + r
  out.w[2] = p;          // point c   at distance |r|
  out.w[3] = inner(-r);  // point c+1 at distance 1 - r
  out.w[4] = outer(-r);  // point c+2 at distance 2 - r
}

inline void stencil_weights_ib5_batch(const double (&s)[kBatch], double (&w)[5][kBatch],
                                      int (&first)[kBatch]) {
  constexpr double K = detail::kK5;
  double c[kBatch], r[kBatch], p[kBatch];
  for (int i = 0; i < kBatch; ++i) {
    c[i] = std::floor(s[i] + 0.5);
    r[i] = s[i] - c[i];
  }
  for (int i = 0; i < kBatch; ++i) p[i] = detail::psi5(r[i]);
  for (int i = 0; i < kBatch; ++i) {
    const double t = r[i];
    // as stencil_weights: outer(+-t), inner(+-t), p
    w[0][i] = (-2.0 + 2.0 * p[i] + 2.0 * K + t * ((1.0 - 3.0 * K) + t * (2.0 - t))) * (1.0 / 12.0);
    w[1][i] = (4.0 - 4.0 * p[i] - K + t * ((3.0 * K - 4.0) + t * (t - 1.0))) * (1.0 / 6.0);
    w[2][i] = p[i];
    w[3][i] = (4.0 - 4.0 * p[i] - K - t * ((3.0 * K - 4.0) - t * (-t - 1.0))) * (1.0 / 6.0);
    w[4][i] = (-2.0 + 2.0 * p[i] + 2.0 * K - t * ((1.0 - 3.0 * K) - t * (2.0 + t))) * (1.0 / 12.0);
  }
  for (int i = 0; i < kBatch; ++i) first[i] = int(c[i]) - 2;
}

inline void stencil_weights_ib5_batch(const double (&s)[kBatch], Stencil1D (&out)[kBatch]) {
  double w[5][kBatch];
  int first[kBatch];
  stencil_weights_ib5_batch(s, w, first);
  for (int i = 0; i < kBatch; ++i) {
    out[i].first = first[i];
    out[i].width = 5;
    for (int q = 0; q < 5; ++q) out[i].w[q] = w[q][i];
  }
}

}  // namespace hv::fsi::ib
