// The aortic time loop: a run file with a `circulation:` section is an aortic case.
// The driver (driver.cc) dispatches here. Per step n (t_n = n dt), fsi-spec.md §2.1:
//   P_LV(t_n) at the inlet opening, P_Ao (Windkessel, after step n-1) at the outlet opening,
//   backflow damping from the previous fluxes, IB step (valve + scaffold mounted by
//   valve_mount) or fluid step, guards (NaN, CFL > guards.cfl_max, marker leaving the box:
//   hv::GuardError -> exit 4), Windkessel update with Q_outlet, series.csv row, fields,
//   lagrangian/*.vtp, checkpoint every checkpoint.interval_steps and on SIGINT/SIGTERM.
//
// Extra keys of the run file read here:
//   lagrangian_every_steps: 100        # lagrangian/<structure>_NNNNNN.vtp (0: final only)
//   checkpoint: {interval_steps: 1000, keep: 3}   # DIR/checkpoints/checkpoint_<step>.hvc
//   guards: {cfl_max: 0.5}
//   closed_valve_wall: {thickness_cm: 0.2, kappa_factor: 1000}   # leak test: a damped disc
//                                      # (kappa_factor x 0.25 rho/dt) replaces the leaflets
// Q_valve is the flux (ml/s, along the annulus normal) through the valve's .inst meter 0 (the
// annulus ring, moving with the markers; fsirun/ib/ring_meter.h), as the reference's
// IBInstrumentPanel; the flux through the grid face plane nearest the annulus centre within
// the annulus radius is the extra column Q_annulus_plane_ml_per_s (it is Q_valve when the run
// has no valve .inst; NaN when the annulus normal is not axis aligned).
#pragma once

#include <string>

#include "common/params.h"
#include "fsirun/run/driver.h"

namespace hv::fsi {

// root: the loaded run file (nothing read yet). resume: continue from the last checkpoint in
// opt.out_dir (bit-identical for the same thread count).
int run_aortic(const DriverOptions& opt, ParamMap& root, bool resume);

// main.cc's --resume: loads the file; refuses a run file without `circulation:` (exit 2).
int run_aortic_resume(const DriverOptions& opt);

}  // namespace hv::fsi
