// Explicit viscous term and the implicit Brinkman damping (fsi-spec.md §2.5):
//   (rho/dt + kappa) u*_d = rhs_d + mu L u^n_d
// with L the 7-point Laplacian of the ghost-padded u^n. Forward Euler in the viscous term is
// stable for nu dt / h^2 <= 1/6 (checked by the caller); kappa >= 0 is implicit, so a damped
// region never limits dt.
#pragma once

#include <vector>

#include "fsirun/boundary_ghosts.h"
#include "fsirun/mac_grid.h"

namespace hv::fsi {

// kappa: per component, empty = no damping, else one coefficient per face DOF (g/(cm^3 s)).
void viscous_and_damping(const MacGrid& g, const PaddedField& pad, const std::array<std::vector<double>, 3>& kappa,
                         double rho, double mu, double dt, FaceField& rhs_to_ustar);

}  // namespace hv::fsi
