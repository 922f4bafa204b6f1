// Advective term N = (u . grad) u on the staggered grid (fsi-spec.md §4.1 allows "second-order
// upwind or centred+upwind-biased"); derivative along an axis with advecting velocity c:
//   kUpwindBiased3 (default), third-order upwind-biased:
//     c > 0:  dq/dx ~ ( 2 q_{+1} + 3 q_0 - 6 q_{-1} + q_{-2}) / (6 h)
//     c < 0:  dq/dx ~ (-2 q_{-1} - 3 q_0 + 6 q_{+1} - q_{+2}) / (6 h)
//   kUpwind2, second-order upwind:
//     c > 0:  dq/dx ~ (3 q_0 - 4 q_{-1} + q_{-2}) / (2 h),  c < 0 mirrored
//   kCentred2:  dq/dx ~ (q_{+1} - q_{-1}) / (2 h)
// The advecting velocity of component e at a DOF of component d (e != d) is the average of
// the four surrounding u_e DOFs; second order overall.
#pragma once

#include "fsirun/fluid/boundary_ghosts.h"
#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

enum class ConvectionScheme { kUpwindBiased3, kUpwind2, kCentred2 };

// out_d = -rho N_d(u^n) at every DOF of component d (pad: u^n with ghosts).
void convective_term(const MacGrid& g, const PaddedField& pad, double rho, FaceField& out,
                     ConvectionScheme scheme = ConvectionScheme::kUpwindBiased3);
// The same for the DOFs [i0, i1) of row (j, k) of component d (out_row: the row's m_x DOFs;
// the others are left as they are), for a caller that uses the row at once (viscous.h's fused
// momentum pass: the row stays in cache).
void convective_row(const MacGrid& g, const PaddedField& pad, double rho, int d, int j, int k,
                    double* out_row, ConvectionScheme scheme, long i0, long i1);

}  // namespace hv::fsi
