// The fluid sections of a run file (the whole file: fsirun/run/run_file.h), validated in full
// before anything is written (hv::ParamMap: unknown keys rejected, file:line:col messages).
//
//   box:
//     lo_cm: [0, 0, 0]
//     cells: [32, 16, 16]
//     h_cm: 0.0625                    # or extents_cm: [2, 1, 1] (must give one uniform h)
//   faces:                            # x_lo x_hi y_lo y_hi z_lo z_hi; default velocity (wall)
//     x_lo: {kind: traction, pressure_mmHg: 0}
//     x_hi:
//       kind: mixed                   # traction inside the openings, wall elsewhere
//       openings:
//         - name: inlet
//           pressure_mmHg: 1.0        # or pressure_dyn_per_cm2
//           circle: {centre_cm: [0.5, 0.5], radius_cm: 0.2, vertices: 64}
//           # or polygon_cm: [a0, b0, a1, b1, ...] (tangential coordinates, see
//           #    boundary_conditions.h) or ring_file: ring.vertex (x y z points; projected)
//     y_lo: {kind: velocity, normal_velocity_cm_per_s: 0}
//     z_lo: {kind: periodic}          # both faces of the axis
//   fluid: {rho_g_per_cm3: 1.0, mu_poise: 0.04, convection: upwind_biased3, viscous: explicit}
//                                     # upwind_biased3 | upwind2 | centred2 | none (Stokes);
//                                     # viscous: explicit (AB2, nu dt/h^2 <= 1/12) |
//                                     #   crank_nicolson (every axis periodic, no damping)
//   initial: {kind: zero}             # zero | taylor_green (amplitude_cm_per_s) | uniform
//                                     #   (velocity_cm_per_s: [u, v, w])
//   body_force_dyn_per_cm3: [0, 0, 0]
//   damping:                          # optional Brinkman region (implicit)
//     outside_cylinder: {axis: 0, centre_cm: [0, 0.5, 0.5], radius_cm: 0.4}
//     kappa_factor: 0.25              # kappa = factor rho / dt
//   time: {dt_s: 1e-4, end_time_s: 0.1, output_every_steps: 100}   # or steps: N
//   pressure_solver: {mixed_face_method: auto, max_capacitance_cells: 8000,
//                     mixed_preconditioner: wall, tolerance: 1e-14, max_iterations: 200,
//                     fftw_planner: estimate}   # auto = capacitance when a traction face exists
//                                               # (pressure_solver.h), else PCG
//   structures: [...]                 # optional, parsed by the IB method (fsirun/ib/ib_method.h)
#pragma once

#include <array>
#include <optional>
#include <string>

#include "common/params.h"
#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/mac_grid.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/fluid/pressure_solver.h"

namespace hv::fsi {

struct CylinderDamping {
  int axis = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double kappa_factor = 0.25;
};

struct RunConfig {
  MacGrid grid;
  std::array<FaceCondition, 6> faces;
  FluidProperties fluid;
  std::string initial = "zero";
  double initial_amplitude = 1.0;
  std::array<double, 3> initial_velocity{0, 0, 0};
  std::array<double, 3> body_force{0, 0, 0};
  std::optional<CylinderDamping> damping;
  double dt = 0.0;
  long steps = 0;
  long output_every = 0;  // 0: only the final state
  PressureSolverOptions pressure;
  bool has_structures = false;
  std::string base_dir = ".";
};

// The sections' readers, called in this order by RunFile::parse (fsirun/run/run_file.h), each
// with its section (done() on it). Throws hv::InputError (file:line:col: key: what).
void read_box(ParamMap& box, RunConfig& c);      // c.grid without its periodic axes
void read_faces(ParamMap& faces, RunConfig& c);  // c.faces, the periodic axes (needs base_dir)
void read_fluid(ParamMap& fluid, RunConfig& c);
void read_initial(ParamMap& initial, RunConfig& c);
void read_time(ParamMap& time, RunConfig& c);  // dt, steps, cadence (after the fluid)
CylinderDamping read_damping(ParamMap& damping);
PressureSolverOptions read_pressure_solver(ParamMap& pressure_solver);

const char* face_name(int f);  // "x_lo", "x_hi", ...

}  // namespace hv::fsi
