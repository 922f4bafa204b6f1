// Explicit viscous term, the AB2 combination of the explicit terms, and the implicit
// Brinkman damping (fsi-spec.md §2.5):
//   H^n = -rho N^n + mu L u^n                         (L: 7-point Laplacian of padded u^n)
//   (rho/dt + kappa) u* = (rho/dt) u^n + f + 3/2 H^n - 1/2 H^{n-1}    (AB2)
//   (rho/dt + kappa) u* = (rho/dt) u^n + f + H^n                        (first step: FE)
// and H^{n-1} <- H^n. AB2 in the viscous term keeps second order in time; it is stable for
// nu dt / h^2 <= 1/12 (checked by the caller); kappa >= 0 is implicit, so a damped region
// never limits dt.
#pragma once

#include <array>
#include <vector>

#include "fsirun/boundary_ghosts.h"
#include "fsirun/mac_grid.h"

namespace hv::fsi {

struct MomentumArgs {
  double rho = 1.0, mu = 0.04, dt = 0.0;
  bool first_step = true;
  std::array<double, 3> f_const{0, 0, 0};  // constant body force density, dyn/cm^3
};

// work: in -rho N^n (or 0 for Stokes), out u*. h_old: in H^{n-1}, out H^n. f: body force
// (empty components = 0). kappa: per component, empty = no damping.
void viscous_ab2_and_damping(const MacGrid& g, const PaddedField& pad, const FaceField& f,
                             const std::array<std::vector<double>, 3>& kappa, const MomentumArgs& a, FaceField& h_old,
                             FaceField& work);

}  // namespace hv::fsi
