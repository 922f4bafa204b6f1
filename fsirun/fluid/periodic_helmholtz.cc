#include "fsirun/fluid/periodic_helmholtz.h"

#include <fftw3.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <new>
#include <numbers>
#include <stdexcept>

#include "fsirun/fluid/deterministic_sum.h"
#include "fsirun/fluid/pressure_transform.h"

namespace hv::fsi {

PeriodicHelmholtz::PeriodicHelmholtz(const MacGrid& g) : n_(g.n) {
  if (!g.periodic[0] || !g.periodic[1] || !g.periodic[2])
    throw std::invalid_argument(
        "Crank-Nicolson viscosity needs a periodic box (every axis periodic)");
  const int nx = n_[0], ny = n_[1], nz = n_[2], mx = nx / 2 + 1;
  auto l1 = [&](int k, int n) {
    return (2.0 - 2.0 * std::cos(2.0 * std::numbers::pi * k / n)) / (g.h * g.h);
  };
  lambda_.resize(size_t(nz) * ny * mx);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < mx; ++i)
        lambda_[(size_t(k) * ny + j) * mx + i] = l1(i, nx) + l1(j, ny) + l1(k, nz);
  const size_t cells = size_t(nx) * ny * nz;
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_init_threads_once();
  fftw_plan_with_nthreads(use_threads(cells) ? omp_get_max_threads() : 1);
  real_ = fftw_alloc_real(cells);
  auto* spec = fftw_alloc_complex(lambda_.size());
  spec_ = spec;
  if (!real_ || !spec) throw std::bad_alloc();
  forward_ = fftw_plan_dft_r2c_3d(nz, ny, nx, real_, spec, FFTW_ESTIMATE);
  backward_ = fftw_plan_dft_c2r_3d(nz, ny, nx, spec, real_, FFTW_ESTIMATE);
  if (!forward_ || !backward_)
    throw std::runtime_error("FFTW: no plan for the periodic Helmholtz solve");
}

PeriodicHelmholtz::~PeriodicHelmholtz() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  if (forward_) fftw_destroy_plan(static_cast<fftw_plan>(forward_));
  if (backward_) fftw_destroy_plan(static_cast<fftw_plan>(backward_));
  fftw_free(real_);
  fftw_free(spec_);
}

void PeriodicHelmholtz::solve(double* u, double alpha, double beta) {
  const size_t cells = size_t(n_[0]) * n_[1] * n_[2];
  std::memcpy(real_, u, cells * sizeof(double));
  fftw_execute(static_cast<fftw_plan>(forward_));
  auto* spec = static_cast<fftw_complex*>(spec_);
  const double inv_n = 1.0 / double(cells);  // c2r(r2c(x)) = n x
  const size_t modes = lambda_.size();
#pragma omp parallel for schedule(static) if (use_threads(cells))
  for (size_t q = 0; q < modes; ++q) {
    const double s = inv_n / (alpha + beta * lambda_[q]);
    spec[q][0] *= s;
    spec[q][1] *= s;
  }
  fftw_execute(static_cast<fftw_plan>(backward_));  // c2r overwrites spec: it is rebuilt each solve
  std::memcpy(u, real_, cells * sizeof(double));
}

}  // namespace hv::fsi
