// The run file: its root is parsed here and nowhere else; each part gets its section.
//
//   box, faces, fluid, initial, body_force_dyn_per_cm3, damping, time, pressure_solver
//                                  RunConfig (run_config.h)
//   an aortic case (`circulation:` present):
//     lagrangian_every_steps: 100        # lagrangian/<structure>_NNNNNN.vtp (0: final only)
//     checkpoint: {interval_steps: 1000, keep: 3}   # DIR/checkpoints/checkpoint_<step>.hvc
//     guards: {cfl_max: 0.5}
//     closed_valve_wall: {thickness_cm: 0.2, kappa_factor: 1000}   # leak test: a damped disc
//                                        # (kappa_factor x 0.25 rho/dt) replaces the leaflets
//     circulation, vessel, valve       AorticCaseConfig (fsirun/aortic/aortic_case.h)
//   structures                         the IB method's list (fsirun/ib/ib_method.h)
//
// The sections are read in this order (it is the order of the resolved configuration that
// config.yaml and the checkpoints hold). A box-only run (no `circulation:`) refuses the aortic
// keys as unknown.
#pragma once

#include <optional>
#include <string>

#include "common/params.h"
#include "fsirun/aortic/aortic_case.h"
#include "fsirun/run/run_config.h"

namespace hv::fsi {

struct AorticRunKeys {
  long lagrangian_every = 0;
  long checkpoint_every = 0;  // 0: only on a signal
  long checkpoint_keep = 3;
  double cfl_max = 0.5;
  double closed_valve_wall_cm = 0.0;          // > 0: a damped disc of this thickness at the annulus
  double closed_valve_kappa_factor = 1000.0;  // its damping, x 0.25 rho/dt
};

struct RunFile {
  ParamMap root;
  RunConfig run;
  std::optional<AorticRunKeys> keys;               // an aortic case only
  std::optional<aortic::AorticCaseConfig> aortic;  // absent: a box-only run
  std::optional<ParamList> structures;             // `structures:`, for IBMethod::from_list

  // Loads and validates path up to the structures (their entries are read by the IB method;
  // call done() after it). Throws hv::InputError (file:line:col: key: what). aortic_only (the
  // flag that needs it: "--resume", "--export-ibamr"): a box-only file is refused first.
  static RunFile parse(const std::string& path, const char* aortic_only = nullptr);
  static RunFile parse(ParamMap root);
  // Every key used (unknown keys are errors); the resolved configuration.
  std::string done();
};

}  // namespace hv::fsi
