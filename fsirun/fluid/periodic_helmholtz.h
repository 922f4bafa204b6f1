// The implicit half of Crank-Nicolson viscosity on an all-periodic box: solves
//   (alpha - beta L) u = r
// for one velocity component, L the 7-point Laplacian (the one the explicit terms use), alpha =
// rho/dt, beta = mu/2. On a periodic grid L is diagonal in Fourier space, L e_k = -lambda_k e_k
// with lambda_k = sum_e (2 - 2 cos(2 pi k_e / n_e)) / h^2, so u = F^-1 [F r / (alpha + beta
// lambda_k)]: one real-to-complex FFT and its inverse (FFTW_ESTIMATE plans, so the same bits every
// run). Every component of a periodic MAC grid has the cell dimensions n, so one solver serves all
// three.
#pragma once

#include <array>
#include <vector>

#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

class PeriodicHelmholtz {
 public:
  // Throws std::invalid_argument unless every axis of g is periodic.
  explicit PeriodicHelmholtz(const MacGrid& g);
  ~PeriodicHelmholtz();
  PeriodicHelmholtz(const PeriodicHelmholtz&) = delete;
  PeriodicHelmholtz& operator=(const PeriodicHelmholtz&) = delete;

  // u (n cells, x fastest): in r, out the solution. alpha > 0, beta >= 0.
  void solve(double* u, double alpha, double beta);

 private:
  std::array<int, 3> n_;
  std::vector<double> lambda_;  // per Fourier mode of the r2c layout (nz x ny x (nx/2 + 1))
  double* real_ = nullptr;      // fftw_alloc_real(n cells)
  void* spec_ = nullptr;        // fftw_complex[nz * ny * (nx/2 + 1)]
  void* forward_ = nullptr;
  void* backward_ = nullptr;
};

}  // namespace hv::fsi
