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
void stencil_weights(Kernel k, double s, Stencil1D& out);

}  // namespace hv::fsi::ib
