// Outlet three-element (RCR) Windkessel with the reference's start-up (fsi-spec.md §2.3).
//
//   C dP_Wk/dt = Q_Ao - P_Wk / R_d,        P_Ao = P_Wk + R_p Q_Ao
// advanced after each completed step n -> n+1 by backward Euler with the outflow Q_Ao
// computed from u^{n+1} (positive out of the box):
//   P_Wk <- ((C/dt) P_Wk + Q_Ao) / (C/dt + 1/R_d)
// Start-up phases, decided on the START time t_n of the step just completed:
//   t_n <  t_equal (0.02 s):      P_Ao = P_LV(t_n)                       (P_Wk untouched)
//   t_equal <= t_n < t_on (0.2 s): P_Ao = P_lin(t_n) + (R_p + R_d) Q_Ao   (P_Wk untouched)
//        P_lin(t) = P_min (t - t_on)/(t_equal - t_on) + P_Wk0 (t - t_equal)/(t_on - t_equal),
//        P_min = the LV table value at index floor(0.1 s / dt)
//   t_n >= t_on:                   the RCR update above, starting from P_Wk = P_Wk0
// Construction sets P_Ao = P_LV table value at index 0 (P_initial_aorta_equal_to_ventricle).
// Everything inside is cgs: dyn/cm^2, cm^3/s, dyn s/cm^5, cm^5/dyn.
#pragma once

#include <string>
#include <vector>

namespace hv {
class ParamMap;
}

namespace hv::fsi::aortic {

struct WindkesselParams {
  double R_p = 83.6698220729;            // proximal resistance, dyn s/cm^5
  double C = 0.00167055364456;           // compliance, cm^5/dyn
  double R_d = 1287.64596307;            // distal resistance, dyn s/cm^5
  double P_wk0_mmHg = 94.0;              // initial Windkessel pressure
  double equal_pressure_until_s = 0.02;  // t_equal: P_Ao = P_LV before this
  double rcr_on_time_s = 0.2;            // t_on: the RCR runs from this time
  double ramp_start_lv_time_s = 0.1;     // P_min = LV table value at index floor(this / dt)
  bool initial_equal_to_ventricle = true;

  // Reads section `windkessel:` (keys named as the members; R_p_cgs, C_cgs, R_d_cgs).
  static WindkesselParams from_params(hv::ParamMap& m);
};

class RcrWindkessel {
 public:
  // p_lv_initial / p_lv_ramp_start: the LV table values at index 0 and floor(0.1/dt), cgs.
  RcrWindkessel(const WindkesselParams& p, double p_lv_initial_cgs, double p_lv_ramp_start_cgs);

  // After step n -> n+1 (start time t_n, step dt): q_out = Q_Ao from u^{n+1} (cm^3/s),
  // p_lv_tn = the LV pressure step n used (cgs).
  void update(double t_n, double dt, double q_out_cgs, double p_lv_tn_cgs);

  double P_Ao() const { return p_ao_; }  // dyn/cm^2, for the next step's outlet traction
  double P_Wk() const { return p_wk_; }  // dyn/cm^2
  const WindkesselParams& params() const { return p_; }

  // The state for checkpoints: {P_Wk, P_Ao, p_lv_ramp_start}, cgs. restore() checks the size.
  std::vector<double> state() const;
  void restore(const std::vector<double>& s);

 private:
  WindkesselParams p_;
  double p_wk_ = 0.0, p_ao_ = 0.0, p_ramp_start_ = 0.0;
};

}  // namespace hv::fsi::aortic
