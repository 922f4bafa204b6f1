#include "fsirun/aortic/windkessel.h"

#include <stdexcept>

#include "common/units.h"

namespace hv::fsi::aortic {

RcrWindkessel::RcrWindkessel(const WindkesselParams& p, double p_lv_initial_cgs,
                             double p_lv_ramp_start_cgs)
    : p_(p), p_ramp_start_(p_lv_ramp_start_cgs) {
  if (!(p.R_p >= 0 && p.C > 0 && p.R_d > 0))
    throw std::invalid_argument("windkessel: need R_p >= 0, C > 0, R_d > 0");
  if (!(p.equal_pressure_until_s <= p.rcr_on_time_s))
    throw std::invalid_argument("windkessel: equal_pressure_until_s > rcr_on_time_s");
  p_wk_ = units::mmhg_to_cgs(p.P_wk0_mmHg);
  p_ao_ = p.initial_equal_to_ventricle ? p_lv_initial_cgs : p_wk_;
}

void RcrWindkessel::update(double t_n, double dt, double q_out, double p_lv_tn) {
  const double t_eq = p_.equal_pressure_until_s, t_on = p_.rcr_on_time_s;
  if (t_n < t_eq) {
    p_ao_ = p_lv_tn;  // phase 1: the outlet sees the ventricle's pressure
    return;
  }
  if (t_n < t_on) {
    // phase 2: linear ramp from P_LV(0.1 s) at t_eq to P_Wk0 at t_on, plus the total
    // resistance drop of the current outflow
    const double p_wk0 = units::mmhg_to_cgs(p_.P_wk0_mmHg);
    const double p_lin =
        p_ramp_start_ * (t_n - t_on) / (t_eq - t_on) + p_wk0 * (t_n - t_eq) / (t_on - t_eq);
    p_ao_ = p_lin + (p_.R_p + p_.R_d) * q_out;
    return;
  }
  // phase 3: backward Euler on C dP_Wk/dt = Q - P_Wk/R_d; then P_Ao = P_Wk + R_p Q
  const double c_dt = p_.C / dt;
  p_wk_ = (c_dt * p_wk_ + q_out) / (c_dt + 1.0 / p_.R_d);
  p_ao_ = p_wk_ + p_.R_p * q_out;
}

std::vector<double> RcrWindkessel::state() const { return {p_wk_, p_ao_, p_ramp_start_}; }

void RcrWindkessel::restore(const std::vector<double>& s) {
  if (s.size() != 3) throw std::invalid_argument("windkessel: state must hold 3 values");
  p_wk_ = s[0];
  p_ao_ = s[1];
  p_ramp_start_ = s[2];
}

}  // namespace hv::fsi::aortic
