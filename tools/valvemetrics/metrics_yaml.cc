#include "tools/valvemetrics/metrics_yaml.h"

#include "common/atomic_file.h"
#include "common/cli.h"

#include <cstdio>
#include <sstream>

namespace hv::metrics {
namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

template <class V>
std::string seq(const V& v) {
  std::string o = "[";
  for (size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + num(double(v[i]));
  return o + "]";
}

}  // namespace

std::string metrics_yaml(const RunMetrics& r, const MetricsConfig& cfg) {
  std::ostringstream o;
  o << "# valvemetrics: fsi-spec.md §5 metrics of one run (lengths cm, areas cm^2, pressures mmHg,\n"
       "# volumes ml, times s of simulated time)\n";
  o << "program: " << quoted(version_string()) << "\n";
  o << "run_dir: " << quoted(r.run_dir) << "\n";
  o << "config: " << quoted(cfg.source) << "\n";
  o << "run:\n";
  o << "  grid_n: " << seq(r.info.grid_n) << "\n";
  o << "  h_cm: " << num(r.info.h_cm) << "\n";
  o << "  dt_s: " << num(r.info.dt_s) << "\n";
  o << "  cycle_s: " << num(r.info.cycle_s) << "\n";
  o << "  cycles: " << num(r.info.cycles) << "\n";
  o << "  output_interval_steps: " << r.info.output_interval_steps << "\n";
  o << "  time_scale: " << num(r.time_scale) << "\n";
  o << "valve:\n";
  o << "  name: " << quoted(r.valve_name) << "\n";
  o << "  N: " << r.N << "\n  j_max: " << r.j_max << "\n  k_max: " << r.k_max << "\n";
  o << "  layers: " << r.layers << "\n  n_leaflets: " << r.n_leaflets << "\n";
  o << "  annulus_diameter_cm: " << num(r.annulus_diameter_cm) << "\n";
  o << "systole:\n";
  o << "  orifice_area_cm2: " << num(r.orifice_area_cm2) << "\n";
  o << "  mean_gradient_mmHg: " << num(r.mean_gradient_mmHg) << "\n";
  o << "  peak_gradient_mmHg: " << num(r.peak_gradient_mmHg) << "\n";
  o << "  stroke_volume_ml: " << num(r.flow.stroke_volume_ml) << "\n";
  o << "  net_flow_cycle_ml: " << num(r.flow.net_flow_ml) << "\n";
  o << "  regurgitant_volume_ml: " << num(r.flow.regurgitant_volume_ml) << "\n";
  o << "  regurgitant_fraction: "
    << num(r.flow.stroke_volume_ml != 0 ? r.flow.regurgitant_volume_ml / r.flow.stroke_volume_ml : 0.0) << "\n";
  o << "  frame_time_s: " << num(r.systole_frame_time_s) << "\n";
  o << "  frame_target_time_s: " << num(cfg.systole_frame_s * r.time_scale) << "\n";
  o << "  frame_file: " << quoted(r.systole_frame_file) << "\n";
  o << "  orifice_boundary_points: " << r.orifice_boundary_points << "\n";
  o << "  orifice_boundary_loops: " << r.orifice_loops << "\n";
  o << "  orifice_alpha_per_cm2: " << num(r.orifice_alpha) << "\n";
  o << "  mean_gradient_window_s: " << seq(std::vector<double>{r.mean_window_first_s, r.mean_window_last_s}) << "\n";
  o << "  mean_gradient_frames: " << r.mean_window_frames << "\n";
  o << "  peak_gradient_window_s: " << seq(std::vector<double>{r.peak_window_first_s, r.peak_window_last_s}) << "\n";
  o << "  peak_gradient_frames: " << r.peak_window_frames << "\n";
  o << "  peak_gradient_time_s: " << num(r.peak_gradient_time_s) << "\n";
  o << "  lvot_slice_area_cm2: " << num(r.lvot_area_cm2) << "\n";
  o << "  stj_slice_area_cm2: " << num(r.stj_area_cm2) << "\n";
  auto plane = [&](const char* key, const Plane& p) {
    o << "  " << key << ": {origin_cm: [" << num(p.origin.x()) << ", " << num(p.origin.y()) << ", " << num(p.origin.z())
      << "], normal: [" << num(p.normal.x()) << ", " << num(p.normal.y()) << ", " << num(p.normal.z()) << "]}\n";
  };
  plane("lvot_plane", r.lvot_plane_used);
  plane("stj_plane", r.stj_plane_used);
  o << "  stroke_window_s: " << seq(std::vector<double>{r.flow.systole_start_time_s, r.flow.systole_end_time_s}) << "\n";
  o << "  ejection_end_found: " << (r.flow.ejection_end_found ? "true" : "false") << "\n";
  o << "  cycle_window_s: " << seq(std::vector<double>{r.flow.cycle_start_time_s, r.flow.cycle_end_time_s}) << "\n";
  o << "diastole:\n";
  o << "  frame_time_s: " << num(r.diastole_frame_time_s) << "\n";
  o << "  frame_target_time_s: " << num(cfg.diastole_frame_s * r.time_scale) << "\n";
  o << "  frame_file: " << quoted(r.diastole_frame_file) << "\n";
  for (size_t c = 0; c < r.leaflets.size(); ++c) {
    const auto& l = r.leaflets[c];
    o << "  leaflet_" << c + 1 << ":\n";
    o << "    geometric_height_cm: " << num(l.geometric_height_cm) << "\n";
    o << "    gh_over_r: " << num(l.gh_over_r) << "\n";
    o << "    billow_cm: " << num(l.billow_cm) << "\n";
    o << "    effective_height_cm: " << num(l.effective_height_cm) << "\n";
    o << "    effective_height_min_cm: " << num(l.effective_height_min_cm) << "\n";
    o << "    eh_over_gh: " << num(l.eh_over_gh) << "\n";
    o << "    ehmin_over_gh: " << num(l.ehmin_over_gh) << "\n";
    o << "    free_edge_length_cm: " << num(l.free_edge_length_cm) << "\n";
    o << "    f_over_d: " << num(l.f_over_d) << "\n";
  }
  o << "gradient_series:\n";
  o << "  t_s: " << seq(r.gradient_times_s) << "\n";
  o << "  dp_mmHg: " << seq(r.gradient_mmHg) << "\n";
  return o.str();
}

void write_metrics_yaml(const std::string& path, const RunMetrics& r, const MetricsConfig& cfg) {
  write_file_atomic(path, metrics_yaml(r, cfg));
}

}  // namespace hv::metrics
