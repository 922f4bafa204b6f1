// The projection's Poisson solve  L phi = r  on the cell centres, with the box conditions of
// BoxBoundary: homogeneous Neumann where the normal velocity is prescribed, Dirichlet
// phi = p_b (ghost = 2 p_b - phi_0) on traction faces and inside openings, periodic wraps.
//
// Uniform faces: one direct transform solve (TransformPoisson). Mixed faces: preconditioned
// conjugate gradients on the true operator A = -L, preconditioned by the transform solve with
// each mixed face treated as a whole wall (Neumann, zero mode regularised) or a whole traction
// face (Dirichlet). A differs from that preconditioner only on the boundary cells of the
// mixed faces (a diagonal of rank = opening cells or wall cells), so M^{-1} A = I + low rank
// and CG converges in few iterations; warm started from the previous phi.
#pragma once

#include <memory>
#include <vector>

#include "fsirun/boundary_conditions.h"
#include "fsirun/mac_grid.h"
#include "fsirun/pressure_transform.h"

namespace hv::fsi {

struct PressureSolverOptions {
  bool mixed_as_wall = true;     // preconditioner treats a mixed face as wall (else as traction)
  double rel_tolerance = 1e-14;  // ||b - A phi||_2 <= tol ||b||_2
  int max_iterations = 200;
  bool planner_measure = false;  // FFTW_MEASURE instead of FFTW_ESTIMATE
};

struct PressureSolveReport {
  int iterations = 0;        // 0 = direct transform solve
  double rel_residual = 0.0; // final ||r|| / ||b|| (PCG only)
  double seconds = 0.0;
};

class PressureSolver {
 public:
  PressureSolver(const MacGrid& g, const BoxBoundary& bc, PressureSolverOptions opt = {});
  // Solves L phi = r with the current Dirichlet values of bc. phi holds the warm start on entry.
  // Throws hv::ConvergenceError if PCG misses its tolerance within max_iterations.
  PressureSolveReport solve(const CellField& r, CellField& phi, const BoxBoundary& bc);
  bool iterative() const { return iterative_; }
  // y = A x with the true box conditions (homogeneous), for tests.
  void apply(const double* x, double* y) const;

 private:
  MacGrid g_;
  PressureSolverOptions opt_;
  bool iterative_ = false;
  bool singular_ = false;  // no Dirichlet cell anywhere: A has the constant null space
  std::unique_ptr<TransformPoisson> precond_;
  // Per non-periodic face, per boundary cell: true when phi is Dirichlet there.
  std::array<std::vector<unsigned char>, 6> dirichlet_;
  std::vector<double> b_, res_, z_, dir_, q_;
};

}  // namespace hv::fsi
