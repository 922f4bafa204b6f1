// The same nodal equilibrium (equilibrium.h) solved by Ceres as a nonlinear least-squares problem
// min 1/2 ||F||^2: one residual block per interior node (its 3 force components), parameter blocks
// = the node and its up to 4 mesh neighbours (the pressure stencil reuses the spring neighbours),
// bc nodes held constant; analytic Jacobian blocks identical to Equilibrium::jacobian. The solve
// stops as soon as ||F||_2 < tol (same residual, same tolerance as the Newton path).
#pragma once

#include "valvegen/equilibrium.h"
#include "valvegen/newton_solver.h"

namespace hv::valvegen {

struct CeresSettings {
  double tol = 1e-3;
  int max_iterations = 500;
  bool sparse_schur = false;  // false: SPARSE_NORMAL_CHOLESKY
  int threads = 1;
};

template <class Law>
NewtonReport ceres_solve(const Equilibrium<Law>& sys, std::vector<Vec3>& X, const CeresSettings& s);

extern template NewtonReport ceres_solve(const Equilibrium<DecreasingTension>&, std::vector<Vec3>&,
                                         const CeresSettings&);
extern template NewtonReport ceres_solve(const Equilibrium<ExponentialLaw>&, std::vector<Vec3>&,
                                         const CeresSettings&);

}  // namespace hv::valvegen
