// The same nodal equilibrium (equilibrium.h) solved by Ceres as a nonlinear least-squares problem
// min 1/2 ||F||^2: one residual block per interior node (its 3 force components), parameter blocks
// = the node and its up to 4 mesh neighbours (the pressure stencil reuses the spring neighbours),
// bc nodes held constant; analytic Jacobian blocks identical to Equilibrium::jacobian.
//
// Stopping rule, the same as the Newton path (newton_solver.h): converged when ||F||_2 < tol, then
// up to extra_iterations further steps while the cost keeps falling, so both paths polish the
// state to round-off and return the same equilibrium.
//
// Options (ceres_options): the system is square (3 residuals per 3 unknowns) with a nonsingular
// Jacobian near the solution, so the Gauss-Newton step J^{-1} F is the Newton step.
// Levenberg-Marquardt started at Ceres' largest radius takes full Gauss-Newton steps and converges
// quadratically as Newton does, and damps a step only after a rejected one (at Ceres' default
// radius its first iterations are damped; dogleg's Gauss-Newton step carries a fixed damping that
// makes the convergence linear). The normal equations J^T J are factored by CHOLMOD (supernodal
// Cholesky) where Ceres has SuiteSparse, else by Eigen's sparse Cholesky; Jacobi scaling as
// Ceres' default.
#pragma once

#include <ceres/solver.h>

#include "valvegen/ceres_settings.h"
#include "valvegen/equilibrium.h"
#include "valvegen/newton_solver.h"

namespace hv::valvegen {

// The Ceres options used by ceres_solve, in one place.
ceres::Solver::Options ceres_options(const CeresSettings& s);

template <class Law>
NewtonReport ceres_solve(const Equilibrium<Law>& sys, std::vector<Vec3>& X, const CeresSettings& s);

extern template NewtonReport ceres_solve(const Equilibrium<DecreasingTension>&, std::vector<Vec3>&,
                                         const CeresSettings&);
extern template NewtonReport ceres_solve(const Equilibrium<ExponentialLaw>&, std::vector<Vec3>&,
                                         const CeresSettings&);

}  // namespace hv::valvegen
