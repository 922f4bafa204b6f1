// The aortic case seen by the driver: the box-face conditions with the vessel's inlet and
// outlet openings, the damping field, the circulation model stepped once per step, the
// series.csv row, the checkpoint entries and run_info.yaml (RUN DIRECTORY CONTRACT).
//
// What the driver calls (the fluid solver is fsirun/fluid/navier_stokes.h):
//   AorticCase ac(AorticCaseConfig::from_params(root), grid, dt, rho);
//   BoxBoundary bc(grid, ac.face_conditions());          // inlet/outlet openings are index 0
//   NavierStokes ns(grid, bc, ...);
//   auto k = ac.damping(); for d: ns.set_damping(d, k[d]);   // outside the vessel + wall layer
//   IB: mount the valve + scaffold with ac.valve_mount() (if a valve: section is given)
//   each step n (t_n = n dt):
//     ns.boundary().set_opening_pressure(ac.inlet_face(), 0, ac.inlet_pressure());   // P_LV(t_n)
//     ns.boundary().set_opening_pressure(ac.outlet_face(), 0, ac.outlet_pressure()); // P_Ao
//     ... IB step / ns.advance ...
//     ac.after_step(t_n, -ns.face_flux(ac.inlet_face(), 0), ns.face_flux(ac.outlet_face(), 0),
//                   q_valve);                          // Windkessel update, t_n -> t_{n+1}
//     if (series.due(n + 1)) series.append(ac.series_row());
//   checkpoint: ac.save(ckpt) / ac.load(ckpt); series.sync().
// Time lag as the reference (fsi-spec.md §2.1): a step applies P_LV at its start time and
// the P_Ao computed after the previous step.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fsirun/aortic/checkpoint.h"
#include "fsirun/aortic/circulation_params.h"
#include "fsirun/aortic/lv_waveform.h"
#include "fsirun/aortic/valve_mount.h"
#include "fsirun/aortic/vessel.h"
#include "fsirun/aortic/windkessel.h"
#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/damping.h"
#include "fsirun/fluid/mac_grid.h"

namespace hv {
class ParamMap;
}

namespace hv::fsi::aortic {

struct AorticCaseConfig {
  CirculationParams circulation;
  VesselParams vessel;
  std::optional<ValveParams> valve;
  double boundary_layer_cm = 0.1;  // §2.5 (1): cosine weight over this distance from a face
  // Reads the top-level `circulation:`, `vessel:` and optional `valve:` sections (done() on
  // each; the caller calls root.done() after its own sections). For tests: a run file goes
  // through RunFile::parse (fsirun/run/run_file.h), which reads them the same way.
  static AorticCaseConfig from_params(hv::ParamMap& root);
};

class AorticCase {
 public:
  AorticCase(const AorticCaseConfig& cfg, const MacGrid& g, double dt, double rho);

  // -x, +x, -y, +y, -z, +z: the inlet and outlet faces kMixed with one opening each (the
  // rings' polygons), the other lower faces zero traction, the other upper faces walls.
  std::array<FaceCondition, 6> face_conditions() const;
  int inlet_face() const { return face_id(vessel_.inlet.axis, vessel_.inlet.side); }
  int outlet_face() const { return face_id(vessel_.outlet.axis, vessel_.outlet.side); }

  // kappa per face DOF (g/(cm^3 s)), kappa0 = 0.25 rho/dt:
  //   wall layer (§2.5 (1)): kappa0 * sum over faces of 0.5 (1 + cos(pi d / 0.1 cm)) for
  //     d < 0.1 cm, within 2 cells of each face, on every DOF outside the openings;
  //   outside the vessel (§2.5 (3)): kappa0 x vessel.outside_kappa_factor where the layer left 0
  //   and the mask says outside (the larger of the two where the factor exceeds 1).
  // The backflow part inside the openings (normal component, only where u disagrees with
  // the net flux's sign) changes every step and is not in this static field.
  DampingField damping() const;

  // The backflow part of §2.5 (1), once per step before the fluid solve: every normal DOF
  // within 2 cells (and 0.1 cm) of the inlet/outlet face and inside that opening's polygon
  // gets kappa0 * w (cosine weight) where its velocity disagrees in sign with the net flux
  // through the opening at the end of the previous step (none at step 0, when the stored
  // fluxes are 0), else 0 (an opening's DOFs lie in the vessel's cross-section, never outside-
  // damped). Touches only those DOFs of k.
  void update_backflow_damping(const FaceField& u, DampingField& k) const;
  size_t backflow_dofs() const { return backflow_.size(); }
  // Per component the face DOFs whose kappa update_backflow_damping() sets.
  std::array<std::vector<size_t>, 3> backflow_dof_indices() const;

  double inlet_pressure() const { return lv_pressure_cgs_; }     // dyn/cm^2, P_LV(t_n)
  double outlet_pressure() const { return windkessel_.P_Ao(); }  // dyn/cm^2
  // Sets P_LV for the step starting at t_n (the table value, §2.2 step 4).
  void begin_step(double t_n);
  // After step n -> n+1: fluxes in ml/s (Q_inlet into the domain, Q_outlet out of it).
  void after_step(double t_n, double q_inlet, double q_outlet, double q_valve);

  // t_{n+1}, P_LV(t_{n+1}), P_Ao, P_Wk (mmHg), Q_inlet, Q_outlet, Q_valve (ml/s).
  std::vector<double> series_row() const;

  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);

  // run_info.yaml of the contract (valve frame only when a valve is mounted).
  std::string run_info_yaml(long output_interval_steps, double cycles,
                            const std::string& valve_name) const;

  const Vessel& vessel() const { return vessel_; }
  const LvWaveform& lv() const { return lv_; }
  const RcrWindkessel& windkessel() const { return windkessel_; }
  std::optional<ValveMount> valve_mount() const { return mount_; }
  std::vector<uint8_t> lumen() const { return lumen_cells(vessel_.mask, g_); }

 private:
  AorticCaseConfig cfg_;
  MacGrid g_;
  double dt_, rho_;
  LvWaveform lv_;
  Vessel vessel_;
  RcrWindkessel windkessel_;
  std::optional<ValveMount> mount_;
  double lv_pressure_cgs_ = 0.0;
  double t_ = 0.0;  // t_{n+1} after after_step
  double q_inlet_ = 0, q_outlet_ = 0, q_valve_ = 0;
  struct BackflowDof {
    size_t index;   // face DOF of the opening's normal component
    double weight;  // 0.5 (1 + cos(pi d / L))
    bool inlet;     // which opening
  };
  std::vector<BackflowDof> backflow_;
  void build_backflow_dofs();
};

}  // namespace hv::fsi::aortic
