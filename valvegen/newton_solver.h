// Newton's method with halving line search and pressure continuation (valvegen-spec.md §2.4-2.5).
//
// Newton: solve J s = -F with sparse LU, x <- x + a s with a = 1, 1/2, ... (up to max_halvings)
// until ||F(x + a s)||_2 < ||F(x)||_2; no decrease = failure. Converged when ||F||_2 < tol; then up
// to extra_iterations further steps while the residual keeps falling (a non-decreasing step is
// rejected and the previous iterate kept).
// Continuation: solve at p_easy, then step toward p_goal by `increment` (initially p_goal -
// p_easy), dividing the increment by 4 after each failed solve (goal_first: try p_goal before
// p_easy). It fails after max_continuations reductions, and as soon as it stalls: a converged step
// that moves no node (the increment is below what the tolerance resolves, so the same increment
// would be repeated without end) or an increment that no longer changes p.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "valvegen/equilibrium.h"

namespace hv::valvegen {

struct NewtonSettings {
  double tol = 1e-3;         // dyn, on ||F||_2
  int max_iterations = 200;  // per pressure value
  int max_halvings = 20;
  int extra_iterations = 2;
  // Sparse LU of J: "umfpack" (SuiteSparse, when built with it) or "sparselu" (Eigen::SparseLU).
  std::string linear_solver = "sparselu";
};

// Whether this build has UMFPACK.
bool have_umfpack();

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // ||F||_2 at the returned state
  double seconds = 0.0;
  std::string why;  // reason when not converged
};

// X: positions of all nodes; only interior nodes are updated.
NewtonReport newton_solve(const NonlinearSystem& sys, std::vector<Vec3>& X,
                          const NewtonSettings& s);

struct ContinuationSettings {
  double p_easy = 0.0;
  double p_goal = 0.0;
  bool goal_first = false;
  int max_continuations = 100;  // number of increment reductions allowed
};

struct ContinuationReport {
  bool converged = false;
  double p_reached = 0.0;      // last pressure at which a solve converged (nan if none)
  double last_residual = 0.0;  // residual of the last attempted solve
  int solves = 0, iterations = 0;
  double seconds = 0.0;
  std::string why;
};

// One solve at the system's current pressure (Newton by default; Ceres via ceres_solver.h).
using FixedPressureSolver = std::function<NewtonReport(const NonlinearSystem&, std::vector<Vec3>&)>;

// On failure X holds the last converged state (or the input if none converged).
ContinuationReport solve_with_continuation(NonlinearSystem& sys, std::vector<Vec3>& X,
                                           const ContinuationSettings& c, const NewtonSettings& s,
                                           const std::string& label,
                                           const FixedPressureSolver& solver = nullptr);

double residual_norm(const NonlinearSystem& sys, const std::vector<Vec3>& X);

}  // namespace hv::valvegen
