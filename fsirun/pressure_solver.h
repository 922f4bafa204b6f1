// The projection's Poisson solve  L phi = r  on the cell centres, with the box conditions of
// BoxBoundary: homogeneous Neumann where the normal velocity is prescribed, Dirichlet
// phi = p_b (ghost = 2 p_b - phi_0) on traction faces and inside openings, periodic wraps.
//
// Uniform faces: one direct transform solve (TransformPoisson). Mixed faces: the true
// operator is A = A0 + P D P^T, where A0 treats each mixed face as a whole wall (Neumann) and
// the low-rank correction sits on the k boundary cells inside openings (P: n x k selection,
// D = 2/h^2, the Dirichlet ghost). Two methods:
//   kCapacitance (default where A0 is nonsingular): Woodbury / capacitance matrix,
//       y = A0^{-1} b,  z = C^{-1} P^T y,  phi = A0^{-1} (b - P z),  C = D^{-1} + P^T A0^{-1} P,
//     exact (round-off) with two transform solves per step; C (k x k, SPD) is built once from
//     k transform solves and Cholesky-factored.
//   kPcg: conjugate gradients on A preconditioned by the transform solve with each mixed face
//     treated as a whole wall (zero mode regularised) or a whole traction face; M^{-1} A =
//     I + low rank, warm started from the previous phi.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <map>
#include <memory>
#include <vector>

#include "fsirun/boundary_conditions.h"
#include "fsirun/mac_grid.h"
#include "fsirun/pressure_transform.h"

namespace hv::fsi {

enum class MixedFaceMethod { kAuto, kCapacitance, kPcg };

struct PressureSolverOptions {
  MixedFaceMethod method = MixedFaceMethod::kAuto;  // auto: capacitance if A0 is nonsingular
  int max_capacitance_cells = 8000;  // auto: above this many opening cells use PCG
  bool mixed_as_wall = true;     // PCG preconditioner treats a mixed face as wall (else as traction)
  double rel_tolerance = 1e-14;  // ||b - A phi||_2 <= tol ||b||_2
  int max_iterations = 200;
  bool planner_measure = false;  // FFTW_MEASURE instead of FFTW_ESTIMATE
  bool capacitance_by_transforms = false;  // build C by k 3-D solves (reference, slow) instead
                                           // of the separable eigenvector sums
};

struct PressureSolveReport {
  int iterations = 0;        // PCG iterations; 0 = direct (transform or capacitance) solve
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
  bool capacitance() const { return capacitance_; }
  size_t capacitance_size() const { return cap_cells_.size(); }
  double setup_seconds() const { return setup_seconds_; }
  // y = A x with the true box conditions (homogeneous), for tests.
  void apply(const double* x, double* y) const;

 private:
  MacGrid g_;
  PressureSolverOptions opt_;
  bool iterative_ = false;
  bool capacitance_ = false;
  double setup_seconds_ = 0.0;
  std::vector<size_t> cap_cells_;  // the k opening cells (P)
  std::unique_ptr<Eigen::LLT<Eigen::MatrixXd>> cap_llt_;
  Eigen::VectorXd cap_rhs_;
  std::map<int, std::vector<size_t>> cap_face_rows_;  // their rows in cap_cells_
  void build_capacitance();
  void capacitance_by_eigenvectors(Eigen::MatrixXd& C) const;
  bool singular_ = false;  // no Dirichlet cell anywhere: A has the constant null space
  std::unique_ptr<TransformPoisson> precond_;
  // Per non-periodic face, per boundary cell: true when phi is Dirichlet there.
  std::array<std::vector<unsigned char>, 6> dirichlet_;
  std::vector<double> b_, res_, z_, dir_, q_;
};

}  // namespace hv::fsi
