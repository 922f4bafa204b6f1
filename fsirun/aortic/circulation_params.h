// The `circulation:` section of an aortic run file: the cycle, the LV pressure at the inlet
// (lv_waveform.h) and the RCR Windkessel at the outlet (windkessel.h), plus the series.csv
// cadence. Defaults are the reference's values (fsi-spec.md §2.2, §2.3).
//
//   circulation:
//     cycle_s: 0.8
//     series_interval_steps: 1       # one series.csv row every k steps
//     lv_pressure:
//       source: reference            # reference | knots | table
//       knots_t_s: [...]             # source: knots (equal lengths, t strictly increasing)
//       knots_P_mmHg: [...]
//       table_csv: lv.csv            # source: table (columns t_s,P_mmHg; relative to this file)
//       sample_dt_s: 5.0e-6
//       smoothing_radius_s: 0.05
//       n_coefficients: 600          # 599 harmonics used, as the reference's reader
//       reference_lag: true          # the one-sample lag of the Matlab convolution
//     windkessel:
//       R_p_cgs: 83.6698220729       # dyn s/cm^5
//       C_cgs: 0.00167055364456      # cm^5/dyn
//       R_d_cgs: 1287.64596307       # dyn s/cm^5
//       P_wk0_mmHg: 94
//       equal_pressure_until_s: 0.02
//       rcr_on_time_s: 0.2
//       ramp_start_lv_time_s: 0.1
//       initial_equal_to_ventricle: true
#pragma once

#include "fsirun/aortic/lv_waveform.h"
#include "fsirun/aortic/windkessel.h"

namespace hv {
class ParamMap;
}

namespace hv::fsi::aortic {

struct CirculationParams {
  double cycle_s = 0.8;
  long series_interval_steps = 1;
  LvWaveformParams lv;
  WindkesselParams windkessel;
  // Reads the `circulation:` mapping and calls done() on it and its sub-maps.
  static CirculationParams from_params(hv::ParamMap& m);
};

}  // namespace hv::fsi::aortic
