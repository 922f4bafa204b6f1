// Settings of the Ceres loaded/relaxed solve (ceres_solver.h), apart from Ceres' headers so that
// the case (valve_case.h) can hold them.
#pragma once

#include <string>

namespace hv::valvegen {

struct CeresSettings {
  double tol = 1e-3;         // dyn, on ||F||_2
  int max_iterations = 200;  // per pressure value
  int extra_iterations = 2;  // polishing steps after ||F||_2 < tol (as NewtonSettings)
  // sparse_normal_cholesky | sparse_schur | iterative_schur | cgnr
  std::string linear_solver = "sparse_normal_cholesky";
  // suite_sparse (CHOLMOD) | eigen_sparse | cx_sparse; one this Ceres lacks falls back to Eigen's
  std::string sparse_library = "suite_sparse";
  std::string trust_region = "levenberg_marquardt";  // levenberg_marquardt | dogleg
  // Initial trust-region radius, Ceres' largest (max_trust_region_radius): Levenberg-Marquardt's
  // damping is diag(J^T J) / radius, so the first steps are full Gauss-Newton steps; each rejected
  // step divides the radius by 2, 4, 8, ... and damps the next one.
  double initial_radius = 1e16;
  bool jacobi_scaling = true;
  // Dogleg only: its Gauss-Newton step carries a Levenberg-Marquardt term (ceres_solver.cc).
  bool dogleg_lm_term = true;
  // Let CHOLMOD run its OpenMP loops (its compiled-in team of 4 threads) during the solve.
  bool cholmod_openmp = false;
  int threads = 1;
};

}  // namespace hv::valvegen
