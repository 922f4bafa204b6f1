// run_info.yaml of a run directory (RUN DIRECTORY CONTRACT, written by fsirun): the placed
// annulus frame, the vessel's LVOT / STJ planes, the grid and the time settings. It is the
// solver's own output, so keys valvemetrics does not use are allowed.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "tools/valvemetrics/annulus_local_frame.h"
#include "tools/valvemetrics/lumen_plane_slice.h"

namespace hv::metrics {

struct RunInfo {
  std::string file;
  std::string valve_dir, manifest_path, valve_name;  // manifest path resolved
  Eigen::Vector3d frame_centre, frame_normal, frame_reference;
  std::optional<Plane> lvot_plane, stj_plane;
  std::array<long, 3> grid_n{0, 0, 0};
  std::array<double, 3> grid_lo{0, 0, 0};
  double h_cm = 0, dt_s = 0, cycle_s = 0.8, cycles = 0;
  long output_interval_steps = 0;
};

// Relative paths (valve.dir, valve.manifest) are taken relative to the run directory when
// they exist there, else relative to the working directory.
RunInfo read_run_info(const std::string& path, const std::string& run_dir);

}  // namespace hv::metrics
