// Explicit viscous term, the AB2 combination of the explicit terms, and the implicit
// Brinkman damping (fsi-spec.md §2.5):
//   H^n = -rho N^n + mu L u^n                         (L: 7-point Laplacian of padded u^n)
//   (rho/dt + kappa) u* = (rho/dt) u^n + f + 3/2 H^n - 1/2 H^{n-1}    (AB2)
//   (rho/dt + kappa) u* = (rho/dt) u^n + f + H^n                        (first step: FE)
//   (rho/dt + kappa) u* = (rho/dt) u^n + f          (the Darcy region: darcy_region.h)
// and H^{n-1} <- H^n. AB2 in the viscous term keeps second order in time; it is stable for
// nu dt / h^2 <= 1/12 (checked by the caller); kappa >= 0 is implicit, so a damped region
// never limits dt.
//
// Pressure-consistent damping. The projection that follows subtracts (dt/rho) grad p^{n+1}
// from u*, undamped. With the damping on the predictor only, a damped region under a
// pressure gradient G would pass (dt/rho) G every step whatever kappa (a first-order
// splitting leak: a penalized wall could not hold pressure). So where kappa > 0 the damping
// acts on the velocity with the previous pressure's gradient G = grad p^n included and that
// gradient is handed back to the projection:
//   u* = (rhs - G) / (rho/dt + kappa) + G / (rho/dt)
// which is u* = rhs / (rho/dt) where kappa = 0 (unchanged, bit for bit) and gives the
// coupled (Darcy) balance kappa u = f + H - grad p in a steady damped region: the leak falls
// like 1/kappa (tests/fsirun_aortic/damped_wall_leak_test.cc).
#pragma once

#include <array>
#include <vector>

#include "fsirun/fluid/boundary_ghosts.h"
#include "fsirun/fluid/convection.h"
#include "fsirun/fluid/darcy_region.h"
#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

struct MomentumArgs {
  double rho = 1.0, mu = 0.04, dt = 0.0;
  bool first_step = true;
  std::array<double, 3> f_const{0, 0, 0};  // constant body force density, dyn/cm^3
  // p^n at cell centres (the last projection's phi), for the pressure-consistent damping;
  // nullptr = damping on the predictor only.
  const double* p_prev = nullptr;
  // Fused convection: work's row is first set to -rho N^n (convection.h) right before it is
  // used, instead of a whole pass of its own writing work (false: work holds -rho N^n already).
  bool fused_convection = false;
  ConvectionScheme convection = ConvectionScheme::kUpwindBiased3;
  // Per damped component, per row (k * m_y + j): the DOFs with the whole balance and the
  // Darcy region's kappa (darcy_region.h: H^n = 0 in the region, neither computed nor
  // stored; fused convection only). null = every DOF takes the whole balance.
  std::array<const DarcyRow*, 3> darcy_rows{nullptr, nullptr, nullptr};
  // Crank-Nicolson viscosity: work gets the right-hand side rho/dt u^n + (mu/2) L u^n + AB2 of
  // -rho N + f (h_old holds -rho N only), and the caller solves (rho/dt - (mu/2) L) u* = work
  // (PeriodicHelmholtz). Needs kappa empty.
  bool crank_nicolson = false;
};

// Work of the caller's fused into the pass (NavierStokes: the wall conditions on u* and the
// divergence of u*, while the planes are in cache). The pass runs face planes k (z index, all
// components) in contiguous chunks, one per thread: plane_done(k, k0) right after plane k of
// the chunk that starts at k0, then, after every thread's chunk is done (a barrier),
// chunk_done(k0, k1) once per chunk [k0, k1). One call per plane, none per point.
struct MomentumPlaneHook {
  virtual ~MomentumPlaneHook() = default;
  virtual void plane_done(int k, int k0) = 0;
  virtual void chunk_done(int k0, int k1) = 0;
};

// work: in -rho N^n (or 0 for Stokes; computed row by row here with fused_convection), out u*.
// h_old: in H^{n-1}, out H^n. f: body force (empty components = 0). kappa: per component, empty =
// no damping. hook: optional (above).
void viscous_ab2_and_damping(const MacGrid& g, const PaddedField& pad, const FaceField& f,
                             const std::array<std::vector<double>, 3>& kappa, const MomentumArgs& a,
                             FaceField& h_old, FaceField& work, MomentumPlaneHook* hook = nullptr);

}  // namespace hv::fsi
