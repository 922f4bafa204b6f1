// The whole generator run (valvegen-spec.md §0): loaded design solve, reference configuration,
// free edge, zero-pressure relaxation, thickening/scaffold, IBAMR files, manifest, inspection
// meshes. Output is assembled in a temporary sibling directory and renamed to out_dir at the end.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "valvegen/inspection_mesh.h"
#include "valvegen/valve_case.h"

namespace hv::valvegen {

struct PipelineResult {
  std::map<std::string, double> summary;
  std::map<std::string, double> stage_seconds;
};

PipelineResult run_pipeline(const ValveCase& c, const std::string& out_dir,
                            const std::vector<std::string>& export_formats, bool overwrite);

// Geometry checks computed from a written valve directory (read back through common/):
// free-edge 3-D arc length of each leaflet (layer 0, commissure to commissure), geometric height
// = arc length of the centre radial fibre (layer 0), lowest leaflet point relative to the annulus
// plane (local frame, z = 0 = virtual basal ring).
std::map<std::string, double> geometry_checks(const std::string& dir);

}  // namespace hv::valvegen
