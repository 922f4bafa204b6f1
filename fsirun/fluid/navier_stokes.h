// Incompressible Navier-Stokes on a uniform MAC grid in a box (fsi-spec.md §4.1-4.3), one
// projection per step, pressure-free form; advance() is these five stages in order:
//   1. fill_ghosts          ghosts of u^n from the box conditions       (boundary_ghosts.h)
//   2. explicit_convection  -rho N^n, a pass of its own where 3 does not take it (convection.h)
//   3. predict_velocity     H^n = -rho N^n + mu L u^n and
//      (rho/dt + kappa) u* = (rho/dt) u^n + f + 3/2 H^n - 1/2 H^{n-1}
//      (AB2; FE on step 0; kappa implicit, and where kappa > 0 grad p^n is carried through the
//      damping so a damped region holds pressure: viscous.h), u* = g on wall normal DOFs;
//      H = 0 in the Darcy region deep inside a strongly damped one (darcy_region.h)
//   4. solve_pressure       L phi = (rho/dt) div u*, phi = p_b on traction faces/openings,
//                           dphi/dn = 0 on walls                        (pressure_solver.h)
//   5. correct_velocity     u^{n+1} = u* - (dt/rho) grad phi,  p^{n+1/2} = phi
// The convection, u*'s wall conditions and div u* are taken row by row and plane by plane
// inside the momentum pass (3), and the next step's ghosts inside the projection (5), where
// the options below say so: the same numbers as separate passes, while the planes are in cache.
// Explicit terms by AB2 need nu dt / h^2 <= 1/12 (refused above, kMaxViscousNumber).
// The step state (u^n, H^{n-1}, p, t, step) is explicit so a checkpoint can serialise it.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/boundary_ghosts.h"
#include "fsirun/fluid/convection.h"
#include "fsirun/fluid/darcy_region.h"
#include "fsirun/fluid/fluid_interface.h"
#include "fsirun/fluid/guard_scan.h"
#include "fsirun/fluid/mac_grid.h"
#include "fsirun/fluid/periodic_helmholtz.h"
#include "fsirun/fluid/pressure_solver.h"

namespace hv::fsi {

// Stability bound of the AB2 explicit viscous term (7-point Laplacian, 3-D).
inline constexpr double kMaxViscousNumber = 1.0 / 12.0;

struct FluidProperties {
  double rho = 1.0;     // g/cm^3
  double mu = 0.04;     // P = dyn s / cm^2
  bool stokes = false;  // drop the convective term
  ConvectionScheme convection = ConvectionScheme::kUpwindBiased3;
  // Carry grad p^n through the implicit damping (viscous.h); false = damping on the predictor
  // only (the leak of a damped wall is then first order in dt and independent of kappa).
  bool pressure_consistent_damping = true;
  // Convection computed row by row inside the momentum pass (the rows stay in cache; the same
  // numbers): StageTimes::convection is then 0 and StageTimes::viscous holds both.
  bool fuse_convection = true;
  // u*'s wall conditions and divergence taken plane by plane inside the momentum pass (the
  // same numbers; not with Crank-Nicolson): StageTimes::divergence is then 0 and
  // StageTimes::viscous holds it.
  bool fuse_divergence = true;
  // The ghost layers of the padded u^{n+1} filled inside the projection, plane by plane as it
  // writes the padded copy (the same numbers): StageTimes::ghosts is then ~0 and
  // StageTimes::projection holds it. Refilled at the next step where a wall's normal velocity
  // changed in between.
  bool fuse_ghosts = true;
  // Viscosity by Crank-Nicolson (PeriodicHelmholtz): no nu dt / h^2 limit. Periodic boxes
  // without damping only (refused otherwise); false = explicit AB2, limited to 1/12.
  bool crank_nicolson = false;
  // The Darcy region (darcy_region.h): H = 0 at the DOFs whose neighbours within
  // darcy_margin_cells all have kappa dt / rho >= darcy_kappa_dt_min (fused convection only).
  // darcy_kappa_dt_min = 0: the whole balance everywhere.
  double darcy_kappa_dt_min = 100.0;
  int darcy_margin_cells = 3;
};

// Wall-clock seconds spent per stage, summed over steps.
struct StageTimes {
  double ghosts = 0, convection = 0, viscous = 0, divergence = 0, pressure = 0, projection = 0;
  long steps = 0;
  long pressure_iterations = 0;
  double total() const {
    return ghosts + convection + viscous + divergence + pressure + projection;
  }
};

// The explicit step state.
struct FluidState {
  FaceField u;       // u^n
  FaceField h_prev;  // H^{n-1} = -rho N^{n-1} + mu L u^{n-1} (valid when step > 0)
  CellField p;       // p^{n-1/2}, dyn/cm^2
  double t = 0.0;
  long step = 0;
};

class NavierStokes : public FluidInterface {
 public:
  NavierStokes(const MacGrid& g, const BoxBoundary& bc, FluidProperties props,
               PressureSolverOptions popt = {});

