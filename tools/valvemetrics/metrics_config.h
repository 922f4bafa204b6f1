// valvemetrics configuration (params/metrics/*.yaml). Every key is optional; the defaults are
// the reference's (fsi-spec.md §5). Times are seconds of simulated time. With
// `time_base: cycle` every time below is given for a cycle of `reference_cycle_s` and is
// scaled by cycle_s / reference_cycle_s of the run (run_info.yaml), so the same windows fit a
// shortened demo cycle.
#pragma once

#include <optional>
#include <string>

#include "tools/valvemetrics/flow_volumes.h"
#include "tools/valvemetrics/lumen_plane_slice.h"

namespace hv::metrics {

struct MetricsConfig {
  std::string time_base = "absolute";  // absolute | cycle
  double reference_cycle_s = 0.8;

  std::string flow_column = "Q_outlet_ml_per_s";
  FlowWindows flow;

  double mean_gradient_start_s = 1.42, mean_gradient_end_s = 1.52;
  double peak_gradient_start_s = 0.8, peak_gradient_end_s = 1.6;
  bool drop_last_field_frame = true;  // the reference's ParaView loop skips the final dump
  double slice_spacing_h = 0.25;      // plane lattice spacing / h
  LumenRule lumen_rule = LumenRule::kAny;
  std::string pressure_array = "p", lumen_array = "lumen";
  std::optional<Plane> lvot_plane, stj_plane;  // override run_info.yaml vessel planes
  // Moves the STJ plane this far along its normal (downstream for > 0), e.g. above the tips of
  // open leaflets that reach past the sinotubular junction; 0 = the plane as given (reference).
  double stj_offset_cm = 0.0;

  double systole_frame_s = 1.484166, diastole_frame_s = 1.28805;

  std::string resolved_yaml;  // for the echo at start and metrics.yaml provenance
  std::string source = "(built-in defaults)";

  // Multiplies every time by `factor` (time_base: cycle).
  void scale_times(double factor);
};

// Every setting as YAML, in the layout of params/metrics/default.yaml (echo at start,
// --print-config).
std::string describe(const MetricsConfig& c);

// Reads and validates a config file; unknown keys are errors (file:line:col: key ...).
MetricsConfig load_metrics_config(const std::string& path);
// The built-in defaults (no file).
MetricsConfig default_metrics_config();

}  // namespace hv::metrics
