// The metrics of one run directory (fsi-spec.md §5): every input is read and checked first
// (run_info.yaml, the manifest, series.csv, both .pvd collections, the frames each metric
// needs), so a bad or too-short run fails with exit 2 before any work and nothing is written.
#pragma once

#include <string>
#include <vector>

#include "tools/valvemetrics/flow_volumes.h"
#include "tools/valvemetrics/leaflet_morphology.h"
#include "tools/valvemetrics/metrics_config.h"
#include "tools/valvemetrics/run_info.h"

namespace hv::metrics {

struct RunMetrics {
  std::string run_dir;
  RunInfo info;
  double time_scale = 1;  // applied to the config's times (time_base: cycle)
  // valve manifest
  std::string valve_name;
  int N = 0, j_max = 0, k_max = 0, layers = 0, n_leaflets = 0;
  double annulus_diameter_cm = 0;

  // systole
  double orifice_area_cm2 = 0, orifice_alpha = 0;
  size_t orifice_boundary_points = 0, orifice_loops = 0;
  double systole_frame_time_s = 0;
  std::string systole_frame_file;
  double mean_gradient_mmHg = 0, peak_gradient_mmHg = 0, peak_gradient_time_s = 0;
  double mean_window_first_s = 0, mean_window_last_s = 0;
  double peak_window_first_s = 0, peak_window_last_s = 0;
  size_t mean_window_frames = 0, peak_window_frames = 0;
  double lvot_area_cm2 = 0, stj_area_cm2 = 0;
  Plane lvot_plane_used, stj_plane_used;                // after overrides and stj_offset_cm
  std::vector<double> gradient_times_s, gradient_mmHg;  // every field frame read
  FlowVolumes flow;
  Regurgitation regurgitation;  // closing and leakage volume of the diastole before systole

  // diastole
  double diastole_frame_time_s = 0;
  std::string diastole_frame_file;
  std::vector<LeafletMorphology> leaflets;
};

RunMetrics compute_run_metrics(const std::string& run_dir, MetricsConfig cfg);

}  // namespace hv::metrics
