// The Darcy region: face DOFs deep inside a strongly damped region (the outside of a vessel
// whose wall is the damping, fsi-spec.md §2.5: "act like a rigid solid"), where the momentum
// pass drops H = -rho N + mu L u and takes (rho/dt + kappa) u* = (rho/dt) u^n + f with the
// pressure-consistent G (viscous.h): an unsteady Darcy balance. The velocity there is the
// leak (the demo case at peak systole: at most 0.033 cm/s three cells outside the lumen,
// against 360 cm/s inside), and the implicit damping scales H's part of u* by
// 1 / (rho/dt + kappa): with kappa dt / rho >= 100 the dropped terms change u* there by
// ~1e-8 cm/s per step, and every step damps the change again by the same factor. The pass
// skips the convection (its most expensive part) and the history H there: 75% of the face
// DOFs of the coarse case, 67% of the demo's. Measured effect on a whole first cycle: the
// metrics of fsi-spec.md §5 agree with the whole balance to 2.4e-8 (demo) and 7e-8 (coarse)
// relative (README).
//
// A face DOF of component d is in the Darcy region when every DOF of component d within
// `margin` cells (Chebyshev distance, all three axes) has kappa dt / rho >= kappa_dt_min: the
// convection and Laplacian stencils (two DOFs along each axis, the transverse velocities one
// away) then lie in the damped region, and the first `margin` damped layers next to the
// fluid, where the wall's velocity falls off, keep the whole balance. Per row (j, k) of each
// component one range [first, last) of DOFs that take the whole balance; it covers every DOF
// outside the Darcy region (a row that crosses a vessel twice takes the DOFs in between too).
#pragma once

#include <array>
#include <vector>

#include "fsirun/fluid/damping.h"
#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

// One row of a component: the DOFs [first, last) along x take the whole momentum balance,
// the others are in the region; kappa is their common damping coefficient (the momentum
// pass then reads no kappa there), NaN where they have more than one (or none).
struct DarcyRow {
  int first = 0, last = 0;
  double kappa = 0.0;
};

struct DarcyRegion {
  // Per component, per row (k * m_y + j); an empty vector = every DOF of the component takes
  // the whole balance (no damping).
  std::array<std::vector<DarcyRow>, 3> rows;
  long darcy_dofs = 0, total_dofs = 0;
};

// kappa: the damping field (empty components: undamped); dt, rho of the step; margin >= 0.
// variable: per component the DOFs whose kappa may change between steps (taken as weakly
// damped whatever their kappa now, so neither they nor their neighbours join the region).
DarcyRegion darcy_region(const MacGrid& g, const DampingField& kappa, double dt, double rho,
                         double kappa_dt_min, int margin,
                         const std::array<std::vector<size_t>, 3>& variable = {});

}  // namespace hv::fsi
