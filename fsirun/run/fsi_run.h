// The fsirun driver: one run of a run file (run_file.h), read as the run itself:
//
//   read the inputs       the run file, the fluid, the aortic case (vessel, circulation)
//   mount the structures  the valve and scaffold at the vessel's annulus, a target wall
//   open the outputs      claim DIR, run.log, config.yaml, run_info.yaml
//   restore a checkpoint  with --resume: the state of the last checkpoint in DIR/checkpoints
//   per step n -> n+1 (t_n = n dt, fsi-spec.md §2.1):
//     set the boundary pressures  P_LV(t_n) at the inlet, P_Ao at the outlet, backflow damping
//     advance                     IB midpoint step (fsirun/ib/ib_method.h) or a fluid step
//     check the guards            finite u and p, CFL <= cfl_max, markers inside the box
//     measure the flows           Q_inlet, Q_outlet, Q_valve
//     update the Windkessel       with Q_outlet (fsirun/aortic/windkessel.h)
//     write the outputs           series.csv, fields/*.vti, lagrangian/*.vtp
//     checkpoint                  every checkpoint.interval_steps and on SIGINT/SIGTERM
//
// A box-only run (no `circulation:`, the verification cases) is the same run with the aortic
// parts absent: no boundary pressures, flows or Windkessel, no checkpoints; series.csv holds
// the fluid's diagnostics (max |u|, kinetic energy, max div u, the fluxes through the faces)
// at the output steps, the guards are checked every 16 steps with CFL <= 1.
//
// Q_valve is the flux (ml/s, along the annulus normal) through the valve's .inst meter 0 (the
// annulus ring, moving with the markers; fsirun/ib/ring_meter.h), as the reference's
// IBInstrumentPanel; the flux through the grid face plane nearest the annulus centre within
// the annulus radius is the extra column Q_annulus_plane_ml_per_s (it is Q_valve when the run
// has no valve .inst; NaN when the annulus normal is not axis aligned).
#pragma once

#include <memory>
#include <string>

#include "common/vtk_xml.h"

namespace hv::fsi {

struct DriverOptions {
  std::string config_path;
  std::string out_dir;
  bool print_config = false;  // print the resolved configuration and exit, writing nothing
  int threads = 0;            // 0: OpenMP default
  bool verbose = false;       // debug-level log (one solver report per step)
  bool resume = false;        // continue the run in out_dir from its last checkpoint
  bool overwrite = false;     // replace an earlier run's outputs in out_dir
  bool vtk_raw = false;       // .vti/.vtp frames uncompressed (default zlib, common/vtk_xml.h)
  vtk::Encoding vtk_encoding() const {
    return vtk_raw ? vtk::Encoding::kAppendedRaw : vtk::Encoding::kAppendedZlib;
  }
};

class FsiRun {
 public:
  explicit FsiRun(DriverOptions opt);
  ~FsiRun();
  // The process exit code (0, or 128 + the signal that stopped the run); throws
  // hv::InputError / GuardError / ConvergenceError (exit codes by hv::run_guarded).
  int run();

 private:
  struct State;
  void read_inputs();
  void build_fluid();
  void build_aortic_fluid();
  void add_closed_valve_wall();
  void mount_structures();
  void add_vessel_wall_targets();
  void hold_structures_by_damping();
  bool print_config();
  void open_outputs();
  void log_setup();
  void prepare_flow_meters();
  void read_lagrangian_lines();
  void restore_checkpoint();
  void set_boundary_pressures();
  void advance();
  void check_guards();
  void measure_flows();
  void update_windkessel();
  void write_outputs();
  bool checkpoint_due() const;
  void write_checkpoint();
  void save_checkpoint();
  bool stop_requested();
  void report_progress();
  void write_fields();
  void write_lagrangian();
  void write_box_series();
  void report_times() const;

  DriverOptions opt_;
  std::unique_ptr<State> s_;
};

}  // namespace hv::fsi
