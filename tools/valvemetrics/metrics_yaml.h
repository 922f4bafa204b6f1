// metrics.yaml: the run's metrics with units in the key names, written atomically
// (common/atomic_file.h). Layout (block mappings and flow sequences only, so the report script
// reads it without a YAML library):
//   program, run_dir, config        provenance
//   run:      grid_n, h_cm, dt_s, cycle_s, cycles, output_interval_steps, time_scale
//   valve:    name, N, j_max, k_max, layers, n_leaflets, annulus_diameter_cm
//   systole:  orifice_area_cm2, mean_gradient_mmHg, peak_gradient_mmHg, stroke_volume_ml, ...
//             with the frame time used and the windows' first/last frame times
//   diastole: frame_time_s, leaflet_1: {...}, leaflet_2: {...}
//   gradient_series: t_s [...], dp_mmHg [...]   (every field frame read)
#pragma once

#include <string>

#include "tools/valvemetrics/run_metrics.h"

namespace hv::metrics {

std::string metrics_yaml(const RunMetrics& r, const MetricsConfig& cfg);
void write_metrics_yaml(const std::string& path, const RunMetrics& r, const MetricsConfig& cfg);

}  // namespace hv::metrics
