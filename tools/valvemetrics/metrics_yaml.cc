#include "tools/valvemetrics/metrics_yaml.h"

#include <yaml-cpp/yaml.h>

#include "common/atomic_file.h"
#include "common/cli.h"

namespace hv::metrics {
namespace {

// Key: value with the value as written (numbers with 10 significant digits, the emitter's
// precision set below).
template <class V>
void kv(YAML::Emitter& e, const char* key, const V& v) {
  e << YAML::Key << key << YAML::Value << v;
}

template <class V>
void seq(YAML::Emitter& e, const char* key, const V& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& x : v) e << x;
  e << YAML::EndSeq;
}

void plane(YAML::Emitter& e, const char* key, const Plane& p) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  seq(e, "origin_cm", std::vector<double>{p.origin.x(), p.origin.y(), p.origin.z()});
  seq(e, "normal", std::vector<double>{p.normal.x(), p.normal.y(), p.normal.z()});
  e << YAML::EndMap;
}

double percent(double v, double of) { return of != 0 ? 100.0 * v / of : 0.0; }

}  // namespace

std::string metrics_yaml(const RunMetrics& r, const MetricsConfig& cfg) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::Comment(
      "valvemetrics: fsi-spec.md §5 metrics of one run (lengths cm, areas cm^2, pressures mmHg,\n"
      "volumes ml, times s of simulated time)");
  e << YAML::BeginMap;
  kv(e, "program", version_string());
  kv(e, "run_dir", r.run_dir);
  kv(e, "config", cfg.source);

  e << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  seq(e, "grid_n", r.info.grid_n);
  kv(e, "h_cm", r.info.h_cm);
  kv(e, "dt_s", r.info.dt_s);
  kv(e, "cycle_s", r.info.cycle_s);
  kv(e, "cycles", r.info.cycles);
  kv(e, "output_interval_steps", r.info.output_interval_steps);
  kv(e, "time_scale", r.time_scale);
  e << YAML::EndMap;

  e << YAML::Key << "valve" << YAML::Value << YAML::BeginMap;
  kv(e, "name", r.valve_name);
  kv(e, "N", r.N);
  kv(e, "j_max", r.j_max);
  kv(e, "k_max", r.k_max);
  kv(e, "layers", r.layers);
  kv(e, "n_leaflets", r.n_leaflets);
  kv(e, "annulus_diameter_cm", r.annulus_diameter_cm);
  e << YAML::EndMap;

  const double sv = r.flow.stroke_volume_ml;
  e << YAML::Key << "systole" << YAML::Value << YAML::BeginMap;
  kv(e, "orifice_area_cm2", r.orifice_area_cm2);
  kv(e, "mean_gradient_mmHg", r.mean_gradient_mmHg);
  kv(e, "peak_gradient_mmHg", r.peak_gradient_mmHg);
  kv(e, "stroke_volume_ml", sv);
  kv(e, "net_flow_cycle_ml", r.flow.net_flow_ml);
  kv(e, "regurgitant_volume_ml", r.flow.regurgitant_volume_ml);
  kv(e, "regurgitant_fraction", sv != 0 ? r.flow.regurgitant_volume_ml / sv : 0.0);
  kv(e, "frame_time_s", r.systole_frame_time_s);
  kv(e, "frame_target_time_s", cfg.systole_frame_s * r.time_scale);
  kv(e, "frame_file", r.systole_frame_file);
  kv(e, "orifice_boundary_points", r.orifice_boundary_points);
  kv(e, "orifice_boundary_loops", r.orifice_loops);
  kv(e, "orifice_alpha_per_cm2", r.orifice_alpha);
  seq(e, "mean_gradient_window_s",
      std::vector<double>{r.mean_window_first_s, r.mean_window_last_s});
  kv(e, "mean_gradient_frames", r.mean_window_frames);
  seq(e, "peak_gradient_window_s",
      std::vector<double>{r.peak_window_first_s, r.peak_window_last_s});
  kv(e, "peak_gradient_frames", r.peak_window_frames);
  kv(e, "peak_gradient_time_s", r.peak_gradient_time_s);
  kv(e, "lvot_slice_area_cm2", r.lvot_area_cm2);
  kv(e, "stj_slice_area_cm2", r.stj_area_cm2);
  plane(e, "lvot_plane", r.lvot_plane_used);
  plane(e, "stj_plane", r.stj_plane_used);
  seq(e, "stroke_window_s",
      std::vector<double>{r.flow.systole_start_time_s, r.flow.systole_end_time_s});
  kv(e, "ejection_end_found", r.flow.ejection_end_found);
  seq(e, "cycle_window_s", std::vector<double>{r.flow.cycle_start_time_s, r.flow.cycle_end_time_s});
  e << YAML::EndMap;

  // The diastole before the cycle's ejection: closing and leakage volume (flow_volumes.h).
  const Regurgitation& g = r.regurgitation;
  e << YAML::Key << "regurgitation" << YAML::Value << YAML::BeginMap;
  kv(e, "closing_volume_ml", g.closing_volume_ml);
  kv(e, "closing_volume_percent_of_forward", percent(g.closing_volume_ml, sv));
  kv(e, "leakage_volume_ml", g.leakage_volume_ml);
  kv(e, "leakage_volume_percent_of_forward", percent(g.leakage_volume_ml, sv));
  kv(e, "forward_volume_ml", sv);
  kv(e, "peak_backflow_ml_per_s", g.peak_backflow_ml_per_s);
  kv(e, "valve_closed", g.closed);
  seq(e, "closing_window_s", std::vector<double>{g.closing_start_time_s, g.closed_time_s});
  seq(e, "leakage_window_s", std::vector<double>{g.closed_time_s, g.leakage_end_time_s});
  kv(e, "closed_below_ml_per_s", cfg.flow.closed_below_ml_per_s);
  e << YAML::EndMap;

  e << YAML::Key << "diastole" << YAML::Value << YAML::BeginMap;
  kv(e, "frame_time_s", r.diastole_frame_time_s);
  kv(e, "frame_target_time_s", cfg.diastole_frame_s * r.time_scale);
  kv(e, "frame_file", r.diastole_frame_file);
  for (size_t c = 0; c < r.leaflets.size(); ++c) {
    const auto& l = r.leaflets[c];
    e << YAML::Key << ("leaflet_" + std::to_string(c + 1)) << YAML::Value << YAML::BeginMap;
    kv(e, "geometric_height_cm", l.geometric_height_cm);
    kv(e, "gh_over_r", l.gh_over_r);
    kv(e, "billow_cm", l.billow_cm);
    kv(e, "effective_height_cm", l.effective_height_cm);
    kv(e, "effective_height_min_cm", l.effective_height_min_cm);
    kv(e, "eh_over_gh", l.eh_over_gh);
    kv(e, "ehmin_over_gh", l.ehmin_over_gh);
    kv(e, "free_edge_length_cm", l.free_edge_length_cm);
    kv(e, "f_over_d", l.f_over_d);
    e << YAML::EndMap;
  }
  e << YAML::EndMap;

  e << YAML::Key << "gradient_series" << YAML::Value << YAML::BeginMap;
  seq(e, "t_s", r.gradient_times_s);
  seq(e, "dp_mmHg", r.gradient_mmHg);
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void write_metrics_yaml(const std::string& path, const RunMetrics& r, const MetricsConfig& cfg) {
  write_file_atomic(path, metrics_yaml(r, cfg));
}

}  // namespace hv::metrics
