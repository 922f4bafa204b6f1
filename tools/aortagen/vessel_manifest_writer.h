// Writes the outputs of aortagen into a folder: the wall STL, the capped STL, the inlet and
// outlet rings (.vertex) and vessel.yaml (common/vessel_manifest.h).
#pragma once

#include <string>

#include "common/vessel_manifest.h"
#include "tools/aortagen/aorta_geometry.h"

namespace hv::aortagen {

struct OutputNames {
  std::string base = "aorta";  // <base>.stl, <base>_capped.stl, <base>_inlet.vertex, ...
};

// The vessel.yaml of the aorta a made from p (units cm; see params/vessels/README.md).
VesselManifest vessel_manifest(const Aorta& a, const AortaParams& p, const OutputNames& n,
                               const std::string& parameter_file,
                               const std::string& parameter_sha256);

// Writes every file (each atomically) into dir (created).
void write_outputs(const std::string& dir, const Aorta& a, const AortaParams& p,
                   const OutputNames& n, const std::string& parameter_file,
                   const std::string& parameter_sha256, const std::string& resolved_config);

}  // namespace hv::aortagen
