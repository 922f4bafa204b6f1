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
//     exact (round-off); C (k x k, SPD) is built once (separable eigenvector sums) and
//     inverted through its Cholesky factor; C^{-1} is kept as a packed symmetric triangle
//     (one pass over it per step: 1,436 opening cells and 8 MB on the coarse grid). Per step one
//     forward and one backward 3-D transform: with A0^{-1} = s B Lambda^{-1} F and yhat = s
//     Lambda^{-1} F b, the opening values P^T y = (B yhat) on the opening's plane are a sum along
//     the normal axis and a 2-D backward transform (dense, over the openings' bounding box), and
//     the correction A0^{-1} P z = s B Lambda^{-1} (F_a e_I) (x) (F_b Z F_c^T) is added in the
//     spectrum, so phi = B (yhat - s Lambda^{-1} F P z) needs no second solve. With the type-IV
//     transform the spectral correction runs inside the backward transform's first pass.
//   kPcg: conjugate gradients on A preconditioned by the transform solve with each mixed face
//     treated as a whole wall (zero mode regularised) or a whole traction face; M^{-1} A =
//     I + low rank, warm started from the previous phi.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/mac_grid.h"
#include "fsirun/fluid/pressure_transform.h"
#include "fsirun/fluid/symmetric_packed.h"

namespace hv::fsi {

enum class MixedFaceMethod { kAuto, kCapacitance, kPcg };

struct PressureSolverOptions {
  MixedFaceMethod method = MixedFaceMethod::kAuto;  // auto: capacitance if A0 is nonsingular
  int max_capacitance_cells = 8000;                 // auto: above this many opening cells use PCG
  bool mixed_as_wall = true;  // PCG preconditioner treats a mixed face as wall (else as traction)
  double rel_tolerance = 1e-14;  // ||b - A phi||_2 <= tol ||b||_2
  int max_iterations = 200;
  bool planner_measure = false;            // FFTW_MEASURE instead of FFTW_ESTIMATE
  bool capacitance_by_transforms = false;  // build C by k 3-D solves (reference, slow) instead
                                           // of the separable eigenvector sums
  bool type4_transform = true;          // Type4Transform3D where it applies (else FFTW r2r plans)
  bool capacitance_two_solves = false;  // reference path (tests): the correction by a second
                                        // transform solve instead of in the spectrum
  bool capacitance_unfused = false;     // tests: the spectral correction in a sweep of its own
                                        // instead of fused into the type-IV backward transform
};

struct PressureSolveReport {
  int iterations = 0;         // PCG iterations; 0 = direct (transform or capacitance) solve
  double rel_residual = 0.0;  // final ||r|| / ||b|| (PCG only)
  double seconds = 0.0;
};

class PressureSolver {
 public:
  PressureSolver(const MacGrid& g, const BoxBoundary& bc, PressureSolverOptions opt = {});
  // Solves L phi = r with the current Dirichlet values of bc. phi holds the warm start on entry.
  // Throws hv::ConvergenceError if PCG misses its tolerance within max_iterations.
  PressureSolveReport solve(const CellField& r, CellField& phi, const BoxBoundary& bc);
  // The same solve with b = -r written by the caller into negated_rhs() (sized n_cells):
  // NavierStokes' divergence pass writes it directly, which saves a pass over the cells.
  CellField& negated_rhs() { return b_; }
  PressureSolveReport solve_negated(CellField& phi, const BoxBoundary& bc);
  bool iterative() const { return iterative_; }
  bool capacitance() const { return capacitance_; }
  size_t capacitance_size() const { return cap_cells_.size(); }
  double setup_seconds() const { return setup_seconds_; }
  // One line for the run log: the method, the capacitance size and the set-up time.
  std::string description() const;
  // y = A x with the true box conditions (homogeneous), for tests.
  void apply(const double* x, double* y) const;

 private:
  MacGrid g_;
  PressureSolverOptions opt_;
  bool iterative_ = false;
  bool capacitance_ = false;
  double setup_seconds_ = 0.0;
  std::vector<size_t> cap_cells_;                     // the k opening cells (P)
  SymmetricPacked cap_inv_;                           // C^{-1}
  Eigen::VectorXd cap_rhs_, cap_z_;                   // P^T y and z = C^{-1} P^T y
  std::map<int, std::vector<size_t>> cap_face_rows_;  // their rows in cap_cells_
  // One mixed face's plane (normal axis a at index I, tangential axes b < c) with the dense
  // 1-D transforms the spectral correction needs, restricted to the openings' bounding box
  // [b0, b0 + mb) x [c0, c0 + mc).
  struct CapPlane {
    int axis = 0, index = 0, b = 0, c = 0, b0 = 0, c0 = 0, mb = 0, mc = 0;
    std::vector<double> back_row;  // B_a(I, k), k < n_a
    std::vector<double> fwd_col;   // F_a(k, I), k < n_a
    Eigen::MatrixXd Bb, Bc;        // B_b rows b0.., (mb x n_b); B_c rows c0.. (mc x n_c)
    Eigen::MatrixXd Fb, Fc;        // F_b columns b0.. (n_b x mb); F_c columns c0.. (n_c x mc)
    Eigen::MatrixXd R, Zhat;       // spectral planes (n_b x n_c)
    Eigen::MatrixXd Y, Z;          // cell values on the box (mb x mc)
    std::vector<size_t> rows;      // capacitance rows on this plane
    std::vector<std::array<int, 2>> cell;  // their (b - b0, c - c0)
  };
  std::vector<CapPlane> cap_planes_;
  std::vector<double> cap_work_;  // n_b x m_c products
  void build_capacitance();
  void setup_spectral_correction();
  void solve_capacitance(double* phi);
  void capacitance_plane_values(bool par);
  void capacitance_plane_corrections();
  void capacitance_by_eigenvectors(Eigen::MatrixXd& C) const;
  bool singular_ = false;  // no Dirichlet cell anywhere: A has the constant null space
  std::unique_ptr<TransformPoisson> precond_;
  // Per non-periodic face, per boundary cell: true when phi is Dirichlet there.
  std::array<std::vector<unsigned char>, 6> dirichlet_;
  std::vector<double> b_, res_, z_, dir_, q_;
};

}  // namespace hv::fsi