  // FluidInterface
  const MacGrid& grid() const override { return g_; }
  const FaceField& velocity() const override { return s_.u; }
  const FaceField& previous_velocity() const override { return u_prev_; }
  void advance(const FaceField& body_force, double dt) override;
  GhostRule ghost_rule(int component, int axis, int side) const override;
  double time() const override { return s_.t; }

  // Advance without an IB force (only the constant body force, if set).
  void advance(double dt);

  // Settable every step (the aortic case: P_LV at the inlet opening, P_Ao at the outlet).
  BoxBoundary& boundary() { return bc_; }
  const BoxBoundary& boundary() const { return bc_; }
  // Brinkman damping coefficient kappa (g/(cm^3 s)) per face DOF of component d; empty = off.
  void set_damping(int d, std::vector<double> kappa);
  const std::array<std::vector<double>, 3>& damping() const { return kappa_; }
  // The same arrays for an in-place update of a few DOFs between steps (the aortic case's
  // backflow damping): set_damping takes a whole field, which is a 14 MB copy on the coarse
  // grid. Sizes must not change; an empty component stays off. Only the DOFs named by
  // set_variable_damping() may change this way (the Darcy region is not recomputed).
  std::array<std::vector<double>, 3>& damping_in_place() { return kappa_; }
  // Per component the DOFs whose kappa damping_in_place() changes between steps: they and
  // their neighbours stay out of the Darcy region (darcy_region.h).
  void set_variable_damping(std::array<std::vector<size_t>, 3> dofs);
  // A constant body force density (dyn/cm^3), added to any force given to advance().
  void set_constant_force(std::array<double, 3> f) { const_force_ = f; }

  const FluidState& state() const { return s_; }
  // For writing the state (initial fields, restart): marks the padded copy of u stale, so the
  // next step refills it from u. (Reads go through state(), which keeps the copy.)
  FluidState& mutable_state() {
    pad_current_ = false, ghosts_current_ = false;
    return s_;
  }
  const CellField& pressure() const { return s_.p; }
  const FluidProperties& properties() const { return props_; }
  // Enforces the prescribed normal velocity on wall DOFs (call after setting an initial u).
  void apply_velocity_conditions(FaceField& u) const;
  void apply_velocity_conditions(FaceField& u, int k_lo, int k_hi) const;  // face planes k_lo..k_hi

  // Diagnostics.
  // max |u| over the DOFs (cm/s); NaN if some value is NaN or infinite. Right after a step
  // this is the projection's own scan (no pass of its own).
  double max_velocity() const;
  // Every pressure value finite (the projection's scan right after a step).
  bool pressure_finite() const;
  double max_divergence() const;  // max |div u| over cells (1/s)
  double kinetic_energy() const;  // 1/2 rho sum u^2 h^3 (erg), face-DOF quadrature
  // Outward flux (ml/s) through face f, or through its opening o (o >= 0, mixed faces).
  double face_flux(int f, int opening = -1) const;
  const StageTimes& times() const { return times_; }
  // The Darcy region of the last step (darcy_region.h; empty before the first step).
  const DarcyRegion& darcy_region() const { return darcy_; }
  const PressureSolveReport& last_pressure_report() const { return last_report_; }
  const PressureSolver& pressure_solver() const { return psolve_; }
  // div = (div u) * scale, the two products rounded in that order (scale 1 is exact).
  void divergence(const FaceField& u, CellField& div, double scale = 1.0) const;
  void divergence_plane(const FaceField& u, CellField& div, double scale,
                        int k) const;  // cell plane k

 private:
  // The stages of advance(), in order (navier_stokes.cc states each one's equation).
  void check_viscous_stability(double dt) const;
  void fill_ghosts();
  void explicit_convection();
  bool predict_velocity(const FaceField& body_force, double dt);
  void solve_pressure(double dt, bool rhs_ready);
  void correct_velocity(double dt);
  void update_darcy_region(double dt);  // darcy_ for kappa_ and dt

  MacGrid g_;
  BoxBoundary bc_;
  FluidProperties props_;
  PressureSolver psolve_;
  FluidState s_;
  FaceField u_prev_;
  FaceField zero_force_;
  PaddedField pad_;
  GhostFill ghost_fill_;
  bool pad_current_ = false;     // pad_'s interior holds s_.u (written by the projection)
  bool ghosts_current_ = false;  // and its ghosts too, filled with the wall velocities below
  std::array<double, 6> ghost_wall_velocity_{};
  GuardScan u_scan_, p_scan_;  // the projection's scans of u^{n+1} and p (valid while pad_current_)
  std::array<std::vector<double>, 3> kappa_;
  std::array<std::vector<size_t>, 3> variable_damping_;
  DarcyRegion darcy_;  // for darcy_dt_; recomputed when kappa_ or dt changes
  double darcy_dt_ = 0.0;
  std::array<double, 3> const_force_{0, 0, 0};
  FaceField force_buf_;
  StageTimes times_;
  PressureSolveReport last_report_;
  std::unique_ptr<PeriodicHelmholtz> helmholtz_;  // Crank-Nicolson only
};

}  // namespace hv::fsi
