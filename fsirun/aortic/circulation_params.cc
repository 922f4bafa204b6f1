#include "fsirun/aortic/circulation_params.h"

#include <filesystem>

#include "common/errors.h"
#include "common/params.h"

namespace hv::fsi::aortic {

LvWaveformParams LvWaveformParams::from_params(hv::ParamMap& m) {
  LvWaveformParams p;
  const std::string source = m.choice("source", "reference", {"reference", "knots", "table"});
  p.sample_dt_s = m.number("sample_dt_s", p.sample_dt_s, Range{1e-7, 1e-3, false, false});
  p.smoothing_radius_s =
      m.number("smoothing_radius_s", p.smoothing_radius_s, Range::non_negative());
  p.n_coefficients = int(m.integer("n_coefficients", p.n_coefficients, Range::closed(2, 20000)));
  p.reference_lag = m.boolean("reference_lag", p.reference_lag);
  if (source == "knots") {
    const auto t = m.numbers("knots_t_s", 0, Range::non_negative());
    const auto P = m.numbers("knots_P_mmHg", 0);
    if (t.size() != P.size()) m.fail("knots_P_mmHg", "needs as many values as knots_t_s");
    if (t.size() < 2) m.fail("knots_t_s", "needs at least two knots");
    for (size_t i = 0; i < t.size(); ++i) {
      if (i > 0 && !(t[i] > t[i - 1])) m.fail("knots_t_s", "times must increase strictly");
      p.knots.emplace_back(t[i], P[i]);
    }
  } else if (source == "table") {
    std::string f = m.string("table_csv");
    if (!std::filesystem::path(f).is_absolute())
      f = (std::filesystem::path(m.file_dir()) / f).string();
    p.table_csv = f;
  }
  return p;
}

WindkesselParams WindkesselParams::from_params(hv::ParamMap& m) {
  WindkesselParams p;
  p.R_p = m.number("R_p_cgs", p.R_p, Range::non_negative());
  p.C = m.number("C_cgs", p.C, Range::positive());
  p.R_d = m.number("R_d_cgs", p.R_d, Range::positive());
  p.P_wk0_mmHg = m.number("P_wk0_mmHg", p.P_wk0_mmHg, Range::closed(-50, 300));
  p.equal_pressure_until_s =
      m.number("equal_pressure_until_s", p.equal_pressure_until_s, Range::non_negative());
  p.rcr_on_time_s = m.number("rcr_on_time_s", p.rcr_on_time_s, Range::non_negative());
  p.ramp_start_lv_time_s =
      m.number("ramp_start_lv_time_s", p.ramp_start_lv_time_s, Range::non_negative());
  p.initial_equal_to_ventricle =
      m.boolean("initial_equal_to_ventricle", p.initial_equal_to_ventricle);
  if (p.equal_pressure_until_s > p.rcr_on_time_s)
    m.fail("equal_pressure_until_s", "must not exceed rcr_on_time_s");
  return p;
}

CirculationParams CirculationParams::from_params(hv::ParamMap& m) {
  CirculationParams c;
  c.cycle_s = m.number("cycle_s", c.cycle_s, Range::positive());
  c.series_interval_steps =
      m.integer("series_interval_steps", c.series_interval_steps, Range::at_least(1));
  if (auto lv = m.optional_map("lv_pressure")) {
    c.lv = LvWaveformParams::from_params(*lv);
    lv->done();
    if (!c.lv.table_csv.empty()) {
      try {
        c.lv.knots = read_pressure_table_csv(c.lv.table_csv, c.cycle_s);
      } catch (const InputError& e) {
        lv->fail("table_csv", e.what());
      }
    }
    for (const auto& [t, P] : c.lv.knots)
      if (t > c.cycle_s) lv->fail("knots_t_s", "a knot lies after cycle_s");
  }
  c.lv.cycle_s = c.cycle_s;
  if (auto wk = m.optional_map("windkessel")) {
    c.windkessel = WindkesselParams::from_params(*wk);
    wk->done();
  }
  m.done();
  return c;
}

}  // namespace hv::fsi::aortic
