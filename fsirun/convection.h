// Advective term N = (u . grad) u on the staggered grid, third-order upwind-biased
// differences (fsi-spec.md §4.1 allows "second-order upwind or centred+upwind-biased"):
//   c > 0:  dq/dx ~ ( 2 q_{+1} + 3 q_0 - 6 q_{-1} + q_{-2}) / (6 h)
//   c < 0:  dq/dx ~ (-2 q_{-1} - 3 q_0 + 6 q_{+1} - q_{+2}) / (6 h)
// The advecting velocity of component e at a DOF of component d (e != d) is the average of
// the four surrounding u_e DOFs; second order overall.
//
// Fused with the explicit half of the momentum update:
//   rhs_d = (rho/dt) u_d + f_d - rho (3/2 N^n - 1/2 N^{n-1})     (AB2)
//   rhs_d = (rho/dt) u_d + f_d - rho N^n                          (first step: forward Euler)
// and N^{n-1} <- N^n for the next step.
#pragma once

#include <array>

#include "fsirun/boundary_ghosts.h"
#include "fsirun/mac_grid.h"

namespace hv::fsi {

struct ConvectionArgs {
  double rho = 1.0;
  double dt = 0.0;
  bool first_step = true;
  bool skip = false;  // Stokes flow: N = 0
  std::array<double, 3> f_const{0, 0, 0};  // constant body force density, dyn/cm^3
};

// pad: u^n with ghosts; f: body force (may be empty components = 0); n_old: in N^{n-1},
// out N^n; rhs: out.
void convection_and_explicit_terms(const MacGrid& g, const PaddedField& pad, const FaceField& f, FaceField& n_old,
                                   FaceField& rhs, const ConvectionArgs& a);

}  // namespace hv::fsi
